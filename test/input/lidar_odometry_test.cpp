// LiDAR-only odometry on the simulator's construction_site, robot a: its drift against ground
// truth, beside the simulated wheel odometry's; and the source that provides it to an agent.
#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <vector>

#include "agent/input/lidar_odometry.hpp"
#include "agent/input/lidar_odometry_source.hpp"
#include "sim/eval/trajectory_error.hpp"
#include "sim/ground_truth.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_sources.hpp"
#include "sim/simulation.hpp"

namespace sgraphs::input {
namespace {

// The first 60 s of robot a (600 scans, 40 m walked with turns in place through rooms
// and a narrow corridor) keep the test short.
constexpr std::size_t kFrames = 600;
// Measured on seed 1: 0.033 m (0.036 m gravity-aligned); the wheel odometry drifts to 0.14 m.
// The bound is three times that: small drift from the registration noise passes, while
// losing track once (a scan slipping along a corridor or a missed turn, as coarser settings
// do here) costs decimetres to metres and fails.
constexpr double kAteBoundM = 0.10;
// ... and at most half the wheel odometry's ATE (measured: a quarter).
constexpr double kFactorOfWheel = 0.5;

struct Trajectories {
  std::vector<sim::TumPose> lidar, wheel, truth;
  std::size_t rejected = 0;
};

Trajectories runLidarOdometry(const LidarOdometrySettings& settings) {
  const sim::Simulation simulation(sim::loadScenario("construction_site"), 1, "a");
  const sim::RobotRun& run = *simulation.robot("a");
  LidarOdometrySource source(sim::makeSimSource("construction_site", 1, "a"), settings);
  Trajectories t;
  for (std::size_t k = 0; k < std::min(kFrames, run.frames()); ++k) {
    const auto frame = source.next();
    if (!frame) break;
    EXPECT_EQ(frame->index, k);
    EXPECT_DOUBLE_EQ(frame->stamp_s, sim::RobotRun::stamp(k));
    t.lidar.push_back({frame->stamp_s, frame->T_odom_sensor});
    t.wheel.push_back({frame->stamp_s, run.T_odom_sensor[k]});
    t.truth.push_back({frame->stamp_s, run.T_odom_sensor_true(k)});
  }
  t.rejected = source.rejected();
  return t;
}

class ConstructionSiteA : public ::testing::TestWithParam<bool> {};

TEST_P(ConstructionSiteA, LidarOdometryDriftsLessThanWheelOdometry) {
  LidarOdometrySettings settings;
  settings.gravity_aligned = GetParam();
  const Trajectories t = runLidarOdometry(settings);
  ASSERT_EQ(t.lidar.size(), kFrames);
  EXPECT_TRUE(t.lidar.front().pose.isApprox(Isometry3::Identity()));
  const auto lidar = eval::absoluteTrajectoryError(t.lidar, t.truth);
  const auto wheel = eval::absoluteTrajectoryError(t.wheel, t.truth);
  ASSERT_TRUE(lidar.ok);
  ASSERT_TRUE(wheel.ok);
  std::cout << "ATE over " << kFrames << " scans: lidar " << lidar.rmse_m << " m (max "
            << lidar.max_m << "), wheel " << wheel.rmse_m << " m; rejected " << t.rejected << "\n";
  EXPECT_LT(lidar.rmse_m, kAteBoundM);
  EXPECT_LT(lidar.rmse_m, kFactorOfWheel * wheel.rmse_m);
  EXPECT_EQ(t.rejected, 0u);
}

INSTANTIATE_TEST_SUITE_P(GravityAlignedOrNot, ConstructionSiteA, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "gravity_aligned" : "free"; });

}  // namespace
}  // namespace sgraphs::input
