// Peer map fusion (paper §III-D): a synthetic floor (four four-wall rooms and a corridor) is
// expressed in two agents' map frames with small independent noise; associatePeer must pair
// the right vertices, refineAlignment must recover the true T_a_b from a perturbed prior.
#include "agent/fusion/refinement.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "test/fusion/synthetic_floor.hpp"

namespace sgraphs::fusion {
namespace {

using namespace testing;

// Gravity-aligned map frames (x, y, z, yaw) of the two agents in the world.
struct Frames {
  const char* name;
  double yaw_a_deg, yaw_b_deg;
};

class PeerAlignment : public ::testing::TestWithParam<Frames> {
 protected:
  Floor floor = makeFloor();
  Isometry3 T_world_a = makePose(2.0, -1.0, 0.3, GetParam().yaw_a_deg * kDeg);
  Isometry3 T_world_b = makePose(7.0, 9.0, -0.2, GetParam().yaw_b_deg * kDeg);
  Isometry3 T_a_b = T_world_a.inverse() * T_world_b;
  FusionConfig config;

  MapLayer local(const std::vector<int>& rooms, const std::set<int>& missing_walls = {}, double noise = 1.0) const {
    return expressIn(floor, T_world_a.inverse(), {rooms, missing_walls, noise, 1}, localPlaneId, localRoomId);
  }
  MapLayer peer(const std::vector<int>& rooms, const std::set<int>& missing_walls = {}, double noise = 1.0) const {
    // Independent noise: another seed.
    return expressIn(floor, T_world_b.inverse(), {rooms, missing_walls, noise, 2}, peerPlaneId, peerRoomId);
  }
  // The truth off by 0.3 m in x, y and 3 deg in yaw (and `dz` in height).
  Isometry3 prior(double dz = 0.0) const { return makePose(0.24, -0.18, dz, 3.0 * kDeg) * T_a_b; }

  RefinedAlignment refine(const Isometry3& prior_T, const MapLayer& l, const MapLayer& p) const {
    return refineAlignment({prior_T, diagonalCovariance(0.3, 3.0)}, l.rooms, l.planes, p.peer(), config);
  }

