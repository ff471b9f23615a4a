// Peer map fusion (paper §III-D): a synthetic floor (four four-wall rooms and a corridor) is
// expressed in two agents' map frames with small independent noise; associatePeer must pair
// the right vertices, refineAlignment must recover the true T_a_b from a perturbed prior.
#include "agent/slam/peer_alignment.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "test/slam/synthetic_world.hpp"

namespace sgraphs::slam {
namespace {

using testing::boxRoom;
using testing::Wall;

constexpr double kDeg = M_PI / 180.0;

struct WorldRoom {
  RoomKind kind;
  std::vector<int> walls;  // indices into the floor's walls
  Vector3 centre;
  Vector3 axis = Vector3::UnitX();  // corridors
};

// World frame, top-down (walls face the inside, as boxRoom lists them):
//   R3 [0,6]x[6.1,10]      R4 [6.1,10]x[6.1,10]
//   corridor y in [4.1, 6], x in [0, 10]
//   R0 [0,5]x[0,4]         R1 [5.1,10]x[0,4]
// R0/R1 share collinear south and north walls; R0's north wall (y = 4, facing -y) and the
// corridor's south wall (y = 4.1, facing +y) are the two faces of one 10 cm wall.
struct Floor {
  std::vector<Wall> walls;
  std::vector<WorldRoom> rooms;
};

void addBox(Floor& floor, double x0, double y0, double x1, double y1) {
  const int first = static_cast<int>(floor.walls.size());
  for (const Wall& w : boxRoom(x0, y0, x1, y1)) floor.walls.push_back(w);
  floor.rooms.push_back({RoomKind::kFourWall, {first, first + 1, first + 2, first + 3},
                         Vector3(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0)});
}

Floor makeFloor() {
  Floor floor;
  addBox(floor, 0.0, 0.0, 5.0, 4.0);
  addBox(floor, 5.1, 0.0, 10.0, 4.0);
  const int first = static_cast<int>(floor.walls.size());
  floor.walls.push_back({{0.0, 4.1}, {10.0, 4.1}});
  floor.walls.push_back({{10.0, 6.0}, {0.0, 6.0}});
  floor.rooms.push_back({RoomKind::kTwoWall, {first, first + 1}, Vector3(5.0, 5.05, 0.0)});
  addBox(floor, 0.0, 6.1, 6.0, 10.0);
  addBox(floor, 6.1, 6.1, 10.0, 10.0);
  return floor;
}

// Wall 0..3 of room r (S, E, N, W for four-wall rooms).
int wallOf(const Floor& floor, int room, int k) { return floor.rooms[room].walls[k]; }

constexpr int kR0 = 0, kR1 = 1, kCorridor = 2, kR3 = 3, kR4 = 4;
constexpr int kSouth = 0, kNorth = 2;

Plane worldPlane(const Wall& w) {
  const Eigen::Vector2d u = (w.b - w.a).normalized();
  Plane p;
  p.n = Vector3(-u.y(), u.x(), 0.0);  // the face to the left of a -> b
  p.d = -p.n.head<2>().dot(w.a);
  return p;
}

// The two agents number their vertices differently; these give each one's id of a world wall
// or room, so that associations are checked against the truth.
int localPlaneId(int wall) { return wall; }
int peerPlaneId(int wall) { return 100 + 3 * (20 - wall); }
int localRoomId(int room) { return room; }
int peerRoomId(int room) { return 50 + 2 * (5 - room); }

struct MapOptions {
  std::vector<int> rooms;            // world rooms this map holds (with their walls)
  std::set<int> missing_walls;       // walls of those rooms the map does not hold
  double noise_scale = 1.0;          // noise: 1 cm offsets, 0.05 deg normals, 2 cm centres
  unsigned seed = 1;
};

struct MapLayer {
  std::vector<Room> rooms;
  std::vector<PlaneLandmark> planes;
  PeerMapLayer peer() const { return {rooms, planes}; }
};

// The floor in map frame m (T_m_world), as the front end would hold it: walls with one
// segment at mid height, rooms ordered and sized as the room detector does (x-pair first).
MapLayer expressIn(const Floor& floor, const Isometry3& T_m_world, const MapOptions& options,
                   int (*plane_id)(int), int (*room_id)(int)) {
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  MapLayer layer;
  std::set<int> added;
  for (const int r : options.rooms) {
    for (const int w : floor.rooms[r].walls) {
      if (options.missing_walls.count(w) || !added.insert(w).second) continue;
      const Wall& wall = floor.walls[w];
      PlaneLandmark p;
      p.id = plane_id(w);
      p.kind = PlaneKind::kVertical;
      Plane plane = worldPlane(wall);
      plane.n = expSO3(Vector3(0.0, 0.0, 0.05 * kDeg * options.noise_scale * normal(rng))) * plane.n;
      plane.d += 0.01 * options.noise_scale * normal(rng);
      p.plane_map = transformPlane(T_m_world, plane);
      const double z = 0.5 * (wall.z0 + wall.z1);
      p.segments_map = {{T_m_world * Vector3(wall.a.x(), wall.a.y(), z), T_m_world * Vector3(wall.b.x(), wall.b.y(), z)}};
      p.min_map = p.segments_map[0].a.cwiseMin(p.segments_map[0].b);
      p.max_map = p.segments_map[0].a.cwiseMax(p.segments_map[0].b);
      p.observations = 10;
      layer.planes.push_back(p);
    }
    const WorldRoom& world = floor.rooms[r];
    Room room;
    room.id = room_id(r);
    room.kind = world.kind;
    Vector3 centre = world.centre;
    centre.head<2>() += 0.02 * options.noise_scale * Eigen::Vector2d(normal(rng), normal(rng));
    room.centre_map = T_m_world * centre;
    auto width = [&](int a, int b) { return std::abs(worldPlane(floor.walls[a]).signedDistance(
                                        Vector3(floor.walls[b].a.x(), floor.walls[b].a.y(), 0.0))); };
    if (world.kind == RoomKind::kTwoWall) {
      room.planes = {plane_id(world.walls[0]), plane_id(world.walls[1]), -1, -1};
      room.axis_map = T_m_world.linear() * world.axis;
      room.width_m = width(world.walls[0], world.walls[1]);
      room.length_m = (floor.walls[world.walls[0]].b - floor.walls[world.walls[0]].a).norm();
    } else {
      // Pairs (S, N) and (E, W); the x-pair is the one whose normals are nearer the map's x.
      const std::array<int, 2> sn{world.walls[0], world.walls[2]}, ew{world.walls[1], world.walls[3]};
      const bool sn_is_x = std::abs((T_m_world.linear() * worldPlane(floor.walls[sn[0]]).n).x()) >=
                           std::abs((T_m_world.linear() * worldPlane(floor.walls[ew[0]]).n).x());
      const auto& x = sn_is_x ? sn : ew;
      const auto& y = sn_is_x ? ew : sn;
      room.planes = {plane_id(x[0]), plane_id(x[1]), plane_id(y[0]), plane_id(y[1])};
      room.width_m = width(x[0], x[1]);
      room.length_m = width(y[0], y[1]);
    }
    layer.rooms.push_back(room);
  }
  return layer;
}

using Pairs = std::vector<std::pair<int, int>>;

Pairs sorted(Pairs pairs) {
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

Pairs truePlanePairs(const Floor& floor, const MapLayer& local, const MapLayer& peer) {
  Pairs out;
  for (int w = 0; w < static_cast<int>(floor.walls.size()); ++w) {
    const auto has = [](const MapLayer& m, int id) {
      return std::any_of(m.planes.begin(), m.planes.end(), [&](const PlaneLandmark& p) { return p.id == id; });
    };
    if (has(local, localPlaneId(w)) && has(peer, peerPlaneId(w))) out.emplace_back(localPlaneId(w), peerPlaneId(w));
  }
  return sorted(out);
}

bool associated(const Pairs& pairs, int local_id) {
  return std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == local_id; });
}

Matrix6 diagonalCovariance(double sigma_m, double sigma_deg) {
  Vector6 v;
  v << Vector3::Constant(sigma_m * sigma_m), Vector3::Constant(std::pow(sigma_deg * kDeg, 2));
  return v.asDiagonal();
}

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
  PeerAlignmentConfig config;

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
    return refineAlignment(prior_T, diagonalCovariance(0.3, 3.0), l.rooms, l.planes, p.peer(), config);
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
  expectRecovered(r.T_self_peer, 0.03, 0.2);
  // Gravity-aligned: walls and room centres say nothing about height, roll or pitch.
  EXPECT_NEAR(r.T_self_peer.translation().z(), prior_T.translation().z(), 1e-9);
  EXPECT_LT((r.T_self_peer.linear() * Vector3::UnitZ() - prior_T.linear() * Vector3::UnitZ()).norm(), 1e-9);
  EXPECT_EQ(r.associations.rooms.size(), all.size());
  EXPECT_EQ(sorted(r.associations.planes), truePlanePairs(floor, l, p));
}

