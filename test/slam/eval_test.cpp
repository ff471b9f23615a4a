// The evaluator: ATE (SE(3) alignment, association by stamp) on known perturbed trajectories,
// and room metrics on a hand-made ground truth.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "sim/eval/map_metrics.hpp"
#include "sim/eval/trajectory_error.hpp"
#include "sim/ground_truth.hpp"

namespace sgraphs::eval {
namespace {

std::vector<sim::TumPose> circle(int n) {
  std::vector<sim::TumPose> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    poses.push_back({0.1 * i, makePose(5.0 * std::cos(a), 3.0 * std::sin(a), 0.6, a + M_PI / 2)});
  }
  return poses;
}

TEST(Ate, RigidlyMovedTrajectoryHasZeroErrorAndTheAlignmentIsRecovered) {
  const auto gt = circle(200);
  const Isometry3 T_est_gt = makePose(3.0, -1.0, 0.2, 0.8);
  std::vector<sim::TumPose> est;
  for (const auto& p : gt) est.push_back({p.stamp_s + 0.004, T_est_gt * p.pose});  // stamps jitter
  const AteResult r = absoluteTrajectoryError(est, gt);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.associated, 200);
  EXPECT_LT(r.rmse_m, 1e-9);
  EXPECT_TRUE(r.T_gt_estimate.isApprox(T_est_gt.inverse(), 1e-9));
}

TEST(Ate, ZeroMeanPerturbationGivesItsRms) {
  // +-0.1 m in z, alternating (alignment cannot remove it), plus a rigid offset.
  const auto gt = circle(200);
  std::vector<sim::TumPose> est;
  for (size_t i = 0; i < gt.size(); ++i) {
    Isometry3 T = gt[i].pose;
    T.translation().z() += (i % 2 == 0 ? 0.1 : -0.1);
    est.push_back({gt[i].stamp_s, makePose(1.0, 2.0, 0.0, -0.3) * T});
  }
  const AteResult r = absoluteTrajectoryError(est, gt);
  EXPECT_NEAR(r.rmse_m, 0.1, 1e-6);
  EXPECT_NEAR(r.max_m, 0.1, 1e-6);
}

TEST(Ate, PosesWithoutAGroundTruthStampAreSkipped) {
  const auto gt = circle(50);
  std::vector<sim::TumPose> est = gt;
  est.push_back({1000.0, Isometry3::Identity()});
  EXPECT_EQ(absoluteTrajectoryError(est, gt).associated, 50);
  EXPECT_FALSE(absoluteTrajectoryError({gt[0], gt[1]}, gt).ok);
}

TEST(RoomMetrics, PrecisionRecallAndCentreErrorInTheWorldFrame) {
  sim::GroundTruth gt;
  gt.rooms = {{"r1", "room", {2.0, 2.0, 0.0}, {4.0, 4.0}, {}},
              {"r2", "room", {8.0, 2.0, 0.0}, {4.0, 4.0}, {}},
              {"c", "corridor", {5.0, 6.0, 0.0}, {10.0, 2.0}, {}}};
  sim::GtRobot robot;
  robot.name = "a";
  robot.T_world_odom = makePose(1.0, 0.0, 0.0, M_PI / 2);  // map frame rotated by 90 deg
  robot.rooms_visited = {"r1", "r2", "c"};
  gt.robots = {robot};
  AgentMap map;
  map.agent = "a";
  auto toMap = [&](const Vector3& world) { return robot.T_world_odom.inverse() * world; };
  map.rooms = {{0, "a", "four_wall", toMap({2.1, 2.0, 0.0}), Vector3::UnitX()},
               {1, "a", "four_wall", toMap({1.9, 2.1, 0.0}), Vector3::UnitX()},   // duplicate
               {2, "a", "two_wall", toMap({1.0, 6.05, 0.0}), Vector3::UnitY()},   // along: free
               {3, "b", "four_wall", toMap({8.0, 2.0, 0.0}), Vector3::UnitX()}};  // imported
  const RoomMetrics m = evaluateRooms(gt, robot, map);
  EXPECT_EQ(m.rooms_gt, 3);
  EXPECT_EQ(m.rooms_visited, 3);
  EXPECT_EQ(m.own_detections, 3);
  EXPECT_EQ(m.rooms_imported, 1);
  EXPECT_EQ(m.rooms_in_map, 3);
  EXPECT_EQ(m.own_matched, 2);
  EXPECT_NEAR(m.rooms_precision, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.rooms_recall, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.room_centre_error_max_m, 0.1, 1e-9);
  EXPECT_NEAR(m.room_centre_error_m, 0.075, 1e-9);
}

}  // namespace
}  // namespace sgraphs::eval

