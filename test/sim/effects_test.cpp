// Simulator effects (scenario `effects:`): each one changes scans or odometry by what it should,
// measured against the ground truth of the building and the trajectory; all off changes nothing.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/dataset_io.hpp"
#include "sim/export.hpp"
#include "sim/sensor_sources.hpp"
#include "sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace sgraphs::sim {
namespace {

constexpr double kDeg = M_PI / 180.0;

Scenario constructionSite() { return loadScenario(test::scenarioPath("construction_site")); }

LidarModel noiseFree(LidarModel m) {
  m.range_sigma = 0.0;
  m.dropout = 0.0;
  return m;
}

struct PlaneFit {
  Vector3 normal = Vector3::UnitZ();
  Vector3 centroid = Vector3::Zero();
  double rms = 0.0, max_abs = 0.0;
};

PlaneFit fitPlane(const std::vector<Vector3>& points) {
  PlaneFit f;
  for (const auto& p : points) f.centroid += p;
  f.centroid /= static_cast<double>(points.size());
  Matrix3 cov = Matrix3::Zero();
  for (const auto& p : points) cov += (p - f.centroid) * (p - f.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(cov);
  f.normal = eig.eigenvectors().col(0);
  double sum_sq = 0.0;
  for (const auto& p : points) {
    const double r = f.normal.dot(p - f.centroid);
    sum_sq += r * r;
    f.max_abs = std::max(f.max_abs, std::abs(r));
  }
  f.rms = std::sqrt(sum_sq / points.size());
  return f;
}

// Distance from p to the nearest box of `boxes` whose surface is not `except` (m).
double distanceToBoxes(const std::vector<Box>& boxes, const Vector3& p, Surface except) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& box : boxes)
    if (box.surface != except) best = std::min(best, test::distanceToBox(box, p));
  return best;
}

// Frames of a robot inside one space.
std::vector<std::size_t> framesIn(const Simulation& sim, const RobotRun& run, const std::string& space) {
  const int index = sim.building().findSpace(space);
  std::vector<std::size_t> frames;
  for (std::size_t k = 0; k < run.frames(); ++k)
    if (sim.building().spaceAt(run.T_world_sensor[k].translation().head<2>()) == index) frames.push_back(k);
  return frames;
}

TEST(Effects, AllOffGivesBitIdenticalScansAndOdometry) {
  Scenario off = constructionSite();
  off.effects.motion_distortion = false;
  off.effects.sway.roll.amplitude_deg = 0.0;
  off.effects.people.count = 0;
  const Simulation clean(constructionSite(), 7), explicit_off(off, 7);
  const RobotRun& a = *clean.robot("a");
  const RobotRun& b = *explicit_off.robot("a");
  for (const std::size_t k : {std::size_t{0}, a.frames() / 2}) {
    EXPECT_TRUE(a.T_odom_sensor[k].isApprox(b.T_odom_sensor[k], 0.0));
    const Scan s1 = clean.scan(a, k), s2 = explicit_off.scan(b, k);
    ASSERT_EQ(s1.points_sensor.size(), s2.points_sensor.size());
    EXPECT_TRUE(s1.time_s.empty());
    for (std::size_t i = 0; i < s1.points_sensor.size(); ++i) ASSERT_EQ(s1.points_sensor[i], s2.points_sensor[i]);
  }
}

// A frame where the robot walks straight on (same heading, full speed) along an axis.
std::size_t straightWalkFrame(const RobotRun& run) {
  for (std::size_t k = 20; k + 2 < run.frames(); ++k) {
    const Isometry3 d = run.T_world_body[k].inverse() * run.T_world_body[k + 1];
    const Isometry3 d2 = run.T_world_body[k + 1].inverse() * run.T_world_body[k + 2];
    const double yaw = yawOf(run.T_world_body[k]);
    const bool axis = std::abs(std::sin(2.0 * yaw)) < 1e-6;
    if (axis && std::abs(yawOf(d)) < 1e-9 && std::abs(yawOf(d2)) < 1e-9 &&
        std::abs(d.translation().x() - run.spec.speed / kFrameRateHz) < 1e-6)
      return k;
  }
  return 0;
}

