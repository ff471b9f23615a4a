// Target side of VGICP (Koide et al., ICRA 2021): points aggregated per voxel into a Gaussian
// (mean of the points, mean of their covariances, count).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"
#include "common/registration/voxel_grid.hpp"

namespace sgraphs {

struct GaussianVoxel {
  Vector3 mean = Vector3::Zero();        // mean of the points in the voxel (map frame)
  Matrix3 covariance = Matrix3::Zero();  // mean of their per-point covariances
  std::size_t count = 0;                 // number of points aggregated
};

class GaussianVoxelMap {
 public:
  explicit GaussianVoxelMap(double resolution_m = 1.0);

  // Adds points (and their covariances, same size and order) given in frame "points",
  // transformed into the map frame by T_map_points. Voxels already present are updated.
  // Returns false (and adds nothing) if the sizes differ or the resolution is not positive.
  bool insert(const PointCloud& points, const std::vector<Matrix3>& covariances,
              const Isometry3& T_map_points = Isometry3::Identity());

  // Index of the voxel with this key in voxels(), or -1. Open addressing, linear probing.
  std::int64_t findIndex(VoxelKey key) const {
    std::size_t slot = slotOf(key);
    while (true) {
      const std::int32_t index = slot_voxel_[slot];
      if (index < 0) return -1;
      if (slot_key_[slot] == key) return index;
      slot = (slot + 1) & slot_mask_;
    }
  }
  const GaussianVoxel* find(VoxelKey key) const {
    const std::int64_t index = findIndex(key);
    return index < 0 ? nullptr : &voxels_[static_cast<std::size_t>(index)];
  }

  double resolution() const { return resolution_m_; }
  double inverseResolution() const { return inv_resolution_; }
  std::size_t size() const { return voxels_.size(); }
  bool empty() const { return voxels_.empty(); }
  const std::vector<GaussianVoxel>& voxels() const { return voxels_; }
  const std::vector<VoxelKey>& keys() const { return voxel_keys_; }  // same order as voxels()

 private:
  std::size_t slotOf(VoxelKey key) const {
    return static_cast<std::size_t>(hashVoxelKey(key)) & slot_mask_;
  }
  std::int32_t findOrAdd(VoxelKey key);
  void rehash(std::size_t capacity);

  double resolution_m_;
  double inv_resolution_;
  std::vector<GaussianVoxel> voxels_;  // finalised Gaussians, hot in the VGICP loop
  std::vector<VoxelKey> voxel_keys_;
  // Flat hash table: slot -> (key, index into voxels_); index -1 marks an empty slot.
  std::vector<VoxelKey> slot_key_;
  std::vector<std::int32_t> slot_voxel_;
  std::size_t slot_mask_ = 0;
};

}  // namespace sgraphs
