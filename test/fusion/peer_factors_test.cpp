// Peer alignment factors (agent/slam/factors/peer_room_factor.hpp, peer_plane_factor.hpp): zero
// where the peer's vertex, taken through the true T_self_peer, is ours; Jacobians against central
// differences in the right perturbation xi (a Euclidean 6-vector).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "agent/slam/factors/peer_plane_factor.hpp"
#include "agent/slam/factors/peer_room_factor.hpp"
#include "agent/slam/factors/right_perturbation.hpp"

namespace sgraphs::slam {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The linearisation point and the perturbation that takes it to the truth.
const Isometry3 kT0 = makePose(3.0, -1.5, 0.2, 40.0 * kDeg);
const double kXiTrue[6] = {0.12, -0.08, 0.03, 0.004, -0.003, 0.05};

// The point of the plane nearest p.
Vector3 onPlane(const Plane& plane, const Vector3& p) { return p - plane.signedDistance(p) * plane.n; }

Isometry3 truth() { return rightPerturbed(kT0, kXiTrue); }

std::vector<double> evaluate(const ceres::CostFunction& cost, const double* xi, double* jacobian = nullptr) {
  std::vector<double> r(cost.num_residuals());
  const double* params[] = {xi};
  double* jacobians[] = {jacobian};
  EXPECT_TRUE(cost.Evaluate(params, r.data(), jacobian ? jacobians : nullptr));
  return r;
}

// Residual at the truth within `zero` (negative: not checked), Jacobian within 1e-6 of numerics.
void checkFactor(const ceres::CostFunction& cost, const double* xi, double zero) {
  const int n = cost.num_residuals();
  std::vector<double> jacobian(n * 6);
  const auto r = evaluate(cost, xi, jacobian.data());
  if (zero >= 0.0) {
    for (const double v : r) EXPECT_NEAR(v, 0.0, zero);
  }
  constexpr double kStep = 1e-6;
  for (int k = 0; k < 6; ++k) {
    double plus[6], minus[6];
    std::copy(xi, xi + 6, plus);
    std::copy(xi, xi + 6, minus);
    plus[k] += kStep;
    minus[k] -= kStep;
    const auto rp = evaluate(cost, plus), rm = evaluate(cost, minus);
    for (int i = 0; i < n; ++i) {
      const double numeric = (rp[i] - rm[i]) / (2.0 * kStep);
      EXPECT_NEAR(jacobian[i * 6 + k], numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << "residual " << i << " xi " << k;
    }
  }
}

TEST(PeerFactors, RightPerturbationOfZeroIsTheLinearisationPoint) {
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  EXPECT_TRUE(rightPerturbed(kT0, zero).isApprox(kT0, 1e-15));
  // To first order it is T0 * expSE3(xi).
  const double small[6] = {1e-4, -2e-4, 3e-4, 1e-4, 2e-4, -1e-4};
  Vector6 xi;
  xi << 1e-4, -2e-4, 3e-4, 1e-4, 2e-4, -1e-4;
  EXPECT_LT(logSE3((kT0 * expSE3(xi)).inverse() * rightPerturbed(kT0, small)).norm(), 1e-7);
}

TEST(PeerFactors, RoomIsZeroAtTheTruthAndItsJacobianMatchesNumerics) {
  const Vector3 peer_centre(1.0, 2.0, 0.0);
  const Vector3 local_centre = truth() * peer_centre + Vector3(0.0, 0.0, 0.4);  // heights are free
  const Eigen::Vector2d across = Eigen::Vector2d(-0.6, 0.8);
  for (const bool corridor : {false, true}) {
    const std::unique_ptr<ceres::CostFunction> cost(
        PeerRoomFactor::Create(kT0, local_centre, peer_centre, across, corridor, 0.05));
    checkFactor(*cost, kXiTrue, 1e-9);
    const double off[6] = {0.3, 0.1, -0.2, 0.01, 0.02, -0.1};
    checkFactor(*cost, off, -1.0);
    EXPECT_GT(std::abs(evaluate(*cost, off)[0]), 0.1);
  }
}

TEST(PeerFactors, CorridorIgnoresAnOffsetAlongItsAxis) {
  const Vector3 peer_centre(1.0, 2.0, 0.0);
  const Eigen::Vector2d across(-0.6, 0.8);
  const Vector3 along(0.8, 0.6, 0.0);
  const Vector3 local_centre = truth() * peer_centre + 1.5 * along;
  const std::unique_ptr<ceres::CostFunction> corridor(
      PeerRoomFactor::Create(kT0, local_centre, peer_centre, across, true, 0.05));
  const std::unique_ptr<ceres::CostFunction> room(
      PeerRoomFactor::Create(kT0, local_centre, peer_centre, across, false, 0.05));
  for (const double v : evaluate(*corridor, kXiTrue)) EXPECT_NEAR(v, 0.0, 1e-9);
  EXPECT_NEAR(Eigen::Vector2d(evaluate(*room, kXiTrue)[0], evaluate(*room, kXiTrue)[1]).norm(), 1.5 / 0.05, 1e-6);
}

TEST(PeerFactors, PlaneIsZeroAtTheTruthAndItsJacobianMatchesNumerics) {
  for (const bool vertical : {true, false}) {
    const Plane peer = vertical ? Plane{Vector3(0.6, -0.8, 0.0), 2.0} : Plane{Vector3::UnitZ(), -2.5};
    const Plane local = transformPlane(truth(), peer);  // eq. 5
    const Vector3 point = onPlane(local, Vector3(0.8, 0.6, 1.2));
    const std::unique_ptr<ceres::CostFunction> cost(
        PeerPlaneFactor::Create(kT0, local, point, peer, vertical, 1.0 * kDeg, 0.03));
    checkFactor(*cost, kXiTrue, 1e-9);
    const double off[6] = {0.3, 0.1, -0.2, 0.01, 0.02, -0.1};
    checkFactor(*cost, off, -1.0);
    EXPECT_GT(std::abs(evaluate(*cost, off)[3]), 1.0);  // the offset residual sees the shift
  }
}

TEST(PeerFactors, VerticalWallIgnoresTheTiltOfItsNormal) {
  const Plane peer{Vector3(0.6, -0.8, 0.0), 2.0};
  Plane local = transformPlane(truth(), peer);
  local.n = (local.n + Vector3(0.0, 0.0, 0.02)).normalized();  // our wall leans a little
  const Vector3 point = onPlane(local, Vector3(0.8, 0.6, 1.2));
  const std::unique_ptr<ceres::CostFunction> cost(
      PeerPlaneFactor::Create(kT0, local, point, peer, true, 1.0 * kDeg, 0.03));
  EXPECT_EQ(evaluate(*cost, kXiTrue)[2], 0.0);
}

}  // namespace
}  // namespace sgraphs::slam