TEST(Effects, MotionDistortionCastsEachAzimuthFromItsOwnPose) {
  Scenario s = constructionSite();
  s.effects.motion_distortion = true;
  const Simulation clean(constructionSite(), 3), distorted(s, 3);
  const RobotRun& run = *distorted.robot("a");
  const std::size_t k = straightWalkFrame(run);
  ASSERT_GT(k, 0u);
  const Scan c = clean.scan(*clean.robot("a"), k), d = distorted.scan(run, k);
  // Same random stream, every ray hits indoors: the rays pair up one to one.
  ASSERT_EQ(c.points_sensor.size(), d.points_sensor.size());
  ASSERT_EQ(d.time_s.size(), d.points_sensor.size());
  const double sweep = 1.0 / run.lidar.rate_hz;
  EXPECT_GE(d.time_s.front(), 0.0f);
  EXPECT_LT(d.time_s.front(), 1e-4);
  EXPECT_GT(d.time_s.back(), 0.999 * sweep);
  EXPECT_LT(d.time_s.back(), sweep);
  for (std::size_t i = 1; i < d.time_s.size(); ++i) ASSERT_GE(d.time_s[i], d.time_s[i - 1]);
  EXPECT_TRUE(run.T_world_sensor_at(k, 0.0).isApprox(run.T_world_sensor[k], 0.0));

  // Each point lies on the building where its own pose puts it.
  for (std::size_t i = 0; i < d.points_sensor.size(); i += 7)
    ASSERT_LT(test::distanceToSurfaces(distorted.building(),
                                       run.T_world_sensor_at(k, d.time_s[i]) * d.points_sensor[i]),
              6.0 * run.lidar.range_sigma);

  // Straight ahead, the wall is nearer by speed * t at the end of the sweep than at its start.
  const Vector3 forward_world = run.T_world_sensor[k].linear() * Vector3::UnitX();
  std::size_t early = 0, late = 0;
  for (std::size_t i = 0; i < d.points_sensor.size(); ++i) {
    const Vector3 dir = c.points_sensor[i].normalized();
    if (std::abs(std::atan2(dir.y(), dir.x())) > 3.0 * kDeg || std::abs(dir.z()) > std::sin(5.0 * kDeg)) continue;
    const auto hit = distorted.world().raycast(run.T_world_sensor[k].translation(),
                                               run.T_world_sensor[k].linear() * dir, 100.0);
    if (!hit || std::abs(hit->normal.dot(forward_world)) < 0.999) continue;
    const double shortening = c.points_sensor[i].norm() - d.points_sensor[i].norm();
    const double expected = run.spec.speed * d.time_s[i];
    EXPECT_NEAR(shortening, expected, 0.01 * expected + 1e-4) << "t " << d.time_s[i];
    (d.time_s[i] < 0.01 ? early : late) += d.time_s[i] > 0.09 || d.time_s[i] < 0.01;
  }
  EXPECT_GT(early, 10u);
  EXPECT_GT(late, 10u);
}

TEST(Effects, SweepPoseRunsFromThisFramesPoseToTheNextWithTheSway) {
  Scenario s = constructionSite();
  s.effects.motion_distortion = true;
  s.effects.sway.roll = {1.5, 1.9};
  s.effects.sway.pitch = {1.0, 2.2};
  const Simulation sim(s, 1);
  const RobotRun& run = *sim.robot("b");
  for (std::size_t k = 0; k + 1 < run.frames(); k += 37) {
    const Isometry3 end = run.T_world_sensor_at(k, 0.1 - 1e-9);
    EXPECT_LT((end.translation() - run.T_world_sensor[k + 1].translation()).norm(), 1e-6) << k;
    EXPECT_LT(Eigen::AngleAxisd(end.linear().transpose() * run.T_world_sensor[k + 1].linear()).angle(), 1e-6) << k;
    // Half-way, the sway is the one at that time, not the mean of the two frames'.
    const Isometry3 mid = run.T_world_sensor_at(k, 0.05);
    const Matrix3 tilt = swayRotation(run.sway, run.sway_phase, RobotRun::stamp(k) + 0.05);
    EXPECT_LT(std::abs((mid.linear() * Vector3::UnitZ()).z() - (tilt * Vector3::UnitZ()).z()), 1e-9) << k;
  }
}