TEST_P(PeerAlignment, OneSharedRoomIsEnough) {
  const MapLayer l = local({kR0, kR1, kCorridor}), p = peer({kR1, kR4});
  const RefinedAlignment r = refine(prior(), l, p);
  ASSERT_TRUE(r.refined);
  EXPECT_EQ(r.associations.rooms, (Pairs{{localRoomId(kR1), peerRoomId(kR1)}}));
  expectRecovered(r.T_self_peer, 0.03, 0.2);
}

TEST_P(PeerAlignment, RollAndPitchStayThePriorsWhenGravityAligned) {
  const std::vector<int> all{kR0, kR1, kCorridor, kR3, kR4};
  const MapLayer l = local(all), p = peer(all);
  Isometry3 prior_T = prior();
  prior_T.linear() = prior_T.linear() * expSO3(Vector3(0.4 * kDeg, -0.3 * kDeg, 0.0));
  const RefinedAlignment r = refine(prior_T, l, p);
  ASSERT_TRUE(r.refined);
  // The peer's vertical is where the prior put it; x, y and yaw are still the walls'.
  EXPECT_LT((r.T_self_peer.linear() * Vector3::UnitZ() - prior_T.linear() * Vector3::UnitZ()).norm(), 1e-9);
  expectRecovered(r.T_self_peer, 0.03, 0.2);
}