  void expectRecovered(const Isometry3& T, double tolerance_m, double tolerance_deg) const {
    const Isometry3 error = T_a_b.inverse() * T;
    EXPECT_LT(error.translation().head<2>().norm(), tolerance_m);
    EXPECT_LT(std::abs(wrapAngle(yawOf(T) - yawOf(T_a_b))), tolerance_deg * kDeg);
  }
};

TEST_P(PeerAlignment, AssociatesEveryRoomAndWallWithItsOwnAtTheTrueTransform) {
  const std::vector<int> all{kR0, kR1, kCorridor, kR3, kR4};
  const MapLayer l = local(all), p = peer(all);
  const PeerAssociations a = associatePeer(T_a_b, l.rooms, l.planes, p.peer(), config);
  Pairs rooms;
  for (const int r : all) rooms.emplace_back(localRoomId(r), peerRoomId(r));
  EXPECT_EQ(sorted(a.rooms), sorted(rooms));
  EXPECT_EQ(sorted(a.planes), truePlanePairs(floor, l, p));
  EXPECT_EQ(a.planes.size(), floor.walls.size());
}

TEST_P(PeerAlignment, CollinearWallsOfNeighbouringRoomsAreNotMerged) {
  // The peer lacks R0's south wall; R1's, on the same line 10 cm further, must not stand in.
  const int r0_south = wallOf(floor, kR0, kSouth), r1_south = wallOf(floor, kR1, kSouth);
  const MapLayer l = local({kR0, kR1}), p = peer({kR0, kR1}, {r0_south});
  const PeerAssociations a = associatePeer(T_a_b, l.rooms, l.planes, p.peer(), config);
  EXPECT_FALSE(associated(a.planes, localPlaneId(r0_south)));
  EXPECT_TRUE(associated(a.planes, localPlaneId(r1_south)));
  EXPECT_EQ(sorted(a.planes), truePlanePairs(floor, l, p));
}

TEST_P(PeerAlignment, OppositeFacesOfOneWallAreNotAssociated) {
  // R0's north face (y = 4, facing -y) and the corridor's south face (y = 4.1, facing +y)
  // overlap along the whole of R0 and are 10 cm apart; each map lacks one of them.
  const int r0_north = wallOf(floor, kR0, kNorth), corridor_south = wallOf(floor, kCorridor, 0);
  const MapLayer l = local({kR0, kCorridor}, {corridor_south});
  const MapLayer p = peer({kR0, kCorridor}, {r0_north});
  const PeerAssociations a = associatePeer(T_a_b, l.rooms, l.planes, p.peer(), config);
  EXPECT_FALSE(associated(a.planes, localPlaneId(r0_north)));
  EXPECT_EQ(sorted(a.planes), truePlanePairs(floor, l, p));
  EXPECT_EQ(a.planes.size(), 4u);  // R0's S, E, W and the corridor's north wall
}

TEST_P(PeerAlignment, RoomsOfAnotherKindOrSizeAreNotAssociated) {
  const MapLayer l = local({kR0, kR1, kR3, kR4});
  MapLayer p = peer({kR0, kR1, kR3, kR4});
  for (Room& room : p.rooms) {
    if (room.id == peerRoomId(kR3)) {  // seen by the peer as a two-wall room
      room.kind = RoomKind::kTwoWall;
      room.planes[2] = room.planes[3] = -1;
      room.axis_map = (T_world_b.inverse().linear() * Vector3::UnitY()).normalized();
    }
    if (room.id == peerRoomId(kR4)) room.width_m -= 1.0, room.length_m -= 0.2;  // a smaller room, same centre
  }
  const PeerAssociations a = associatePeer(T_a_b, l.rooms, l.planes, p.peer(), config);
  EXPECT_EQ(sorted(a.rooms), sorted({{localRoomId(kR0), peerRoomId(kR0)}, {localRoomId(kR1), peerRoomId(kR1)}}));
}

TEST_P(PeerAlignment, RefinementRecoversTheTransformFromAPerturbedPrior) {
  const std::vector<int> all{kR0, kR1, kCorridor, kR3, kR4};
  const MapLayer l = local(all), p = peer(all);
  const Isometry3 prior_T = prior(0.05);
  const RefinedAlignment r = refine(prior_T, l, p);
  ASSERT_TRUE(r.refined);
  expectRecovered(r.T_self_peer.T, 0.03, 0.2);
  // Gravity-aligned: walls and room centres say nothing about height, roll or pitch.
  EXPECT_NEAR(r.T_self_peer.T.translation().z(), prior_T.translation().z(), 1e-9);
  EXPECT_LT((r.T_self_peer.T.linear() * Vector3::UnitZ() - prior_T.linear() * Vector3::UnitZ()).norm(), 1e-9);
  EXPECT_EQ(r.associations.rooms.size(), all.size());
  EXPECT_EQ(sorted(r.associations.planes), truePlanePairs(floor, l, p));
}

TEST_P(PeerAlignment, OneSharedRoomIsEnough) {
  const MapLayer l = local({kR0, kR1, kCorridor}), p = peer({kR1, kR4});
  const RefinedAlignment r = refine(prior(), l, p);
  ASSERT_TRUE(r.refined);
  EXPECT_EQ(r.associations.rooms, (Pairs{{localRoomId(kR1), peerRoomId(kR1)}}));
  expectRecovered(r.T_self_peer.T, 0.03, 0.2);
}

TEST_P(PeerAlignment, RollAndPitchStayThePriorsWhenGravityAligned) {
  const std::vector<int> all{kR0, kR1, kCorridor, kR3, kR4};
  const MapLayer l = local(all), p = peer(all);
  Isometry3 prior_T = prior();
  prior_T.linear() = prior_T.linear() * expSO3(Vector3(0.4 * kDeg, -0.3 * kDeg, 0.0));
  const RefinedAlignment r = refine(prior_T, l, p);
  ASSERT_TRUE(r.refined);
  // The peer's vertical is where the prior put it; x, y and yaw are still the walls'.
  EXPECT_LT((r.T_self_peer.T.linear() * Vector3::UnitZ() - prior_T.linear() * Vector3::UnitZ()).norm(), 1e-9);
  expectRecovered(r.T_self_peer.T, 0.03, 0.2);
}

TEST_P(PeerAlignment, CovarianceIsSymmetricPositiveDefiniteAndTighterThanThePrior) {
  const MapLayer l = local({kR0, kR1, kCorridor}), p = peer({kR0, kR1, kCorridor});
  const Matrix6 prior_covariance = diagonalCovariance(0.3, 3.0);
  const RefinedAlignment r = refine(prior(), l, p);
  ASSERT_TRUE(r.refined);
  const Matrix6& C = r.T_self_peer.covariance;
  EXPECT_LT((C - C.transpose()).norm(), 1e-12 * C.norm());
  const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(C);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  for (const int i : {0, 1, 5}) EXPECT_LT(C(i, i), 0.1 * prior_covariance(i, i)) << i;  // x, y, yaw
  for (const int i : {3, 4}) EXPECT_DOUBLE_EQ(C(i, i), prior_covariance(i, i)) << i;     // roll, pitch held
}

TEST_P(PeerAlignment, NoSharedVertexKeepsThePrior) {
  const MapLayer l = local({kR0, kR1}), p = peer({kR3, kR4});
  const Isometry3 prior_T = prior();
  const RefinedAlignment r = refine(prior_T, l, p);
  EXPECT_FALSE(r.refined);
  EXPECT_TRUE(r.associations.rooms.empty());
  EXPECT_TRUE(r.associations.planes.empty());
  EXPECT_TRUE(r.T_self_peer.T.isApprox(prior_T, 0.0));
  EXPECT_EQ(r.T_self_peer.covariance, diagonalCovariance(0.3, 3.0));
}

TEST_P(PeerAlignment, SharedWallsWithoutASharedRoomDoNotMoveThePrior) {
  // The peer holds R0's walls but did not detect R0 as a room: room_walls_only uses none.
  MapLayer p = peer({kR0});
  p.rooms.clear();
  const MapLayer l = local({kR0});
  const Isometry3 prior_T = prior();
  const RefinedAlignment r = refine(prior_T, l, p);
  EXPECT_TRUE(r.associations.rooms.empty());
  EXPECT_LT(logSE3(prior_T.inverse() * r.T_self_peer.T).norm(), 1e-9);
}

// With walls but no room shared there is nothing to refine with (walls enter through the
// shared rooms): refined stays false and T_self_peer is the prior.
TEST_P(PeerAlignment, SharedWallsWithoutASharedRoomAreNotARefinement) {
  MapLayer p = peer({kR0});
  p.rooms.clear();
  const MapLayer l = local({kR0});
  EXPECT_FALSE(refine(prior(), l, p).refined);
}

TEST_P(PeerAlignment, OnlyTheSharedRoomsWallsAlignWhenRoomWallsOnly) {
  // Noise-free maps, but the corridor (no room vertex in the peer's map) is 15 cm off in the
  // peer's, as a drifted part of it would be; R0 and R1 are shared. Their walls alone give
  // the truth; the corridor's walls, if used, pull y (by ~1 cm: the Huber loss caps them).
  Floor drifted = floor;
  for (const int w : drifted.rooms[kCorridor].walls) drifted.walls[w].a.y() += 0.15, drifted.walls[w].b.y() += 0.15;
  const std::vector<int> rooms{kR0, kR1, kCorridor};
  const MapLayer l = local(rooms, {}, 0.0);
  MapLayer p = expressIn(drifted, T_world_b.inverse(), {rooms, {}, 0.0, 2}, peerPlaneId, peerRoomId);
  p.rooms.erase(std::remove_if(p.rooms.begin(), p.rooms.end(), [](const Room& r) { return r.id == peerRoomId(kCorridor); }),
                p.rooms.end());
  // The error along the world's y (the drift's direction), at the peer's map origin.
  const auto yError = [&] {
    const RefinedAlignment r = refine(prior(), l, p);
    const Isometry3 T_world_b_est = T_world_a * r.T_self_peer.T;
    return std::abs(T_world_b_est.translation().y() - T_world_b.translation().y());
  };
  const double y_error_room_walls = yError();
  config.room_walls_only = false;
  const double y_error_all_walls = yError();
  EXPECT_LT(y_error_room_walls, 3e-3);  // the prior (3 deg off) still pulls yaw by ~0.04 deg
  EXPECT_GT(y_error_all_walls, 6e-3);
}

INSTANTIATE_TEST_SUITE_P(Frames, PeerAlignment,
                         ::testing::Values(Frames{"SameHeading", 3.0, -2.0}, Frames{"QuarterTurn", 1.0, 92.0},
                                           Frames{"HalfTurn", -1.0, 178.0}),
                         [](const ::testing::TestParamInfo<Frames>& info) { return info.param.name; });

// Any heading between the maps: each map orders a room's wall pairs by its own x axis, so a
// 5 x 4 m room must still match at 20 or -35 deg (it did not when sizes were rotated as vectors).
INSTANTIATE_TEST_SUITE_P(ArbitraryHeading, PeerAlignment,
                         ::testing::Values(Frames{"FiftyFiveDegrees", 20.0, -35.0}),
                         [](const ::testing::TestParamInfo<Frames>& info) { return info.param.name; });

TEST(ScaledPriorCovariance, LargestTranslationalSigmaIsTheConfiguredOne) {
  FusionConfig config;
  config.prior_sigma_m = 0.05;
  config.prior_sigma_deg = 1.0;
  // A VGICP-like inverse Hessian: arbitrary scale, one direction (y) poorly constrained.
  Matrix6 hessian_inverse = Matrix6::Zero();
  hessian_inverse.topLeftCorner<3, 3>() << 4e-6, 1e-6, 0, 1e-6, 9e-6, 0, 0, 0, 1e-6;
  hessian_inverse.bottomRightCorner<3, 3>() = Matrix3::Identity() * 1e-9;
  hessian_inverse(5, 5) = 2e-3;  // yaw: well above the floor once scaled
  const Matrix6 C = scaledPriorCovariance(hessian_inverse, Vector3::Zero(), config);
  EXPECT_NEAR(std::sqrt(C.diagonal().head<3>().maxCoeff()), 0.05, 1e-12);
  EXPECT_NEAR(std::sqrt(C(1, 1)), 0.05, 1e-12);  // y was the loosest
  // The shape is kept: the translational block is scaled, not replaced.
  EXPECT_LT((C.topLeftCorner<3, 3>() - hessian_inverse.topLeftCorner<3, 3>() * (0.0025 / 9e-6)).norm(), 1e-12);
  for (int i = 3; i < 6; ++i) EXPECT_GE(std::sqrt(C(i, i)), 1.0 * kDeg * (1 - 1e-12)) << i;
  EXPECT_NEAR(std::sqrt(C(3, 3)), 1.0 * kDeg, 1e-12);      // floored
  EXPECT_NEAR(C(5, 5), 2e-3 * (0.0025 / 9e-6), 1e-12);      // scaled, above the floor
  EXPECT_TRUE(Eigen::LLT<Matrix6>(C).info() == Eigen::Success);
}

TEST(ScaledPriorCovariance, HoldsAtTheRoomsTheBrokerRegistered) {
  FusionConfig config;
  // A registration of rooms 40 m from the peer's origin: at the rooms, translation and yaw
  // are known as from one room 5 m across (arbitrary scale); at the origin, yaw's lever arm dominates.
  Isometry3 T_peer_rooms = Isometry3::Identity();
  T_peer_rooms.translation() = Vector3(40.0, -3.0, 0.0);
  Matrix6 at_rooms = Matrix6::Identity() * 1e-6;
  at_rooms.bottomRightCorner<3, 3>() /= 25.0;  // 0.57 deg once scaled: floored to 1 deg
  const Matrix6 at_origin = adjointSE3(T_peer_rooms) * at_rooms * adjointSE3(T_peer_rooms).transpose();
  const Matrix6 C = scaledPriorCovariance(at_origin, T_peer_rooms.translation(), config);
  const Matrix6 back = adjointSE3(T_peer_rooms.inverse()) * C * adjointSE3(T_peer_rooms.inverse()).transpose();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(back(i, i)), config.prior_sigma_m, 1e-9) << i;
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(std::sqrt(back(i, i)), config.prior_sigma_deg * kDeg, 1e-9) << i;
  // The rooms may turn about themselves by the rotational sigma: the origin moves by the lever arm.
  EXPECT_GT(std::sqrt(C(1, 1)), 40.0 * config.prior_sigma_deg * kDeg * 0.99);
  // Scaled at the origin instead, the rooms could hardly turn: the lever arm takes the 5 cm.
  const Matrix6 naive = scaledPriorCovariance(at_origin, Vector3::Zero(), config);
  const Matrix6 naive_at_rooms =
      adjointSE3(T_peer_rooms.inverse()) * naive * adjointSE3(T_peer_rooms.inverse()).transpose();
  const double yaw_given_rooms = 1.0 / naive_at_rooms.inverse()(5, 5);
  EXPECT_LT(std::sqrt(yaw_given_rooms), 0.1 * config.prior_sigma_deg * kDeg);
}

TEST(ScaledPriorCovariance, DegenerateInputBecomesIsotropic) {
  FusionConfig config;
  Matrix6 bad = Matrix6::Identity();
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  for (const Matrix6& input : {bad, Matrix6::Zero().eval()}) {
    const Matrix6 C = scaledPriorCovariance(input, Vector3::Zero(), config);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(C(i, i)), config.prior_sigma_m, 1e-12);
    for (int i = 3; i < 6; ++i) EXPECT_GE(std::sqrt(C(i, i)), config.prior_sigma_deg * kDeg) << i;
    EXPECT_TRUE(Eigen::LLT<Matrix6>(C).info() == Eigen::Success);
  }
}

}  // namespace
}  // namespace sgraphs::fusion