TEST(Effects, ExportWritesPerPointTimesAndTheDatasetSourceReturnsThem) {
  Scenario s = constructionSite();
  s.effects.motion_distortion = true;
  const Simulation sim(s, 3, "a");
  const test::TempDir dir("effects_export");
  const ExportResult r = exportDataset(sim, dir.str(), {0.2, true});
  ASSERT_TRUE(r.ok) << r.error;
  const auto source = makeDatasetSource((dir.path / "a").string());
  std::size_t frames = 0;
  while (const auto frame = source->next()) {
    const input::TimedScan timed = source->timedScan(*frame);
    const Scan expected = sim.scan(*sim.robot("a"), frame->index);
    ASSERT_EQ(timed.points_sensor.size(), expected.points_sensor.size());
    ASSERT_EQ(timed.time_s, expected.time_s);
    ++frames;
  }
  EXPECT_GT(frames, 20u);
  // Without motion distortion there are no times files and no times.
  const Simulation clean(constructionSite(), 3, "a");
  const test::TempDir clean_dir("effects_export_clean");
  ASSERT_TRUE(exportDataset(clean, clean_dir.str(), {0.2, true}).ok);
  EXPECT_FALSE(std::filesystem::exists(clean_dir.path / "a" / "scans" / scanTimesFileName(0)));
  const auto clean_source = makeDatasetSource((clean_dir.path / "a").string());
  EXPECT_TRUE(clean_source->timedScan(*clean_source->next()).time_s.empty());
}

TEST(Effects, MotionDistortionWhileTurningKeepsPointsOnTheBuilding) {
  Scenario s = constructionSite();
  s.effects.motion_distortion = true;
  const Simulation sim(s, 5);
  const RobotRun& run = *sim.robot("b");
  std::size_t k = 0;
  for (std::size_t j = 1; j + 1 < run.frames() && k == 0; ++j)
    if (std::abs(wrapAngle(yawOf(run.T_world_body[j + 1]) - yawOf(run.T_world_body[j]))) > 5.9 * kDeg) k = j;
  ASSERT_GT(k, 0u);
  const Scan d = sim.scan(run, k);
  std::size_t naive_off = 0;
  for (std::size_t i = 0; i < d.points_sensor.size(); i += 5) {
    ASSERT_LT(test::distanceToSurfaces(sim.building(), run.T_world_sensor_at(k, d.time_s[i]) * d.points_sensor[i]),
              6.0 * run.lidar.range_sigma);
    // Placed with the frame's pose instead, late points of a 60 deg/s turn are off by decimetres.
    naive_off += test::distanceToSurfaces(sim.building(), run.T_world_sensor[k] * d.points_sensor[i]) > 0.1;
  }
  EXPECT_GT(naive_off, d.points_sensor.size() / 5 / 10);
}

