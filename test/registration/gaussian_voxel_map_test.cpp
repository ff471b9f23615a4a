#include "common/registration/gaussian_voxel_map.hpp"

#include <gtest/gtest.h>

#include <random>

namespace sgraphs {
namespace {

Matrix3 randomCovariance(std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Matrix3 A;
  for (int i = 0; i < 9; ++i) A.data()[i] = uniform(rng);
  return A * A.transpose() + 0.1 * Matrix3::Identity();
}

TEST(GaussianVoxelMap, VoxelsHoldMeanPointAndMeanCovariance) {
  std::mt19937 rng(3);
  const PointCloud points{{0.1, 0.2, 0.3}, {0.4, 0.1, 0.2}, {0.45, 0.45, 0.05},  // voxel 0,0,0
                          {-0.1, 0.2, 0.3}};                                   // voxel -1,0,0
  std::vector<Matrix3> covariances;
  for (std::size_t i = 0; i < points.size(); ++i) covariances.push_back(randomCovariance(rng));

  GaussianVoxelMap map(0.5);
  ASSERT_TRUE(map.insert(points, covariances));
  ASSERT_EQ(map.size(), 2u);

  const GaussianVoxel* voxel = map.find(*voxelKeyOf(Vector3(0.2, 0.2, 0.2), 2.0));
  ASSERT_NE(voxel, nullptr);
  EXPECT_EQ(voxel->count, 3u);
  EXPECT_LT((voxel->mean - (points[0] + points[1] + points[2]) / 3.0).norm(), 1e-12);
  EXPECT_LT((voxel->covariance - (covariances[0] + covariances[1] + covariances[2]) / 3.0).norm(),
            1e-12);

  const GaussianVoxel* single = map.find(*voxelKeyOf(points[3], 2.0));
  ASSERT_NE(single, nullptr);
  EXPECT_EQ(single->count, 1u);
  EXPECT_LT((single->mean - points[3]).norm(), 1e-12);

  EXPECT_EQ(map.find(*voxelKeyOf(Vector3(5.0, 5.0, 5.0), 2.0)), nullptr);
}

TEST(GaussianVoxelMap, RepeatedInsertEqualsOneInsertOfTheUnion) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  PointCloud a, b;
  std::vector<Matrix3> ca, cb;
  for (int i = 0; i < 500; ++i) {
    a.emplace_back(uniform(rng), uniform(rng), uniform(rng));
    ca.push_back(randomCovariance(rng));
    b.emplace_back(uniform(rng), uniform(rng), uniform(rng));
    cb.push_back(randomCovariance(rng));
  }
  GaussianVoxelMap twice(1.0), once(1.0);
  twice.insert(a, ca);
  twice.insert(b, cb);
  PointCloud all = a;
  all.insert(all.end(), b.begin(), b.end());
  std::vector<Matrix3> call = ca;
  call.insert(call.end(), cb.begin(), cb.end());
  once.insert(all, call);

  ASSERT_EQ(twice.size(), once.size());
  for (std::size_t i = 0; i < once.size(); ++i) {
    const GaussianVoxel* other = twice.find(once.keys()[i]);
    ASSERT_NE(other, nullptr);
    EXPECT_EQ(other->count, once.voxels()[i].count);
    EXPECT_LT((other->mean - once.voxels()[i].mean).norm(), 1e-12);
    EXPECT_LT((other->covariance - once.voxels()[i].covariance).norm(), 1e-12);
  }
}

TEST(GaussianVoxelMap, InsertTransformsPointsAndCovariancesIntoTheMapFrame) {
  const Isometry3 T_map_points = makePose(1.0, -2.0, 0.5, M_PI / 2.0);
  const PointCloud points{{0.2, 0.0, 0.0}};
  const Matrix3 covariance = Vector3(1.0, 0.5, 0.1).asDiagonal();
  GaussianVoxelMap map(1.0);
  ASSERT_TRUE(map.insert(points, {covariance}, T_map_points));
  ASSERT_EQ(map.size(), 1u);
  const GaussianVoxel& voxel = map.voxels()[0];
  EXPECT_LT((voxel.mean - Vector3(1.0, -1.8, 0.5)).norm(), 1e-12);
  // Rotated by 90 degrees about z: x and y variances swap.
  EXPECT_NEAR(voxel.covariance(0, 0), 0.5, 1e-12);
  EXPECT_NEAR(voxel.covariance(1, 1), 1.0, 1e-12);
  EXPECT_NEAR(voxel.covariance(2, 2), 0.1, 1e-12);
}

TEST(GaussianVoxelMap, ManyVoxelsAreAllFoundThroughGrowth) {
  // 60^3 = 216k voxels, inserted in several batches so that the table rehashes with content.
  GaussianVoxelMap map(0.1);
  const int n = 60;
  for (int x = 0; x < n; ++x) {
    PointCloud slab;
    for (int y = 0; y < n; ++y) {
      for (int z = 0; z < n; ++z) slab.emplace_back(0.1 * x - 3.0 + 0.05, 0.1 * y + 0.05, 0.1 * z - 1.0 + 0.05);
    }
    ASSERT_TRUE(map.insert(slab, std::vector<Matrix3>(slab.size(), Matrix3::Identity())));
  }
  ASSERT_EQ(map.size(), static_cast<std::size_t>(n * n * n));
  for (int x = 0; x < n; x += 7) {
    for (int y = 0; y < n; y += 5) {
      for (int z = 0; z < n; z += 3) {
        const Vector3 p(0.1 * x - 3.0 + 0.05, 0.1 * y + 0.05, 0.1 * z - 1.0 + 0.05);
        const GaussianVoxel* voxel = map.find(*voxelKeyOf(p, map.inverseResolution()));
        ASSERT_NE(voxel, nullptr);
        EXPECT_EQ(voxel->count, 1u);
        EXPECT_LT((voxel->mean - p).norm(), 1e-9);
      }
    }
  }
}

TEST(GaussianVoxelMap, RejectsMismatchedInputs) {
  GaussianVoxelMap map(0.5);
  EXPECT_FALSE(map.insert(PointCloud{{0.0, 0.0, 0.0}}, {}));
  EXPECT_TRUE(map.empty());
  GaussianVoxelMap bad(0.0);
  EXPECT_FALSE(bad.insert(PointCloud{{0.0, 0.0, 0.0}}, {Matrix3::Identity()}));
}

}  // namespace
}  // namespace sgraphs
