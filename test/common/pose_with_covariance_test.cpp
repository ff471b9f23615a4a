// The one information-weighted SE(3) fusion (common/pose_with_covariance): against closed-form
// means, with singular information (a direction no estimate observes), and the two-estimate
// form. Propagation through inverted / composed is checked against Monte Carlo in
// test/fusion/alignment_graph_test.cpp.
#include "common/pose_with_covariance.hpp"

#include <gtest/gtest.h>

namespace sgraphs {
namespace {

Vector6 tangent(double x, double y, double z, double rx, double ry, double rz) {
  Vector6 xi;
  xi << x, y, z, rx, ry, rz;
  return xi;
}

const Isometry3 kTruth = makePose(4.0, -2.0, 0.5, 0.7);

TEST(FusePoses, EqualInformationGivesTheMeanOfSmallOffsets) {
  const std::vector<Vector6> offsets{tangent(0.03, 0.0, 0.0, 0.0, 0.0, 0.01), tangent(-0.01, 0.02, 0.0, 0.0, 0.0, -0.02),
                                     tangent(0.01, -0.02, 0.03, 0.0, 0.0, 0.01)};
  std::vector<WeightedPose> estimates;
  for (const auto& xi : offsets) estimates.push_back({kTruth * expSE3(xi), Matrix6::Identity() * 100.0});
  const PoseWithCovariance mean = fusePoses(kTruth, estimates);
  const Vector6 expected = (offsets[0] + offsets[1] + offsets[2]) / 3.0;
  EXPECT_LT((logSE3(kTruth.inverse() * mean.T) - expected).norm(), 1e-4);  // first order in the offsets
  EXPECT_LT((mean.covariance - Matrix6::Identity() / 300.0).norm(), 1e-9);
}

TEST(FusePoses, ADirectionNoEstimateObservesStaysAtTheReference) {
  // Both see x and yaw only; they disagree in y, which neither observes.
  Matrix6 information = Matrix6::Zero();
  information(0, 0) = 400.0;
  information(5, 5) = 1e4;
  const Isometry3 a = kTruth * expSE3(tangent(0.02, 0.3, 0.0, 0.0, 0.0, 0.001));
  const Isometry3 b = kTruth * expSE3(tangent(-0.02, -0.5, 0.0, 0.0, 0.0, -0.001));
  const PoseWithCovariance mean = fusePoses(kTruth, {{a, information}, {b, 3.0 * information}}, 1e-9);
  const Vector6 xi = logSE3(kTruth.inverse() * mean.T);
  EXPECT_NEAR(xi[0], (0.02 - 3.0 * 0.02) / 4.0, 1e-4);
  EXPECT_NEAR(xi[1], 0.0, 1e-6);
  EXPECT_NEAR(xi[5], (0.001 - 3.0 * 0.001) / 4.0, 1e-5);
  EXPECT_TRUE(mean.covariance.allFinite());
  EXPECT_NEAR(mean.covariance(0, 0), 1.0 / 1600.0, 1e-9);
}

TEST(FusePoses, TwoEstimatesAreFusedInTheTangentSpaceOfTheFirst) {
  const Matrix6 C = Matrix6::Identity() * 1e-2;
  const PoseWithCovariance a{kTruth * expSE3(tangent(0.1, 0.0, 0.0, 0.0, 0.0, 0.0)), C};
  const PoseWithCovariance b{kTruth * expSE3(tangent(-0.1, 0.0, 0.0, 0.0, 0.0, 0.0)), C / 3.0};
  const PoseWithCovariance f = fused(a, b);
  EXPECT_NEAR(logSE3(kTruth.inverse() * f.T)[0], -0.05, 1e-9);
  EXPECT_NEAR(f.covariance(0, 0), 1e-2 / 4.0, 1e-12);
  // A covariance that cannot be inverted leaves the first estimate as it was.
  const PoseWithCovariance bad{b.T, Matrix6::Zero()};
  EXPECT_TRUE(fused(a, bad).T.isApprox(a.T, 0.0));
}

}  // namespace
}  // namespace sgraphs
