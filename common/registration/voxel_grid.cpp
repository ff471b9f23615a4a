#include "common/registration/voxel_grid.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace sgraphs {

std::optional<VoxelKey> packVoxelKey(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  if (ix < -kVoxelIndexLimit || ix >= kVoxelIndexLimit || iy < -kVoxelIndexLimit ||
      iy >= kVoxelIndexLimit || iz < -kVoxelIndexLimit || iz >= kVoxelIndexLimit) {
    return std::nullopt;
  }
  constexpr std::uint64_t mask = (std::uint64_t{1} << kVoxelIndexBits) - 1;
  // Offset to non-negative so that the packing is a bijection on the valid range.
  const auto ux = static_cast<std::uint64_t>(ix + kVoxelIndexLimit) & mask;
  const auto uy = static_cast<std::uint64_t>(iy + kVoxelIndexLimit) & mask;
  const auto uz = static_cast<std::uint64_t>(iz + kVoxelIndexLimit) & mask;
  return (ux << (2 * kVoxelIndexBits)) | (uy << kVoxelIndexBits) | uz;
}

Eigen::Vector3i voxelCoordinates(const Vector3& p, double inv_resolution) {
  const Vector3 scaled = p * inv_resolution;
  // Clamp before the cast: an out-of-range double-to-int cast is undefined behaviour.
  static constexpr double kLimit = 1e9;
  auto to_index = [](double v) {
    return static_cast<int>(std::floor(std::clamp(v, -kLimit, kLimit)));
  };
  return Eigen::Vector3i(to_index(scaled.x()), to_index(scaled.y()), to_index(scaled.z()));
}

PointCloud voxelDownsample(const PointCloud& points, double voxel_m) {
  if (!(voxel_m > 0.0)) return points;
  const double inv_resolution = 1.0 / voxel_m;

  // Sort (key, index) pairs and average runs: cache-friendly and deterministic.
  std::vector<std::pair<VoxelKey, std::uint32_t>> keyed;
  keyed.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    if (const auto key = voxelKeyOf(points[i], inv_resolution)) {
      keyed.emplace_back(*key, static_cast<std::uint32_t>(i));
    }
  }
  std::sort(keyed.begin(), keyed.end());

  PointCloud downsampled;
  std::size_t begin = 0;
  while (begin < keyed.size()) {
    Vector3 sum = Vector3::Zero();
    std::size_t end = begin;
    for (; end < keyed.size() && keyed[end].first == keyed[begin].first; ++end) {
      sum += points[keyed[end].second];
    }
    downsampled.push_back(sum / static_cast<double>(end - begin));
    begin = end;
  }
  return downsampled;
}

PointCloud voxelDownsampleHashed(const PointCloud& points, double voxel_m) {
  if (!(voxel_m > 0.0)) return points;
  const double inv_resolution = 1.0 / voxel_m;
  // Open addressing with linear probing, load factor <= 1/2.
  std::size_t capacity = 64;
  while (capacity < 2 * points.size()) capacity *= 2;
  const std::size_t mask = capacity - 1;
  std::vector<VoxelKey> slot_key(capacity);
  std::vector<std::int32_t> slot_voxel(capacity, -1);
  std::vector<Vector3> sums;
  std::vector<std::uint32_t> counts;
  for (const Vector3& p : points) {
    if (!p.allFinite()) continue;
    const auto key = voxelKeyOf(p, inv_resolution);
    if (!key) continue;
    std::size_t slot = static_cast<std::size_t>(hashVoxelKey(*key)) & mask;
    while (slot_voxel[slot] >= 0 && slot_key[slot] != *key) slot = (slot + 1) & mask;
    if (slot_voxel[slot] < 0) {
      slot_key[slot] = *key;
      slot_voxel[slot] = static_cast<std::int32_t>(sums.size());
      sums.push_back(Vector3::Zero());
      counts.push_back(0);
    }
    const auto index = static_cast<std::size_t>(slot_voxel[slot]);
    sums[index] += p;
    ++counts[index];
  }
  PointCloud downsampled(sums.size());
  for (std::size_t i = 0; i < sums.size(); ++i) {
    downsampled[i] = sums[i] / static_cast<double>(counts[i]);
  }
  return downsampled;
}

}  // namespace sgraphs
