// LiDAR scans: points lie on the ground-truth surfaces within the range noise.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/ground_truth.hpp"
#include "sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace sgraphs::sim {
namespace {

// Distance from p to a ground-truth wall (within its segments' extent), or infinity.
double distanceToGtWalls(const GroundTruth& gt, const Vector3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : gt.walls) {
    for (const auto& s : w.segments) {
      const Eigen::Vector2d dir = (s.to - s.from).normalized();
      const double along = dir.dot(p.head<2>() - s.from);
      if (along < 0.0 || along > (s.to - s.from).norm()) continue;
      best = std::min(best, std::abs(w.plane_world.signedDistance(p)));
    }
  }
  return best;
}

class LidarScan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { sim_ = new Simulation(loadScenario(test::scenarioPath("construction_site")), 3); }
  static void TearDownTestSuite() { delete sim_; }
  static Simulation* sim_;
};
Simulation* LidarScan::sim_ = nullptr;

TEST_F(LidarScan, Vlp16ScanPointsLieOnTheBuiltSurfacesWithinNoise) {
  const RobotRun& run = *sim_->robot("a");
  const LidarModel model = vlp16();
  ASSERT_EQ(model.elevations_rad.size(), 16u);
  const double rays = 16.0 * model.azimuth_steps;
  EXPECT_EQ(model.azimuth_steps, 1800);
  for (const std::size_t k : {std::size_t{0}, run.frames() / 3, run.frames() / 2, run.frames() - 1}) {
    const Scan scan = sim_->scan(run, k);
    ASSERT_EQ(scan.points_sensor.size(), scan.intensity.size());
    // Indoors every ray hits something; only the dropouts are missing.
    const double kept = scan.points_sensor.size() / rays;
    EXPECT_NEAR(kept, 1.0 - model.dropout, 0.01) << "frame " << k;
    double sum_sq = 0.0;
    for (const auto& p_sensor : scan.points_sensor) {
      const Vector3 p_world = run.T_world_sensor[k] * p_sensor;
      const double d = test::distanceToSurfaces(sim_->building(), p_world);
      ASSERT_LT(d, 6.0 * model.range_sigma) << "frame " << k << " point " << p_world.transpose();
      sum_sq += d * d;
    }
    // The perpendicular residual is the range noise times cos(incidence): at most sigma.
    const double rms = std::sqrt(sum_sq / scan.points_sensor.size());
    EXPECT_LT(rms, 1.1 * model.range_sigma);
    EXPECT_GT(rms, 0.2 * model.range_sigma);
  }
}

TEST_F(LidarScan, MostPointsLieOnGroundTruthWallPlanesFloorOrCeiling) {
  const GroundTruth gt = groundTruthOf(*sim_);
  const RobotRun& run = *sim_->robot("b");
  // Scans along the whole walk (rooms with clutter and corridors without), not one place.
  std::size_t total = 0, on_planes = 0, on_walls = 0;
  for (int eighth = 1; eighth < 8; ++eighth) {
    const std::size_t frame = run.frames() * eighth / 8;
    const Scan scan = sim_->scan(run, frame);
    total += scan.points_sensor.size();
    for (const auto& p_sensor : scan.points_sensor) {
      const Vector3 p = run.T_world_sensor[frame] * p_sensor;
      const double wall = distanceToGtWalls(gt, p);
      const double horizontal = std::min(std::abs(p.z() - gt.floor_z), std::abs(p.z() - gt.ceiling_z));
      if (wall < 0.1) ++on_walls;
      if (std::min(wall, horizontal) < 0.1) ++on_planes;
    }
  }
  // The rest hit clutter, pillars, door reveals and lintels.
  EXPECT_GT(on_planes, 0.85 * total);
  EXPECT_GT(on_walls, 0.3 * total);
}

TEST_F(LidarScan, Hdl64HasSixtyFourRingsAndFourTimesThePoints) {
  const LidarModel model = hdl64();
  ASSERT_EQ(model.elevations_rad.size(), 64u);
  EXPECT_NEAR(model.elevations_rad.front(), -24.9 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(model.elevations_rad.back(), 2.0 * M_PI / 180.0, 1e-12);
  const RobotRun& run = *sim_->robot("a");
  Rng rng(5);
  const Scan scan = simulateScan(sim_->world(), run.T_world_sensor[100], model, rng);
  EXPECT_NEAR(scan.points_sensor.size() / (64.0 * model.azimuth_steps), 1.0 - model.dropout, 0.02);
  for (std::size_t i = 0; i < scan.points_sensor.size(); i += 97)
    EXPECT_LT(test::distanceToSurfaces(sim_->building(), run.T_world_sensor[100] * scan.points_sensor[i]), 0.1);
}

TEST_F(LidarScan, SameSeedAndFrameGiveTheSameScanAnotherSeedDiffers) {
  const RobotRun& run = *sim_->robot("a");
  const Scan s1 = sim_->scan(run, 200), s2 = sim_->scan(run, 200);
  ASSERT_EQ(s1.points_sensor.size(), s2.points_sensor.size());
  for (std::size_t i = 0; i < s1.points_sensor.size(); ++i) ASSERT_EQ(s1.points_sensor[i], s2.points_sensor[i]);
  const Simulation other(loadScenario(test::scenarioPath("construction_site")), 4);
  const Scan s3 = other.scan(*other.robot("a"), 200);
  std::size_t same = 0;
  for (std::size_t i = 0; i < std::min(s1.points_sensor.size(), s3.points_sensor.size()); ++i)
    same += s1.points_sensor[i] == s3.points_sensor[i];
  EXPECT_LT(same, s1.points_sensor.size() / 10);
}

}  // namespace
}  // namespace sgraphs::sim