TEST(Effects, GaitSwayTiltsTheFloorInTheScanAndTheOdometryReportsIt) {
  Scenario s = constructionSite();
  s.effects.sway.roll = {2.0, 1.9};
  s.effects.sway.pitch = {1.0, 2.2};
  s.effects.sway.imu_sigma_deg = 0.05;
  const Simulation clean(constructionSite(), 2), swayed(s, 2);
  const RobotRun& run = *swayed.robot("a");
  const RobotRun& flat = *clean.robot("a");
  double max_tilt = 0.0, max_odom_error = 0.0, max_yaw_change = 0.0;
  for (std::size_t k = 0; k < run.frames(); k += 97) {
    const Matrix3 R_tilt = run.T_world_body[k].linear().transpose() * run.T_world_sensor[k].linear();
    const Vector3 up_expected = R_tilt.transpose() * Vector3::UnitZ();  // world up, in the sensor frame
    max_tilt = std::max(max_tilt, std::acos(std::min(1.0, up_expected.z())));
    std::vector<Vector3> floor;
    for (const auto& p : swayed.scan(run, k).points_sensor)
      if ((run.T_world_sensor[k] * p).z() < 0.06 &&
          distanceToBoxes(swayed.building().boxes, run.T_world_sensor[k] * p, Surface::Floor) > 0.1)
        floor.push_back(p);
    ASSERT_GT(floor.size(), 1000u);
    Vector3 n = fitPlane(floor).normal;
    if (n.z() < 0) n = -n;
    EXPECT_LT(std::acos(std::min(1.0, n.dot(up_expected))), 0.05 * kDeg) << "frame " << k;
    // The true pose keeps the planned position and heading.
    EXPECT_LT((run.T_world_sensor[k].translation() - flat.T_world_sensor[k].translation()).norm(), 1e-12);
    // Odometry: roll and pitch as the IMU measures them, the heading drifting as without sway.
    const Vector3 up_odom = run.T_odom_sensor[k].linear().transpose() * Vector3::UnitZ();
    max_odom_error = std::max(max_odom_error, std::acos(std::min(1.0, up_odom.dot(up_expected))));
    max_yaw_change = std::max(max_yaw_change, std::abs(wrapAngle(yawOf(run.T_odom_sensor[k]) - yawOf(flat.T_odom_sensor[k]))));
    EXPECT_TRUE(run.T_odom_sensor[k].translation().isApprox(flat.T_odom_sensor[k].translation(), 1e-12));
  }
  EXPECT_GT(max_tilt, 1.8 * kDeg);
  EXPECT_LT(max_tilt, std::hypot(2.0, 1.0) * kDeg + 1e-9);
  EXPECT_LT(max_odom_error, 4.0 * std::sqrt(2.0) * 0.05 * kDeg);
  EXPECT_GT(max_odom_error, 0.0);
  EXPECT_LT(max_yaw_change, 0.05 * kDeg);  // second order in roll * pitch
}

// Points of one scan on the interior face of a space's wall, away from corners and clutter.
std::vector<Vector3> wallPoints(const Simulation& sim, const Scan& scan, const Isometry3& T_world_sensor,
                                const std::string& space, Side side) {
  const Space& sp = sim.building().spaces[sim.building().findSpace(space)];
  const Plane& plane = sp.faces[static_cast<int>(side)].plane_world;
  std::vector<Vector3> points;
  for (const auto& p_sensor : scan.points_sensor) {
    const Vector3 p = T_world_sensor * p_sensor;
    if (std::abs(plane.signedDistance(p)) > 0.08 || p.z() < 0.1 || p.z() > 2.7) continue;
    if (!sp.contains(p.head<2>() + 0.3 * plane.n.head<2>())) continue;
    if (distanceToBoxes(sim.building().boxes, p, Surface::Wall) < 0.1) continue;  // clutter, pillars
    const Eigen::Vector2d along(-plane.n.y(), plane.n.x());
    const double u = along.dot(p.head<2>());
    const double lo = std::min(along.dot(sp.spec.min), along.dot(sp.spec.max)), hi = std::max(along.dot(sp.spec.min), along.dot(sp.spec.max));
    if (u < lo + 0.4 || u > hi - 0.4) continue;
    points.push_back(p);
  }
  return points;
}

