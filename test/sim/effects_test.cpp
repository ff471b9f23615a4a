// Simulator effects (scenario `effects:`): each one changes scans or odometry by what it should,
// measured against the ground truth of the building and the trajectory; all off changes nothing.
// The motion effects (distortion, sway): effects_motion_test.cpp.
#include <gtest/gtest.h>

#include "effects_fixture.hpp"

namespace sgraphs::sim {
namespace {

using namespace effects_test;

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
