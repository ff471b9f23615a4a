// Ray casting: exact ranges against known geometry, and the grid against brute force.
#include <gtest/gtest.h>

#include "sim/box_world.hpp"
#include "sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace sgraphs::sim {
namespace {

BoxWorld oneWall() {
  Box wall;
  wall.min = Vector3(5.0, -3.0, 0.0);
  wall.max = Vector3(5.2, 3.0, 2.8);
  return BoxWorld({wall}, 0.0, 2.8, 1.0);
}

TEST(Raycast, RayAgainstAKnownWallReturnsItsDistance) {
  const BoxWorld world = oneWall();
  const auto hit = world.raycast(Vector3(0, 0, 1.0), Vector3::UnitX(), 100.0);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->range, 5.0, 1e-12);
  EXPECT_NEAR(hit->normal.x(), -1.0, 1e-12);
  // 30 degrees off the wall normal: range = 5 / cos(30 deg).
  const double a = 30.0 * M_PI / 180.0;
  const auto slanted = world.raycast(Vector3(0, 0, 1.0), Vector3(std::cos(a), std::sin(a), 0.0), 100.0);
  ASSERT_TRUE(slanted);
  EXPECT_NEAR(slanted->range, 5.0 / std::cos(a), 1e-12);
  // From the other side the far face is hit.
  const auto back = world.raycast(Vector3(9.0, 1.0, 1.0), -Vector3::UnitX(), 100.0);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->range, 3.8, 1e-12);
}

TEST(Raycast, FloorCeilingAndMaxRange) {
  const BoxWorld world = oneWall();
  const auto down = world.raycast(Vector3(0, 0, 0.6), -Vector3::UnitZ(), 100.0);
  ASSERT_TRUE(down);
  EXPECT_NEAR(down->range, 0.6, 1e-12);
  const double e = 15.0 * M_PI / 180.0;
  const auto up = world.raycast(Vector3(0, 0, 0.6), Vector3(-std::cos(e), 0.0, std::sin(e)), 100.0);
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->range, 2.2 / std::sin(e), 1e-9);
  EXPECT_FALSE(world.raycast(Vector3(0, 0, 1.0), Vector3::UnitX(), 4.9));        // wall beyond max range
  EXPECT_FALSE(world.raycast(Vector3(0, 0, 1.0), -Vector3::UnitX(), 100.0));     // nothing behind
}

TEST(Raycast, GridAgreesWithBruteForceInTheConstructionSite) {
  const Simulation sim(loadScenario(test::scenarioPath("construction_site")), 1);
  const auto& boxes = sim.building().boxes;
  ASSERT_GT(boxes.size(), 40u);
  Rng rng(42);
  int hits = 0;
  for (const auto& run : sim.robots()) {
    for (std::size_t k = 0; k < run.frames(); k += 37) {
      const Vector3 o = run.T_world_sensor[k].translation();
      for (int r = 0; r < 200; ++r) {
        Vector3 d(rng.normal(), rng.normal(), 0.3 * rng.normal());
        if (r % 10 == 0) d.z() = 0.0;  // exactly horizontal rays too
        d.normalize();
        const double expected = test::bruteForceRange(boxes, 0.0, 2.8, o, d, 100.0);
        const auto hit = sim.world().raycast(o, d, 100.0);
        if (expected > 100.0) {
          EXPECT_FALSE(hit);
          continue;
        }
        ASSERT_TRUE(hit) << "frame " << k << " ray " << r;
        EXPECT_NEAR(hit->range, expected, 1e-9) << "frame " << k << " ray " << r;
        ++hits;
      }
    }
  }
  EXPECT_GT(hits, 5000);
}

}  // namespace
}  // namespace sgraphs::sim