TEST_P(PeerAlignment, CovarianceIsSymmetricPositiveDefiniteAndTighterThanThePrior) {
  const MapLayer l = local({kR0, kR1, kCorridor}), p = peer({kR0, kR1, kCorridor});
  const Matrix6 prior_covariance = diagonalCovariance(0.3, 3.0);
  const RefinedAlignment r = refine(prior(), l, p);
  ASSERT_TRUE(r.refined);
  const Matrix6& C = r.covariance;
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
  EXPECT_TRUE(r.T_self_peer.isApprox(prior_T, 0.0));
  EXPECT_EQ(r.covariance, diagonalCovariance(0.3, 3.0));
}

TEST_P(PeerAlignment, SharedWallsWithoutASharedRoomDoNotMoveThePrior) {
  // The peer holds R0's walls but did not detect R0 as a room: room_walls_only uses none.
  MapLayer p = peer({kR0});
  p.rooms.clear();
  const MapLayer l = local({kR0});
  const Isometry3 prior_T = prior();
  const RefinedAlignment r = refine(prior_T, l, p);
  EXPECT_TRUE(r.associations.rooms.empty());
  EXPECT_LT(logSE3(prior_T.inverse() * r.T_self_peer).norm(), 1e-9);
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
    const Isometry3 T_world_b_est = T_world_a * r.T_self_peer;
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
  PeerAlignmentConfig config;
  config.prior_sigma_m = 0.05;
  config.prior_sigma_deg = 1.0;
  // A VGICP-like inverse Hessian: arbitrary scale, one direction (y) poorly constrained.
  Matrix6 hessian_inverse = Matrix6::Zero();
  hessian_inverse.topLeftCorner<3, 3>() << 4e-6, 1e-6, 0, 1e-6, 9e-6, 0, 0, 0, 1e-6;
  hessian_inverse.bottomRightCorner<3, 3>() = Matrix3::Identity() * 1e-9;
  hessian_inverse(5, 5) = 2e-3;  // yaw: well above the floor once scaled
  const Matrix6 C = scaledPriorCovariance(hessian_inverse, config);
  EXPECT_NEAR(std::sqrt(C.diagonal().head<3>().maxCoeff()), 0.05, 1e-12);
  EXPECT_NEAR(std::sqrt(C(1, 1)), 0.05, 1e-12);  // y was the loosest
  // The shape is kept: the translational block is scaled, not replaced.
  EXPECT_LT((C.topLeftCorner<3, 3>() - hessian_inverse.topLeftCorner<3, 3>() * (0.0025 / 9e-6)).norm(), 1e-12);
  for (int i = 3; i < 6; ++i) EXPECT_GE(std::sqrt(C(i, i)), 1.0 * kDeg * (1 - 1e-12)) << i;
  EXPECT_NEAR(std::sqrt(C(3, 3)), 1.0 * kDeg, 1e-12);      // floored
  EXPECT_NEAR(C(5, 5), 2e-3 * (0.0025 / 9e-6), 1e-12);      // scaled, above the floor
  EXPECT_TRUE(Eigen::LLT<Matrix6>(C).info() == Eigen::Success);
}

TEST(ScaledPriorCovariance, DegenerateInputBecomesIsotropic) {
  PeerAlignmentConfig config;
  Matrix6 bad = Matrix6::Identity();
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  for (const Matrix6& input : {bad, Matrix6::Zero().eval()}) {
    const Matrix6 C = scaledPriorCovariance(input, config);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::sqrt(C(i, i)), config.prior_sigma_m, 1e-12);
    for (int i = 3; i < 6; ++i) EXPECT_GE(std::sqrt(C(i, i)), config.prior_sigma_deg * kDeg) << i;
    EXPECT_TRUE(Eigen::LLT<Matrix6>(C).info() == Eigen::Success);
  }
}

}  // namespace
}  // namespace sgraphs::slam