TEST(Effects, WallReliefMakesThePlaneFitResidualReachTheAmplitude) {
  const double amplitude = 0.03;
  Scenario s = constructionSite();
  s.effects.wall_relief = {amplitude, 1.2};
  const Simulation clean(constructionSite(), 1), rough(s, 1);
  const RobotRun& run = *rough.robot("a");
  const LidarModel model = noiseFree(hdl64());
  for (const Side side : {Side::North, Side::East}) {
    std::vector<Vector3> flat_points, rough_points;
    for (const std::size_t k : framesIn(rough, run, "right_3")) {
      if (k % 40 != 0) continue;
      Rng r1(k), r2(k);
      const Scan a = simulateScan(clean.world(), run.T_world_sensor[k], model, r1);
      const Scan b = simulateScan(rough.world(), run.T_world_sensor[k], model, r2);
      for (const auto& p : wallPoints(clean, a, run.T_world_sensor[k], "right_3", side)) flat_points.push_back(p);
      for (const auto& p : wallPoints(rough, b, run.T_world_sensor[k], "right_3", side)) rough_points.push_back(p);
    }
    ASSERT_GT(rough_points.size(), 2000u);
    const PlaneFit flat = fitPlane(flat_points), fit = fitPlane(rough_points);
    EXPECT_LT(flat.max_abs, 1e-6);
    // delta = A sin(.) sin(.): peaks at A, rms A / 2 over whole periods.
    EXPECT_GT(fit.max_abs, 0.85 * amplitude) << sideName(side);
    EXPECT_LT(fit.max_abs, 1.15 * amplitude) << sideName(side);
    EXPECT_NEAR(fit.rms, 0.5 * amplitude, 0.15 * amplitude) << sideName(side);
    // The mean surface is still the ground-truth wall.
    const Plane& gt = rough.building().spaces[rough.building().findSpace("right_3")].faces[static_cast<int>(side)].plane_world;
    EXPECT_LT(std::abs(gt.signedDistance(fit.centroid)), 0.2 * amplitude);
    EXPECT_GT(std::abs(fit.normal.dot(gt.n)), std::cos(0.5 * kDeg));
  }
}

TEST(Effects, RoundClutterAppearsInScansOffEveryBoxAndPlane) {
  Scenario s = constructionSite();
  s.effects.round_clutter = {2, 1};
  const Simulation clean(constructionSite(), 4), sim(s, 4);
  const Building& b = sim.building();
  // Boxes stay where they were; every room gets its round objects, none in corridors.
  ASSERT_EQ(b.boxes.size(), clean.building().boxes.size());
  for (std::size_t i = 0; i < b.boxes.size(); ++i) ASSERT_EQ(b.boxes[i].min, clean.building().boxes[i].min);
  EXPECT_GE(b.round.size(), 7u * 2u);
  for (const auto& o : b.round) {
    const int space = b.spaceAt(o.centre.head<2>());
    ASSERT_GE(space, 0);
    EXPECT_EQ(b.spaces[space].spec.kind, SpaceKind::Room);
  }
  const RobotRun& run = *sim.robot("a");
  std::size_t off_boxes = 0, on_round = 0;
  for (std::size_t k = 0; k < run.frames(); k += 50) {
    for (const auto& p_sensor : sim.scan(run, k).points_sensor) {
      const Vector3 p = run.T_world_sensor[k] * p_sensor;
      for (const auto& o : b.round) {
        const double radial = (p.head<2>() - o.centre.head<2>()).norm();
        if (radial > o.radius + 0.1) continue;
        if (test::distanceToSurfaces(b, p) < 0.1) continue;  // not on a box, the floor or the ceiling
        ++off_boxes;
        const double to_surface = o.shape == RoundShape::Sphere
                                      ? std::abs((p - o.centre).norm() - o.radius)
                                      : std::min(std::abs(radial - o.radius), std::abs(p.z() - o.centre.z() - o.height));
        on_round += to_surface < 6.0 * run.lidar.range_sigma;
      }
    }
  }
  EXPECT_GT(off_boxes, 500u);
  EXPECT_GT(on_round, 0.99 * off_boxes);
}

