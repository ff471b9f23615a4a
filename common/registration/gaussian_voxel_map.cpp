#include "common/registration/gaussian_voxel_map.hpp"

#include <algorithm>

namespace sgraphs {

GaussianVoxelMap::GaussianVoxelMap(double resolution_m)
    : resolution_m_(resolution_m), inv_resolution_(resolution_m > 0.0 ? 1.0 / resolution_m : 0.0) {
  rehash(64);
}

void GaussianVoxelMap::rehash(std::size_t capacity) {
  int bits = 0;
  while ((std::size_t{1} << bits) < capacity) ++bits;
  slot_key_.assign(std::size_t{1} << bits, 0);
  slot_voxel_.assign(std::size_t{1} << bits, -1);
  slot_mask_ = (std::size_t{1} << bits) - 1;
  for (std::size_t i = 0; i < voxel_keys_.size(); ++i) {
    std::size_t slot = slotOf(voxel_keys_[i]);
    while (slot_voxel_[slot] >= 0) slot = (slot + 1) & slot_mask_;
    slot_key_[slot] = voxel_keys_[i];
    slot_voxel_[slot] = static_cast<std::int32_t>(i);
  }
}

std::int32_t GaussianVoxelMap::findOrAdd(VoxelKey key) {
  // Keep the load factor under 1/2 so that probe sequences stay short.
  if (2 * (voxels_.size() + 1) > slot_voxel_.size()) rehash(2 * slot_voxel_.size());
  std::size_t slot = slotOf(key);
  while (slot_voxel_[slot] >= 0) {
    if (slot_key_[slot] == key) return slot_voxel_[slot];
    slot = (slot + 1) & slot_mask_;
  }
  const auto index = static_cast<std::int32_t>(voxels_.size());
  slot_key_[slot] = key;
  slot_voxel_[slot] = index;
  voxels_.emplace_back();
  voxel_keys_.push_back(key);
  return index;
}

bool GaussianVoxelMap::insert(const PointCloud& points, const std::vector<Matrix3>& covariances,
                              const Isometry3& T_map_points) {
  if (points.size() != covariances.size() || !(resolution_m_ > 0.0)) return false;
  // Reserve for the worst case (one voxel per point), and size the table once: growth by
  // reallocation showed up as page faults dominating the build time. reserve() does not
  // touch the pages it does not use.
  // Growth stays geometric, so that many small inserts remain linear overall.
  const std::size_t max_voxels = voxels_.size() + points.size();
  if (max_voxels > voxels_.capacity()) {
    const std::size_t capacity = std::max(max_voxels, 2 * voxels_.capacity());
    voxels_.reserve(capacity);
    voxel_keys_.reserve(capacity);
  }
  if (2 * max_voxels > slot_voxel_.size()) {
    rehash(std::max(2 * max_voxels, 2 * slot_voxel_.size()));
  }

  // Voxels hold means between calls; turn them back into sums while accumulating, which
  // saves keeping a second set of accumulators per voxel.
  for (GaussianVoxel& voxel : voxels_) {
    voxel.mean *= static_cast<double>(voxel.count);
    voxel.covariance *= static_cast<double>(voxel.count);
  }
  const Matrix3 R = T_map_points.linear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const Vector3 p_map = T_map_points * points[i];
    const auto key = voxelKeyOf(p_map, inv_resolution_);
    if (!key) continue;
    GaussianVoxel& voxel = voxels_[static_cast<std::size_t>(findOrAdd(*key))];
    voxel.mean += p_map;
    voxel.covariance += R * covariances[i] * R.transpose();
    ++voxel.count;
  }
  for (GaussianVoxel& voxel : voxels_) {
    const double inv_count = 1.0 / static_cast<double>(voxel.count);
    voxel.mean *= inv_count;
    voxel.covariance *= inv_count;
  }
  return true;
}

}  // namespace sgraphs
