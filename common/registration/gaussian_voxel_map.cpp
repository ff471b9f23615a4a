#include "common/registration/gaussian_voxel_map.hpp"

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
  slot_shift_ = 64 - bits;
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
  sum_points_.push_back(Vector3::Zero());
  sum_covariances_.push_back(Matrix3::Zero());
  return index;
}

bool GaussianVoxelMap::insert(const PointCloud& points, const std::vector<Matrix3>& covariances,
                              const Isometry3& T_map_points) {
  if (points.size() != covariances.size() || !(resolution_m_ > 0.0)) return false;
  const Matrix3 R = T_map_points.linear();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const Vector3 p_map = T_map_points * points[i];
    const auto key = voxelKeyOf(p_map, inv_resolution_);
    if (!key) continue;
    const auto index = static_cast<std::size_t>(findOrAdd(*key));
    sum_points_[index] += p_map;
    sum_covariances_[index] += R * covariances[i] * R.transpose();
    ++voxels_[index].count;
  }
  for (std::size_t i = 0; i < voxels_.size(); ++i) {
    const double inv_count = 1.0 / static_cast<double>(voxels_[i].count);
    voxels_[i].mean = sum_points_[i] * inv_count;
    voxels_[i].covariance = sum_covariances_[i] * inv_count;
  }
  return true;
}

}  // namespace sgraphs