TEST(Effects, GlassBandReturnsNothingAndRaysPassThrough) {
  Scenario s = constructionSite();
  GlassSpec g;
  g.space = "right_2";
  g.side = Side::West;  // to the right corridor; right_2's door is in this wall too
  g.z_min = 0.9;
  g.z_max = 2.0;
  s.effects.glass.push_back(g);
  const Simulation clean(constructionSite(), 6), glazed(s, 6);
  EXPECT_FALSE(glazed.building().glass.empty());
  const SpaceSpec& room = *s.findSpace("right_2");
  const double x_face = room.min.x(), t = s.building.wall_thickness;
  auto count = [&](const Simulation& sim, std::size_t& in_band, std::size_t& beyond) {
    const RobotRun& run = *sim.robot("a");
    in_band = beyond = 0;
    for (const std::size_t k : framesIn(sim, run, "right_2")) {
      if (k % 30 != 0) continue;
      for (const auto& p_sensor : sim.scan(run, k).points_sensor) {
        const Vector3 p = run.T_world_sensor[k] * p_sensor;
        const bool band = p.z() > g.z_min + 0.05 && p.z() < g.z_max - 0.05;
        if (band && p.x() > x_face - t - 0.06 && p.x() < x_face + 0.06 && p.y() > room.min.y() + 0.1 &&
            p.y() < room.max.y() - 0.1 && distanceToBoxes(sim.building().boxes, p, Surface::Wall) > 0.06)
          ++in_band;  // on the wall, not on the clutter standing against it nor the walls at its ends
        if (band && p.x() < x_face - t - 0.1) ++beyond;
      }
    }
  };
  std::size_t clean_band = 0, clean_beyond = 0, glass_band = 0, glass_beyond = 0;
  count(clean, clean_band, clean_beyond);
  count(glazed, glass_band, glass_beyond);
  EXPECT_GT(clean_band, 1000u);
  EXPECT_EQ(glass_band, 0u);
  EXPECT_GT(glass_beyond, clean_beyond + 1000);  // the corridor and the room behind it
  // The panes still keep the robot out: the same paths are planned.
  EXPECT_EQ(glazed.robot("a")->frames(), clean.robot("a")->frames());
}

TEST(Effects, PeopleReturnPointsWhereTheyAreAndMoveOn) {
  Scenario s = constructionSite();
  s.effects.people.count = 1;
  s.effects.people.spaces = {"right_corridor"};
  const Simulation sim(s, 8);
  ASSERT_EQ(sim.walkers().size(), 1u);
  const Walker& w = sim.walkers()[0];
  EXPECT_NEAR(w.radius, 0.25, 1e-12);
  const RobotRun& run = *sim.robot("a");
  // Two frames 1 s apart with the robot in the corridor and the person 1.5-6 m away each time.
  auto visible = [&](std::size_t k) {
    const double d = (w.positionAt(RobotRun::stamp(k)) - run.T_world_sensor[k].translation().head<2>()).norm();
    return d > 1.5 && d < 6.0;
  };
  const std::vector<std::size_t> frames = framesIn(sim, run, "right_corridor");
  std::size_t k1 = 0, k2 = 0;
  for (const std::size_t k : frames) {
    if (k + 10 >= run.frames() || !visible(k) || !visible(k + 10)) continue;
    if (std::find(frames.begin(), frames.end(), k + 10) == frames.end()) continue;
    if ((w.positionAt(RobotRun::stamp(k + 10)) - w.positionAt(RobotRun::stamp(k))).norm() < 0.9) continue;
    k1 = k;
    k2 = k + 10;
    break;
  }
  ASSERT_GT(k2, 0u);
  auto onPerson = [&](std::size_t k, const Eigen::Vector2d& centre, std::size_t& inside, std::size_t& on_surface) {
    inside = on_surface = 0;
    for (const auto& p_sensor : sim.scan(run, k).points_sensor) {
      const Vector3 p = run.T_world_sensor[k] * p_sensor;
      const double radial = (p.head<2>() - centre).norm();
      if (radial > w.radius + 0.1 || p.z() < 0.05 || p.z() > w.height - 0.05) continue;
      ++inside;
      on_surface += std::abs(radial - w.radius) < 6.0 * run.lidar.range_sigma;
    }
  };
  const Eigen::Vector2d c1 = w.positionAt(RobotRun::stamp(k1)), c2 = w.positionAt(RobotRun::stamp(k2));
  std::size_t in, on;
  onPerson(k1, c1, in, on);
  EXPECT_GT(in, 30u) << "person at " << c1.transpose() << ", frame " << k1;
  EXPECT_EQ(on, in);
  onPerson(k2, c2, in, on);
  EXPECT_GT(in, 30u) << "person at " << c2.transpose() << ", frame " << k2;
  EXPECT_EQ(on, in);
  // Where the person was a second ago there is nothing now but free space.
  onPerson(k2, c1, in, on);
  EXPECT_EQ(in, 0u);
  // They occlude: the same rays without the person reach farther (same stream: rays pair up).
  const Simulation empty(constructionSite(), 8);
  const Scan with = sim.scan(run, k1), without = empty.scan(*empty.robot("a"), k1);
  ASSERT_EQ(with.points_sensor.size(), without.points_sensor.size());
  std::size_t occluded = 0, hits = 0;
  for (std::size_t i = 0; i < with.points_sensor.size(); ++i) {
    const Vector3 p = run.T_world_sensor[k1] * with.points_sensor[i];
    if (std::abs((p.head<2>() - c1).norm() - w.radius) > 0.1 || p.z() < 0.05) continue;
    ++hits;
    occluded += without.points_sensor[i].norm() > with.points_sensor[i].norm() + 0.3;
  }
  EXPECT_GT(hits, 30u);
  EXPECT_EQ(occluded, hits);
}

