#include "common/registration/covariance.hpp"

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

namespace sgraphs {
namespace {

TEST(Covariance, RegularisationKeepsEigenvectorsAndSetsPlaneEigenvalues) {
  const Matrix3 R = expSO3(Vector3(0.3, -0.5, 0.8));
  const Matrix3 covariance = R * Vector3(0.02, 0.5, 2.0).asDiagonal() * R.transpose();
  const Matrix3 regularised = regulariseToPlane(covariance);

  Eigen::SelfAdjointEigenSolver<Matrix3> solver(regularised);
  EXPECT_NEAR(solver.eigenvalues()(0), 1e-3, 1e-12);
  EXPECT_NEAR(solver.eigenvalues()(1), 1.0, 1e-12);
  EXPECT_NEAR(solver.eigenvalues()(2), 1.0, 1e-12);
  // The least-variance direction (the plane normal) is kept.
  EXPECT_NEAR(std::abs(solver.eigenvectors().col(0).dot(R.col(0))), 1.0, 1e-9);
  EXPECT_LT((regularised - regularised.transpose()).norm(), 1e-12);
}

TEST(Covariance, PointsOnAPlaneGetThatPlanesNormal) {
  // z = 0.3 x + 0.1 y + 1 sampled on a 2 m square with 1 mm noise along z.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1e-3);
  PointCloud points;
  for (int i = 0; i < 2000; ++i) {
    const double x = uniform(rng), y = uniform(rng);
    points.emplace_back(x, y, 0.3 * x + 0.1 * y + 1.0 + noise(rng));
  }
  const Vector3 normal = Vector3(-0.3, -0.1, 1.0).normalized();

  for (int threads : {1, 2}) {
    const std::vector<Matrix3> covariances = estimateCovariances(points, 20, threads);
    ASSERT_EQ(covariances.size(), points.size());
    for (const Matrix3& c : covariances) {
      Eigen::SelfAdjointEigenSolver<Matrix3> solver(c);
      EXPECT_NEAR(solver.eigenvalues()(0), 1e-3, 1e-9);
      EXPECT_NEAR(solver.eigenvalues()(2), 1.0, 1e-9);
      // 20 neighbours span ~0.1 m, so 1 mm noise tilts the fit by about a degree at most.
      EXPECT_GT(std::abs(solver.eigenvectors().col(0).dot(normal)), std::cos(5.0 * M_PI / 180.0));
    }
  }
}

TEST(Covariance, TinyCloudsGetIdentity) {
  const PointCloud points{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const std::vector<Matrix3> covariances = estimateCovariances(points);
  ASSERT_EQ(covariances.size(), 2u);
  EXPECT_TRUE(covariances[0].isIdentity());
  EXPECT_TRUE(estimateCovariances(PointCloud{}).empty());
}

}  // namespace
}  // namespace sgraphs
