// Voxel keys and centroid voxel downsampling.
//
// A voxel key is floor(p / resolution) per axis, packed into 64 bits (21 bits per axis, so
// |index| < 2^20: ±10 km at 1 cm voxels). Points outside that range are skipped.
#pragma once

#include <cstdint>
#include <optional>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs {

using VoxelKey = std::uint64_t;

constexpr int kVoxelIndexBits = 21;
constexpr std::int64_t kVoxelIndexLimit = std::int64_t{1} << (kVoxelIndexBits - 1);

// Packs integer voxel coordinates; nullopt if any is out of range.
std::optional<VoxelKey> packVoxelKey(std::int64_t ix, std::int64_t iy, std::int64_t iz);

// Integer coordinates of the voxel holding p (floor, so negative coordinates are handled).
Eigen::Vector3i voxelCoordinates(const Vector3& p, double inv_resolution);

inline std::optional<VoxelKey> voxelKeyOf(const Vector3& p, double inv_resolution) {
  const Eigen::Vector3i c = voxelCoordinates(p, inv_resolution);
  return packVoxelKey(c.x(), c.y(), c.z());
}

// Hash of a key for open-addressing tables. A multiplicative hash alone is linear in (x, y, z)
// and clusters lattice keys (long probe runs); the xor-shift-multiply finaliser of MurmurHash3
// mixes all bits first.
inline std::uint64_t hashVoxelKey(VoxelKey key) {
  key ^= key >> 33;
  key *= 0xFF51AFD7ED558CCDULL;
  key ^= key >> 33;
  key *= 0xC4CEB9FE1A85EC53ULL;
  key ^= key >> 33;
  return key;
}

// One point per occupied voxel: the centroid of the points in it. Output is ordered by voxel
// key (deterministic). voxel_m <= 0 returns the input unchanged; non-finite points are dropped.
PointCloud voxelDownsample(const PointCloud& points, double voxel_m);

// The same centroids, ordered by each voxel's first point in the input instead of by key
// (deterministic too): a hash table instead of a sort, linear in the number of points, for
// per-scan work where the order does not matter (LiDAR odometry).
PointCloud voxelDownsampleHashed(const PointCloud& points, double voxel_m);

}  // namespace sgraphs