TEST(Effects, BadEffectKeysAreRejectedWithTheirPath) {
  const std::string head = R"(name: t
building: {}
rooms: [{name: r, min: [0, 0], max: [5, 4]}]
robots: [{name: a, start: {position: [2.5, 2.0]}, rooms: [r]}]
)";
  auto error = [&](const std::string& effects) {
    try {
      parseScenario(head + effects, "t.yaml");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("effects: {blur: 1}").find("t.yaml: effects: unknown key 'blur'"), std::string::npos);
  EXPECT_NE(error("effects: {sway: {roll: {amplitude_deg: -1}}}").find("effects.sway.roll.amplitude_deg"),
            std::string::npos);
  EXPECT_NE(error("effects: {sway: {pitch: {frequency_hz: 0}}}").find("effects.sway.pitch.frequency_hz: must be positive"),
            std::string::npos);
  EXPECT_NE(error("effects: {wall_relief: {amplitude: 0.5}}").find("effects.wall_relief.amplitude"), std::string::npos);
  EXPECT_NE(error("effects: {glass: [{space: hall, side: east}]}").find("unknown room or corridor 'hall'"),
            std::string::npos);
  EXPECT_NE(error("effects: {glass: [{space: r, side: up}]}").find("effects.glass[0].side"), std::string::npos);
  EXPECT_NE(error("effects: {glass: [{space: r, side: east, z_min: 2, z_max: 1}]}").find("z_min < z_max"),
            std::string::npos);
  EXPECT_NE(error("effects: {people: {count: -1}}").find("effects.people.count"), std::string::npos);
  EXPECT_NE(error("effects: {people: {count: 2, speed: .inf}}").find("effects.people.speed"), std::string::npos);
  EXPECT_NE(error("effects: {round_clutter: {cylinders: 1000000}}").find("effects.round_clutter: counts"),
            std::string::npos);
  EXPECT_NE(error("effects: {wall_relief: {amplitude: 0.01, wavelength: 1e-300}}").find("effects.wall_relief.wavelength"),
            std::string::npos);
  EXPECT_NE(error("effects: {people: {spaces: [r, nowhere]}}").find("effects.people.spaces: unknown room or corridor 'nowhere'"),
            std::string::npos);
  EXPECT_NE(error("effects: {motion_distortion: maybe}").find("effects.motion_distortion: has the wrong type"),
            std::string::npos);
  EXPECT_EQ(error("effects: {motion_distortion: true, people: {count: 2}}"), "no error");
}

TEST(Effects, ConstructionSiteRealParsesAndPlans) {
  const Simulation sim(loadScenario(test::scenarioPath("construction_site_real")), 1);
  const auto& e = sim.scenario().effects;
  EXPECT_TRUE(e.motion_distortion);
  EXPECT_TRUE(e.sway.enabled());
  EXPECT_GT(e.wall_relief.amplitude, 0.0);
  EXPECT_FALSE(sim.building().round.empty());
  EXPECT_FALSE(sim.building().glass.empty());
  EXPECT_EQ(sim.walkers().size(), 3u);
  const Scan scan = sim.scan(*sim.robot("a"), 100);
  EXPECT_EQ(scan.time_s.size(), scan.points_sensor.size());
}

}  // namespace
}  // namespace sgraphs::sim
