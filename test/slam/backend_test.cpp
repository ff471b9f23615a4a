// Ceres factors (residual zero at ground truth; Jacobians against numerical differentiation
// on the manifolds) and the backend (drift removed on a synthetic plane graph; gauge fixed;
// windowed and asynchronous runs agree with the synchronous one).
#include <gtest/gtest.h>

#include <ceres/manifold.h>
#include <ceres/product_manifold.h>
#include <ceres/sphere_manifold.h>

#include <algorithm>
#include <memory>
#include <random>

#include "agent/slam/backend.hpp"
#include "agent/slam/factors/floor_room_factor.hpp"
#include "agent/slam/factors/odometry_factor.hpp"
#include "agent/slam/factors/pose_plane_factor.hpp"
#include "agent/slam/factors/room_four_planes_factor.hpp"
#include "agent/slam/factors/room_two_planes_factor.hpp"

namespace sgraphs::slam {
namespace {

using PlaneManifold = ceres::ProductManifold<ceres::SphereManifold<3>, ceres::EuclideanManifold<1>>;

Eigen::Vector4d qOf(const Isometry3& T) { return Eigen::Quaterniond(T.linear()).coeffs(); }
Eigen::Vector4d planeVec(const Plane& p) { return Eigen::Vector4d(p.n.x(), p.n.y(), p.n.z(), p.d); }

Plane unitPlane(const Vector3& n, double d) { return Plane{n.normalized(), d}; }

// Evaluates the factor and checks its Jacobians on the manifolds against central differences:
// J_local = J_ambient * PlusJacobian must equal d r(x [+] delta) / d delta at delta = 0. (Our
// own check: ceres::GradientChecker compares relative errors, which fail spuriously on
// entries that are exactly zero in one and 1e-17 in the other.)
void checkFactor(std::unique_ptr<ceres::CostFunction> cost, std::vector<double*> params,
                 const std::vector<const ceres::Manifold*>& manifolds, double expect_zero) {
  const int nr = cost->num_residuals();
  const std::vector<int32_t>& sizes = cost->parameter_block_sizes();
  std::vector<double> residual(nr);
  std::vector<std::vector<double>> jac(sizes.size());
  std::vector<double*> jac_ptrs;
  for (size_t i = 0; i < sizes.size(); ++i) {
    jac[i].resize(nr * sizes[i]);
    jac_ptrs.push_back(jac[i].data());
  }
  ASSERT_TRUE(cost->Evaluate(params.data(), residual.data(), jac_ptrs.data()));
  if (expect_zero >= 0.0) {
    for (double r : residual) EXPECT_NEAR(r, 0.0, expect_zero);
  }
  constexpr double kStep = 1e-6;
  for (size_t i = 0; i < sizes.size(); ++i) {
    const int ambient = sizes[i];
    const int tangent = manifolds[i] ? manifolds[i]->TangentSize() : ambient;
    Eigen::MatrixXd plus_jacobian = Eigen::MatrixXd::Identity(ambient, tangent);
    if (manifolds[i]) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> pj(ambient, tangent);
      ASSERT_TRUE(manifolds[i]->PlusJacobian(params[i], pj.data()));
      plus_jacobian = pj;
    }
    const Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> J(
        jac[i].data(), nr, ambient);
    const Eigen::MatrixXd analytic = J * plus_jacobian;
    const std::vector<double> x0(params[i], params[i] + ambient);
    for (int t = 0; t < tangent; ++t) {
      Eigen::VectorXd r_plus(nr), r_minus(nr);
      for (double sign : {1.0, -1.0}) {
        Eigen::VectorXd delta = Eigen::VectorXd::Zero(tangent);
        delta(t) = sign * kStep;
        std::vector<double> x(ambient);
        if (manifolds[i]) {
          ASSERT_TRUE(manifolds[i]->Plus(x0.data(), delta.data(), x.data()));
        } else {
          for (int a = 0; a < ambient; ++a) x[a] = x0[a] + delta(a);
        }
        std::copy(x.begin(), x.end(), params[i]);
        ASSERT_TRUE(cost->Evaluate(params.data(), (sign > 0 ? r_plus : r_minus).data(), nullptr));
      }
      std::copy(x0.begin(), x0.end(), params[i]);
      const Eigen::VectorXd numeric = (r_plus - r_minus) / (2.0 * kStep);
      const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
      EXPECT_LT((analytic.col(t) - numeric).cwiseAbs().maxCoeff(), 1e-5 * scale)
          << "block " << i << " tangent " << t << "\nanalytic " << analytic.col(t).transpose()
          << "\nnumeric  " << numeric.transpose();
    }
  }
}

struct PoseBlocks {
  Eigen::Vector4d q;
  Eigen::Vector3d t;
  explicit PoseBlocks(const Isometry3& T) : q(qOf(T)), t(T.translation()) {}
};

TEST(Factors, OdometryIsZeroAtTruthAndItsJacobianMatchesNumerics) {
  const Isometry3 T_map_a = makePose(1.0, -2.0, 0.3, 0.7) * Eigen::AngleAxisd(0.05, Vector3::UnitX());
  const Isometry3 T_map_b = makePose(2.5, -1.0, 0.35, 1.1);
  const Isometry3 T_a_b = T_map_a.inverse() * T_map_b;
  OdometryFactor::Matrix6 S = OdometryFactor::Matrix6::Identity() * 10.0;
  PoseBlocks a(T_map_a), b(T_map_b);
  ceres::EigenQuaternionManifold qm;
  const std::vector<const ceres::Manifold*> m = {&qm, nullptr, &qm, nullptr};
  checkFactor(std::unique_ptr<ceres::CostFunction>(OdometryFactor::Create(
                  Eigen::Quaterniond(T_a_b.linear()), T_a_b.translation(), S)),
              {a.q.data(), a.t.data(), b.q.data(), b.t.data()}, m, 1e-9);
  // Off the truth: non-zero, Jacobian still right.
  PoseBlocks c(makePose(2.7, -0.8, 0.3, 1.3));
  checkFactor(std::unique_ptr<ceres::CostFunction>(OdometryFactor::Create(
                  Eigen::Quaterniond(T_a_b.linear()), T_a_b.translation(), S)),
              {a.q.data(), a.t.data(), c.q.data(), c.t.data()}, m, -1.0);
}

TEST(Factors, PosePlaneIsZeroAtTruthForWallsAndFloorsAndItsJacobianMatchesNumerics) {
  const Isometry3 T_map_k = makePose(3.0, 1.0, 1.2, -0.4) * Eigen::AngleAxisd(0.03, Vector3::UnitY());
  ceres::EigenQuaternionManifold qm;
  PlaneManifold pm;
  const std::vector<const ceres::Manifold*> m = {&qm, nullptr, &pm};
  for (const Plane& plane_map : {unitPlane({0.98, 0.2, 0.0}, -4.0), unitPlane({0, 0, 1}, 0.1),
                                 unitPlane({0, 0, -1}, 2.6)}) {
    const Plane measured = transformPlane(T_map_k.inverse(), plane_map);
    const Vector3 centroid = -measured.d * measured.n + 3.0 * tangentBasis(measured.n).col(0);
    PoseBlocks k(T_map_k);
    Eigen::Vector4d p = planeVec(plane_map);
    checkFactor(std::unique_ptr<ceres::CostFunction>(
                    PosePlaneFactor::Create(measured, centroid, Eigen::Matrix3d::Identity() * 20.0)),
                {k.q.data(), k.t.data(), p.data()}, m, 1e-9);
    PoseBlocks off(makePose(3.2, 0.8, 1.1, -0.3));
    checkFactor(std::unique_ptr<ceres::CostFunction>(
                    PosePlaneFactor::Create(measured, centroid, Eigen::Matrix3d::Identity() * 20.0)),
                {off.q.data(), off.t.data(), p.data()}, m, -1.0);
  }
}

// A floor fitted to points 3 m ahead with its normal 1 deg off: the offset error is taken where
// the points were (none), not below the sensor (5 cm); only the normal residuals see the tilt.
TEST(Factors, PosePlaneOffsetIsTakenAtTheMeasuredPoints) {
  const Plane floor_map = unitPlane({0, 0, 1}, 0.6);
  const Vector3 centroid(3.0, 0.0, -0.6);
  const Vector3 tilted_n = Eigen::AngleAxisd(M_PI / 180.0, Vector3::UnitY()) * Vector3::UnitZ();
  const Plane measured{tilted_n, -tilted_n.dot(centroid)};
  PoseBlocks k(Isometry3::Identity());
  Eigen::Vector4d p = planeVec(floor_map);
  std::unique_ptr<ceres::CostFunction> f(PosePlaneFactor::Create(measured, centroid, Eigen::Matrix3d::Identity()));
  const double* blocks[] = {k.q.data(), k.t.data(), p.data()};
  double r[3];
  ASSERT_TRUE(f->Evaluate(blocks, r, nullptr));
  EXPECT_NEAR(std::hypot(r[0], r[1]), M_PI / 180.0, 1e-4);
  EXPECT_NEAR(r[2], 0.0, 1e-3);
  EXPECT_GT(std::abs(measured.d - floor_map.d), 0.05);  // what an offset at the origin would see
}

TEST(Factors, RoomFactorsAreZeroAtTheTrueCentreAndTheirJacobiansMatchNumerics) {
  // A 6 x 4 m room centred at (2, -1), rotated by 20 deg; inward-facing walls.
  const double yaw = 20.0 * M_PI / 180.0;
  const Vector3 ex(std::cos(yaw), std::sin(yaw), 0.0), ey(-std::sin(yaw), std::cos(yaw), 0.0);
  const Vector3 c(2.0, -1.0, 0.0);
  auto wall = [&](const Vector3& n, double half) { return unitPlane(n, -n.dot(c) + half); };
  Eigen::Vector4d x1 = planeVec(wall(ex, 3.0)), x2 = planeVec(wall(-ex, 3.0));
  Eigen::Vector4d y1 = planeVec(wall(ey, 2.0)), y2 = planeVec(wall(-ey, 2.0));
  Eigen::Vector3d centre = c;
  PlaneManifold pm;
  checkFactor(std::unique_ptr<ceres::CostFunction>(RoomFourPlanesFactor::Create(0.1)),
              {centre.data(), x1.data(), x2.data(), y1.data(), y2.data()},
              {nullptr, &pm, &pm, &pm, &pm}, 1e-9);
  checkFactor(std::unique_ptr<ceres::CostFunction>(RoomTwoPlanesFactor::Create(0.1, ex, c)),
              {centre.data(), y1.data(), y2.data()}, {nullptr, &pm, &pm}, 1e-9);
  // Off-centre: the residual is the offset from each mid-plane.
  Eigen::Vector3d moved = c + 0.3 * ex - 0.2 * ey;
  std::unique_ptr<ceres::CostFunction> f(RoomFourPlanesFactor::Create(0.1));
  double r[2];
  double* ps[] = {moved.data(), x1.data(), x2.data(), y1.data(), y2.data()};
  ASSERT_TRUE(f->Evaluate(ps, r, nullptr));
  EXPECT_NEAR(r[0], 0.3 / 0.1, 1e-9);
  EXPECT_NEAR(r[1], -0.2 / 0.1, 1e-9);
  checkFactor(std::move(f), {moved.data(), x1.data(), x2.data(), y1.data(), y2.data()},
              {nullptr, &pm, &pm, &pm, &pm}, -1.0);
  // Two-wall: across the corridor (y-pair, axis ex) the mid-plane offset, along it the prior.
  std::unique_ptr<ceres::CostFunction> g(RoomTwoPlanesFactor::Create(0.1, ex, c, 10.0));
  double* gs[] = {moved.data(), y1.data(), y2.data()};
  ASSERT_TRUE(g->Evaluate(gs, r, nullptr));
  EXPECT_NEAR(r[0], -0.2 / 0.1, 1e-9);
  EXPECT_NEAR(r[1], 0.3 / 10.0, 1e-9);
  checkFactor(std::move(g), {moved.data(), y1.data(), y2.data()}, {nullptr, &pm, &pm}, -1.0);
}

TEST(Factors, FloorRoomIsZeroOnTheFloorAndItsJacobianMatchesNumerics) {
  Eigen::Vector4d floor(0.01, 0.0, 1.0, 0.0);
  floor.head<3>().normalize();
  floor(3) = 0.2;  // ground at about z = -0.2
  Eigen::Vector3d centre(3.0, 1.0, 0.0);
  centre.z() = -(floor(0) * centre.x() + floor(1) * centre.y() + floor(3)) / floor(2);
  PlaneManifold pm;
  checkFactor(std::unique_ptr<ceres::CostFunction>(FloorRoomFactor::Create(0.05)),
              {floor.data(), centre.data()}, {&pm, nullptr}, 1e-9);
  centre.z() += 0.1;
  checkFactor(std::unique_ptr<ceres::CostFunction>(FloorRoomFactor::Create(0.05)),
              {floor.data(), centre.data()}, {&pm, nullptr}, -1.0);
}

// A robot walks a 6 x 4 m rectangle inside a room twice; odometry drifts (scale and yaw);
// every keyframe observes the four walls and the floor exactly.
struct SyntheticGraph {
  BackendGraph graph;
  std::vector<Isometry3> truth;
};

SyntheticGraph makeGraph(int keyframes, unsigned seed) {
  SyntheticGraph s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  const std::vector<Plane> planes = {unitPlane({1, 0, 0}, 1.0), unitPlane({-1, 0, 0}, 7.0),
                                     unitPlane({0, 1, 0}, 1.0), unitPlane({0, -1, 0}, 5.0),
                                     unitPlane({0, 0, 1}, 1.0)};
  Isometry3 T_odom = makePose(0.0, 0.0, 0.0, 0.0);
  for (int k = 0; k < keyframes; ++k) {
    const double arc = std::fmod(k * 0.8, 20.0);  // position along a 20 m loop
    Vector3 p;
    double yaw;
    if (arc < 6) {
      p = {arc, 0, 0}, yaw = 0;
    } else if (arc < 10) {
      p = {6, arc - 6, 0}, yaw = M_PI / 2;
    } else if (arc < 16) {
      p = {16 - arc, 4, 0}, yaw = M_PI;
    } else {
      p = {0, 20 - arc, 0}, yaw = -M_PI / 2;
    }
    const Isometry3 T = makePose(p.x(), p.y(), p.z(), yaw);
    if (k > 0) {
      const Isometry3 step = s.truth.back().inverse() * T;
      const double dist = step.translation().norm();
      Isometry3 noisy = step;
      noisy.translation() *= 1.02;
      noisy = noisy * makePose(0.01 * dist * n01(rng), 0.01 * dist * n01(rng), 0.0,
                               (0.1 + 0.05 * n01(rng)) * dist * M_PI / 180.0);
      T_odom = T_odom * noisy;
    }
    s.truth.push_back(T);
    s.graph.T_odom_keyframe.push_back(T_odom);
    s.graph.T_map_keyframe.push_back(T_odom);
    for (size_t i = 0; i < planes.size(); ++i) {
      PlaneObservation o;
      o.keyframe = k;
      o.plane = static_cast<int>(i);
      o.plane_keyframe = transformPlane(T.inverse(), planes[i]);
      s.graph.observations.push_back(o);
    }
  }
  // Landmarks start where the drifting first sightings put them.
  s.graph.planes_map.resize(planes.size());
  for (const PlaneObservation& o : s.graph.observations)
    if (o.keyframe == 0) s.graph.planes_map[o.plane] = planes[o.plane];
  Room room;
  room.kind = RoomKind::kFourWall;
  room.planes = {0, 1, 2, 3};
  room.centre_map = {2.8, 2.2, -1.2};
  s.graph.rooms.push_back(room);
  s.graph.floor_plane = 4;
  return s;
}

double maxError(const std::vector<Isometry3>& a, const std::vector<Isometry3>& b) {
  double e = 0.0;
  for (size_t i = 0; i < a.size(); ++i) e = std::max(e, (a[i].translation() - b[i].translation()).norm());
  return e;
}

TEST(Backend, FullOptimisationRemovesOdometryDriftAndFixesTheGauge) {
  const SyntheticGraph s = makeGraph(60, 3);
  const double odometry_error = maxError(s.graph.T_map_keyframe, s.truth);
  ASSERT_GT(odometry_error, 0.25);
  const BackendResult r = optimiseGraph(s.graph, BackendConfig{}, true);
  ASSERT_TRUE(r.usable);
  // Not exactly zero: the odometry's systematic 2 % scale error is weighed against the walls.
  EXPECT_LT(maxError(r.T_map_keyframe, s.truth), 0.04);
  EXPECT_TRUE(r.T_map_keyframe[0].isApprox(s.graph.T_map_keyframe[0], 1e-12));
  EXPECT_NEAR(r.room_centres_map[0].x(), 3.0, 0.02);
  EXPECT_NEAR(r.room_centres_map[0].y(), 2.0, 0.02);
  EXPECT_NEAR(r.room_centres_map[0].z(), -1.0, 0.02);  // on the floor plane z = -1
  EXPECT_NEAR(r.planes_map[1].d, 7.0, 0.02);
}

TEST(Backend, WindowedOptimisationMovesOnlyTheWindow) {
  // The first 30 keyframes are already optimised; 10 new ones arrive on drifting odometry.
  SyntheticGraph s = makeGraph(40, 4);
  BackendGraph first = s.graph;
  first.T_map_keyframe.resize(30);
  first.T_odom_keyframe.resize(30);
  first.observations.erase(std::remove_if(first.observations.begin(), first.observations.end(),
                                          [](const PlaneObservation& o) { return o.keyframe >= 30; }),
                           first.observations.end());
  const BackendResult optimised = optimiseGraph(first, BackendConfig{}, true);
  ASSERT_TRUE(optimised.usable);
  std::vector<Isometry3> truth30(s.truth.begin(), s.truth.begin() + 30);
  EXPECT_LT(maxError(optimised.T_map_keyframe, truth30), 0.05);
  for (int k = 0; k < 40; ++k)
    s.graph.T_map_keyframe[k] =
        k < 30 ? optimised.T_map_keyframe[k]
               : optimised.T_map_keyframe[29] * s.graph.T_odom_keyframe[29].inverse() *
                     s.graph.T_odom_keyframe[k];
  s.graph.planes_map = optimised.planes_map;
  BackendConfig config;
  config.window_keyframes = 10;
  const BackendResult r = optimiseGraph(s.graph, config, false);
  ASSERT_TRUE(r.usable);
  EXPECT_EQ(r.free_keyframes, 10);
  for (int k = 0; k < 30; ++k) EXPECT_TRUE(r.T_map_keyframe[k].isApprox(s.graph.T_map_keyframe[k]));
  double before = 0.0, after = 0.0;
  for (int k = 30; k < 40; ++k) {
    before += (s.graph.T_map_keyframe[k].translation() - s.truth[k].translation()).norm();
    after += (r.T_map_keyframe[k].translation() - s.truth[k].translation()).norm();
  }
  EXPECT_GT(before, 0.1);
  EXPECT_LT(after, 0.4 * before);
}

TEST(Backend, WorkerGivesTheSameResultAsTheSynchronousCall) {
  const SyntheticGraph s = makeGraph(30, 5);
  const BackendResult sync = optimiseGraph(s.graph, BackendConfig{}, true);
  Backend backend{BackendConfig{}};
  ASSERT_TRUE(backend.submit(s.graph, true));
  backend.waitIdle();
  const std::optional<BackendResult> async = backend.takeResult();
  ASSERT_TRUE(async.has_value());
  EXPECT_FALSE(backend.takeResult().has_value());
  EXPECT_LT(maxError(async->T_map_keyframe, sync.T_map_keyframe), 1e-9);
}

}  // namespace
}  // namespace sgraphs::slam