// sgraphs-eval end to end on a hand-made run directory: report.json shape and values; exit
// code 2 with a message on bad input.
#ifdef SGRAPHS_EVAL_EXE
namespace sgraphs::eval {
namespace {

int run(const std::string& args) {
  const int status = std::system((std::string(SGRAPHS_EVAL_EXE) + " " + args + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(EvalCli, WritesReportJsonAndRejectsBadInputWithExitCode2) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sgraphs_eval_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "run");
  sim::GroundTruth gt;
  gt.scenario = "hand_made";
  gt.rooms = {{"r1", "room", {2.0, 2.0, 0.0}, {4.0, 4.0}, {}}};
  sim::GtRobot robot;
  robot.name = "a";
  robot.T_world_odom = makePose(1.0, 1.0, 0.0, 0.0);
  robot.rooms_visited = {"r1"};
  gt.robots = {robot};
  std::string error;
  ASSERT_TRUE(sim::writeWorldYaml(gt, (dir / "world.yaml").string(), &error)) << error;
  const auto truth = circle(100);
  std::vector<sim::TumPose> est = truth;
  for (size_t i = 0; i < est.size(); ++i) est[i].pose.translation().z() += (i % 2 ? 0.05 : -0.05);
  ASSERT_TRUE(sim::writeTum(truth, (dir / "a" / "groundtruth.tum").string(), &error));
  ASSERT_TRUE(sim::writeTum(est, (dir / "run" / "trajectory.tum").string(), &error));
  ASSERT_TRUE(sim::writeTum(truth, (dir / "run" / "odometry.tum").string(), &error));
  {
    std::ofstream map(dir / "run" / "map.json");
    map << R"({"agent": "a", "planes": [], "rooms": [{"id": 0, "source_agent": "a",
              "kind": "four_wall", "centre": [1.1, 1.0, 0.0]}]})";
  }
  const std::string world = "--world " + (dir / "world.yaml").string();
  ASSERT_EQ(run(world + " --robot a --run " + (dir / "run").string()), 0);
  std::ifstream in(dir / "run" / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  const auto& a = report.at("agents").at("a");
  EXPECT_NEAR(a.at("ate_rmse_m").get<double>(), 0.05, 1e-6);
  EXPECT_NEAR(a.at("odometry_ate_rmse_m").get<double>(), 0.0, 1e-6);
  EXPECT_EQ(a.at("rooms_gt").get<int>(), 1);
  EXPECT_EQ(a.at("rooms_visited").get<int>(), 1);
  EXPECT_EQ(a.at("rooms_in_map").get<int>(), 1);
  EXPECT_DOUBLE_EQ(a.at("rooms_precision").get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a.at("rooms_recall").get<double>(), 1.0);
  EXPECT_NEAR(a.at("room_centre_error_m").get<double>(), 0.1, 1e-9);

  EXPECT_EQ(run(world + " --robot nobody --run " + (dir / "run").string()), 2);
  EXPECT_EQ(run("--world /nonexistent/world.yaml --robot a --run " + (dir / "run").string()), 2);
  EXPECT_EQ(run(world + " --robot a --run " + (dir / "missing").string()), 2);
  EXPECT_EQ(run(world + " --robot a"), 2);  // --run is required
  EXPECT_EQ(run("--help >/dev/null"), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sgraphs::eval
#endif
