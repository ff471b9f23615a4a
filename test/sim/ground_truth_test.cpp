// Ground truth agrees with the built building, and world.yaml / TUM files round-trip.
#include <gtest/gtest.h>

#include "sim/ground_truth.hpp"
#include "sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace sgraphs::sim {
namespace {

bool insideSomeBox(const Building& b, const Vector3& p) {
  for (const auto& box : b.boxes)
    if ((p.array() > box.min.array()).all() && (p.array() < box.max.array()).all()) return true;
  return false;
}

class GroundTruthTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GroundTruthTest, WallPlanesAndRoomsAgreeWithTheBuiltWalls) {
  const Simulation sim(loadScenario(test::scenarioPath(GetParam())), 1);
  const GroundTruth gt = groundTruthOf(sim);
  const Building& b = sim.building();
  ASSERT_EQ(gt.rooms.size(), b.spaces.size());
  const double z = b.floorZ() + 0.5 * (b.spec.door_height + b.spec.ceiling_height);  // above clutter
  for (const auto& room : gt.rooms) {
    ASSERT_EQ(room.walls.size(), 4u) << room.name;
    const Vector3 centre = room.centre + Vector3(0, 0, z - room.centre.z());
    for (const auto& w : room.walls) {
      const Vector3 n = w.plane_world.n;
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      // Normal into the room, half the room size away from its centre.
      const double half = std::abs(n.x()) > 0.5 ? 0.5 * room.size.x() : 0.5 * room.size.y();
      EXPECT_NEAR(w.plane_world.signedDistance(centre), half, 1e-9) << room.name << " " << w.side;
      ASSERT_FALSE(w.segments.empty()) << room.name << " " << w.side;
      for (const auto& s : w.segments) {
        for (const double f : {0.02, 0.5, 0.98}) {
          const Eigen::Vector2d q = s.from + f * (s.to - s.from);
          const Vector3 p(q.x(), q.y(), z);
          EXPECT_NEAR(w.plane_world.signedDistance(p), 0.0, 1e-9);
          EXPECT_TRUE(insideSomeBox(b, p - 0.01 * n)) << room.name << " " << w.side << " no wall behind the face";
          EXPECT_FALSE(insideSomeBox(b, p + 0.01 * n)) << room.name << " " << w.side << " blocked face at " << p.transpose();
          // A horizontal ray from inside meets the face at the plane's distance (unless a
          // pillar stands in the way, which is shorter, never longer).
          const Vector3 o = p + 0.8 * n;
          const auto hit = sim.world().raycast(o, -n, 10.0);
          ASSERT_TRUE(hit);
          EXPECT_LE(hit->range, 0.8 + 1e-9);
        }
      }
    }
  }
  // Doorways are gaps below door height, with the wall on both sides and a lintel above.
  for (const auto& door : b.doors) {
    const Eigen::Vector2d mid = door.centre + door.into_b * (0.5 * b.spec.wall_thickness);
    const Eigen::Vector2d along(-door.into_b.y(), door.into_b.x());
    auto at = [&](const Eigen::Vector2d& q, double h) { return Vector3(q.x(), q.y(), b.floorZ() + h); };
    EXPECT_FALSE(insideSomeBox(b, at(mid, 1.0)));
    EXPECT_TRUE(insideSomeBox(b, at(mid, b.spec.door_height + 0.1)));
    EXPECT_TRUE(insideSomeBox(b, at(mid + along * (0.5 * door.width + 0.05), 1.0)));
    EXPECT_TRUE(insideSomeBox(b, at(mid - along * (0.5 * door.width + 0.05), 1.0)));
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, GroundTruthTest,
                         ::testing::Values("construction_site", "symmetric_corridor", "office_4"));

TEST(GroundTruth, WorldYamlAndTumRoundTrip) {
  const Simulation sim(loadScenario(test::scenarioPath("construction_site")), 7);
  const GroundTruth gt = groundTruthOf(sim);
  test::TempDir dir("gt");
  ASSERT_TRUE(writeWorldYaml(gt, dir.str() + "/world.yaml"));
  const GroundTruth back = loadWorldYaml(dir.str() + "/world.yaml");
  EXPECT_EQ(back.scenario, "construction_site");
  EXPECT_EQ(back.seed, 7u);
  EXPECT_NEAR(back.ceiling_z, 2.8, 1e-12);
  ASSERT_EQ(back.rooms.size(), gt.rooms.size());
  ASSERT_EQ(back.walls.size(), gt.walls.size());
  for (std::size_t i = 0; i < gt.rooms.size(); ++i) {
    EXPECT_EQ(back.rooms[i].name, gt.rooms[i].name);
    EXPECT_EQ(back.rooms[i].kind, gt.rooms[i].kind);
    EXPECT_LT((back.rooms[i].centre - gt.rooms[i].centre).norm(), 1e-9);
    ASSERT_EQ(back.rooms[i].walls.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_LT((back.rooms[i].walls[k].plane_world.n - gt.rooms[i].walls[k].plane_world.n).norm(), 1e-12);
      EXPECT_NEAR(back.rooms[i].walls[k].plane_world.d, gt.rooms[i].walls[k].plane_world.d, 1e-9);
      EXPECT_EQ(back.rooms[i].walls[k].segments.size(), gt.rooms[i].walls[k].segments.size());
    }
  }
  ASSERT_EQ(back.robots.size(), 2u);
  const GtRobot* a = back.findRobot("a");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->rooms_assigned, (std::vector<std::string>{"central", "right_2", "right_1", "right_3"}));
  EXPECT_LT((a->T_world_odom.matrix() - sim.robot("a")->T_world_odom.matrix()).norm(), 1e-9);

  // groundtruth.tum holds T_odom_sensor_true: T_world_odom * it = T_world_sensor.
  ASSERT_TRUE(writeTum(groundTruthTrajectory(sim, "a"), dir.str() + "/gt.tum"));
  const auto traj = readTum(dir.str() + "/gt.tum");
  const RobotRun& run = *sim.robot("a");
  ASSERT_EQ(traj.size(), run.frames());
  EXPECT_LT((traj.front().pose.matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-9);
  for (std::size_t k = 0; k < traj.size(); k += 50) {
    EXPECT_NEAR(traj[k].stamp_s, 0.1 * k, 1e-9);
    EXPECT_TRUE((a->T_world_odom * traj[k].pose).matrix().isApprox(run.T_world_sensor[k].matrix(), 1e-8)) << k;
  }
}

TEST(GroundTruth, LoaderNamesTheMissingKey) {
  test::TempDir dir("gtbad");
  std::ofstream(dir.str() + "/world.yaml") << "scenario: x\nseed: 1\nfloor_z: 0\nceiling_z: 3\n";
  try {
    loadWorldYaml(dir.str() + "/world.yaml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("wall_thickness"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sgraphs::sim
