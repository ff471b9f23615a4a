#include "common/registration/voxel_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace sgraphs {
namespace {

TEST(VoxelGrid, KeysFloorNegativeCoordinates) {
  const double inv = 1.0 / 0.5;
  EXPECT_EQ(voxelCoordinates(Vector3(0.1, 0.6, -0.1), inv), Eigen::Vector3i(0, 1, -1));
  EXPECT_EQ(voxelCoordinates(Vector3(-0.5, -0.51, 0.49), inv), Eigen::Vector3i(-1, -2, 0));
}

TEST(VoxelGrid, PackedKeysAreDistinctAndBounded) {
  std::set<VoxelKey> keys;
  for (int x = -3; x <= 3; ++x) {
    for (int y = -3; y <= 3; ++y) {
      for (int z = -3; z <= 3; ++z) {
        const auto key = packVoxelKey(x, y, z);
        ASSERT_TRUE(key.has_value());
        keys.insert(*key);
      }
    }
  }
  EXPECT_EQ(keys.size(), 7u * 7u * 7u);
  // The extreme coordinates are distinct from each other too.
  const auto low = packVoxelKey(-kVoxelIndexLimit, -kVoxelIndexLimit, -kVoxelIndexLimit);
  const auto high = packVoxelKey(kVoxelIndexLimit - 1, kVoxelIndexLimit - 1, kVoxelIndexLimit - 1);
  ASSERT_TRUE(low && high);
  EXPECT_NE(*low, *high);
  EXPECT_FALSE(packVoxelKey(kVoxelIndexLimit, 0, 0).has_value());
  EXPECT_FALSE(packVoxelKey(0, -kVoxelIndexLimit - 1, 0).has_value());
}

TEST(VoxelGrid, DownsampleGivesCentroidPerVoxel) {
  const PointCloud points{
      {0.1, 0.1, 0.1}, {0.3, 0.5, 0.9},  // voxel (0, 0, 0)
      {-0.2, 0.4, 0.4},                  // voxel (-1, 0, 0)
      {2.5, 2.5, 2.5}, {2.7, 2.1, 2.9}, {2.9, 2.6, 2.0},  // voxel (2, 2, 2)
  };
  const PointCloud down = voxelDownsample(points, 1.0);
  ASSERT_EQ(down.size(), 3u);
  auto find = [&](const Vector3& expected) {
    for (const auto& p : down) {
      if ((p - expected).norm() < 1e-12) return true;
    }
    return false;
  };
  EXPECT_TRUE(find(Vector3(0.2, 0.3, 0.5)));
  EXPECT_TRUE(find(Vector3(-0.2, 0.4, 0.4)));
  EXPECT_TRUE(find(Vector3(8.1 / 3.0, 7.2 / 3.0, 7.4 / 3.0)));
}

TEST(VoxelGrid, DownsampleBoundsDensityAndKeepsExtent) {
  // A dense 2 m x 2 m square at 1 cm spacing: at 0.25 m voxels, 8 x 8 occupied voxels.
  PointCloud points;
  for (int i = 0; i < 200; ++i) {
    for (int j = 0; j < 200; ++j) points.emplace_back(0.005 + 0.01 * i, 0.005 + 0.01 * j, 0.0);
  }
  const PointCloud down = voxelDownsample(points, 0.25);
  EXPECT_EQ(down.size(), 64u);
  for (const auto& p : down) {
    // Each centroid is the centre of its voxel (uniform sampling inside it).
    EXPECT_NEAR(std::fmod(p.x(), 0.25), 0.125, 1e-9);
    EXPECT_NEAR(std::fmod(p.y(), 0.25), 0.125, 1e-9);
  }
}

TEST(VoxelGrid, DownsampleDropsInvalidPointsAndHandlesDegenerateSizes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const PointCloud points{{0.0, 0.0, 0.0}, {nan, 0.0, 0.0}, {1e12, 0.0, 0.0}};
  EXPECT_EQ(voxelDownsample(points, 0.1).size(), 1u);  // NaN and out-of-range skipped
  EXPECT_EQ(voxelDownsample(points, 0.0).size(), 3u);  // no downsampling asked for
  EXPECT_TRUE(voxelDownsample(PointCloud{}, 0.1).empty());
}

TEST(VoxelGrid, HashedDownsampleGivesTheSameCentroidsInFirstSeenOrder) {
  // A deterministic scatter over [-5, 5)^3 with many points per voxel and some invalid ones.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PointCloud points;
  for (int i = 0; i < 20000; ++i) {
    points.emplace_back(std::fmod(i * 0.7371, 10.0) - 5.0, std::fmod(i * 0.3113, 10.0) - 5.0,
                        std::fmod(i * 0.1731, 10.0) - 5.0);
    if (i % 1000 == 0) points.emplace_back(nan, 0.0, 0.0);
  }
  points.emplace_back(1e12, 0.0, 0.0);
  const PointCloud sorted = voxelDownsample(points, 0.5);
  const PointCloud hashed = voxelDownsampleHashed(points, 0.5);
  ASSERT_EQ(hashed.size(), sorted.size());
  auto less = [](const Vector3& a, const Vector3& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  PointCloud a = sorted, b = hashed;
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((a[i] - b[i]).norm(), 1e-9) << i;
  // First-seen order: the first output is the centroid of the first point's voxel.
  const auto first_key = voxelKeyOf(points[0], 2.0);
  EXPECT_EQ(voxelKeyOf(hashed[0], 2.0), first_key);
  EXPECT_EQ(voxelDownsampleHashed(points, 0.0).size(), points.size());
  EXPECT_TRUE(voxelDownsampleHashed(PointCloud{}, 0.1).empty());
}

}  // namespace
}  // namespace sgraphs
