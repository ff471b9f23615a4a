// The fleet figures of report.json on a synthetic run with known transforms: alignment errors
// at the peer's origin, mutual consistency, time to a complete map, the merged map's frames.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "sim/eval/fleet_report.hpp"
#include "sim/eval/fleet_table.hpp"
#include "sim/eval/merged_map.hpp"

namespace sgraphs::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr double kDeg = M_PI / 180.0;

Json poseJson(const Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"x", T.translation().x()}, {"y", T.translation().y()}, {"z", T.translation().z()},
          {"qx", q.x()}, {"qy", q.y()}, {"qz", q.z()}, {"qw", q.w()}};
}

// Two robots 22 m apart with a 45 deg yaw between their odometry frames.
struct TwoRobots : ::testing::Test {
  const Isometry3 T_world_a = makePose(1.0, 2.0, 0.0, 10.0 * kDeg);
  const Isometry3 T_world_b = makePose(20.0, -5.0, 0.0, -35.0 * kDeg);
  const Isometry3 T_a_b_true = T_world_a.inverse() * T_world_b;
  // 5 cm (3-4-5) and 0.5 deg in the peer's frame.
  const Isometry3 P = makePose(0.03, -0.04, 0.0, 0.5 * kDeg);
};

TEST_F(TwoRobots, AlignmentErrorIsThePerturbationAtThePeersOrigin) {
  const PoseError e = alignmentError(T_world_a, T_world_b, T_a_b_true * P);
  EXPECT_NEAR(e.translation_m, 0.05, 1e-9);
  EXPECT_NEAR(e.rotation_deg, 0.5, 1e-6);
  const PoseError exact = alignmentError(T_world_a, T_world_b, T_a_b_true);
  EXPECT_NEAR(exact.translation_m, 0.0, 1e-9);
  EXPECT_NEAR(exact.rotation_deg, 0.0, 1e-5);
  // The inverse direction: b's estimate of a. Its translation error is where a's origin lands
  // against where it is, so 0.5 deg of yaw counts once per metre between the origins.
  const Isometry3 T_b_a = (T_a_b_true * P).inverse();
  const PoseError back = alignmentError(T_world_b, T_world_a, T_b_a);
  EXPECT_NEAR(back.rotation_deg, 0.5, 1e-6);
  const double expected = (T_b_a.translation() - T_a_b_true.inverse().translation()).norm();
  EXPECT_NEAR(back.translation_m, expected, 1e-9);
  EXPECT_GT(back.translation_m, 0.1);  // 20 m between the origins: about 0.18 m
}

TEST_F(TwoRobots, ConsistencyIsTheProductOfBothEnds) {
  const Isometry3 T_a_b = T_a_b_true * P;
  const PoseError inverse = mutualConsistency(T_a_b, T_a_b.inverse());
  EXPECT_NEAR(inverse.translation_m, 0.0, 1e-9);
  EXPECT_NEAR(inverse.rotation_deg, 0.0, 1e-5);
  const PoseError off = mutualConsistency(T_a_b, T_a_b.inverse() * P);  // T_a_b * T_b_a = P
  EXPECT_NEAR(off.translation_m, 0.05, 1e-9);
  EXPECT_NEAR(off.rotation_deg, 0.5, 1e-6);
}

TEST(PoseJson, QuaternionAndTranslationAreRead) {
  const Isometry3 T = makePose(1.5, -2.0, 0.25, 123.0 * kDeg);
  Json j = poseJson(T);
  j["qw"] = 2.0 * j["qw"].get<double>();  // not unit: normalised on reading
  j["qz"] = 2.0 * j["qz"].get<double>();
  EXPECT_TRUE(poseFromJson(j).isApprox(T, 1e-12));
}

TEST(TimeToCompleteMap, TheLastRoomsFirstAppearanceInTheWorld) {
  sim::GtRoom left, right;
  left.centre = Vector3(0, 0, 0);
  left.size = Eigen::Vector2d(4, 4);
  right.centre = Vector3(10, 0, 0);
  right.size = Eigen::Vector2d(4, 6);
  const Isometry3 T_world_map = makePose(5.0, 0.0, 0.0, 90.0 * kDeg);  // map (x, y) -> (5 - y, x)
  std::vector<TimelineRoom> timeline{{12.0, Vector3(0, 5, 0)},    // world (0, 0): left
                                     {30.0, Vector3(0, -5, 0)},   // world (10, 0): right
                                     {20.0, Vector3(2.5, -5.5, 0)}};  // world (10.5, 2.5): right
  const auto complete = timeToCompleteMap(timeline, {left, right}, T_world_map);
  ASSERT_TRUE(complete);
  EXPECT_DOUBLE_EQ(*complete, 20.0);
  timeline.pop_back();
  timeline.pop_back();
  EXPECT_FALSE(timeToCompleteMap(timeline, {left, right}, T_world_map)) << "right never mapped";
  EXPECT_FALSE(timeToCompleteMap(timeline, {}, T_world_map));
}

class FleetRun : public TwoRobots {
 protected:
  void SetUp() override {
    run_ = fs::temp_directory_path() / ("sgraphs-fleet-test-" + std::to_string(getpid()));
    fs::remove_all(run_);
    fs::create_directories(run_ / "a");
    fs::create_directories(run_ / "b");
    sim::GtRoom room;
    room.name = "r0";
    room.centre = T_world_a * Vector3(3, 0, 0);
    room.size = Eigen::Vector2d(4, 4);
    gt_.scenario = "synthetic";
    gt_.seed = 4;
    gt_.rooms = {room};
    gt_.robots.resize(2);
    gt_.robots[0].name = "a";
    gt_.robots[0].T_world_odom = T_world_a;
    gt_.robots[1].name = "b";
    gt_.robots[1].T_world_odom = T_world_b;
    const Isometry3 T_a_b = T_a_b_true * P;
    write("a/alignments.json", {{"b", {{"T_self_peer", poseJson(T_a_b)}, {"time_found_s", 41.5}}},
                                {"ghost", {{"T_self_peer", poseJson(P)}, {"time_found_s", 1.0}}}});
    write("b/alignments.json",
          {{"a", {{"T_self_peer", poseJson(T_a_b.inverse())}, {"time_found_s", 44.0},
                  {"via", {"b", "c", "a"}}}}});
    write("a/rooms_timeline.json", Json::array({{{"time_s", 60.0}, {"centre_map", {3.1, 0.1, 0.0}}}}));
    write("a/stats.json", {{"bytes_sent", 1000}, {"bytes_received", 2048}, {"rejected_total", 2}});
    write("a/map.json", {{"agent", "a"},
                         {"rooms", Json::array({{{"id", 4}, {"centre", {3, 0, 0}}}})},
                         {"planes", Json::array()}});
    write("b/map.json", {{"agent", "b"},
                         {"rooms", Json::array({{{"id", 1}, {"centre", {1, 0, 0}}},
                                                {{"id", 9}, {"centre", {0, 0, 0}}, {"source_agent", "a"}}})},
                         {"planes", Json::array()}});
    write("baselines.json", {{"agents", {{"a", {{"baseline_raw_clouds_bytes", 123456},
                                                {"baseline_keyframe_descriptors_bytes", 7890}}}}}});
  }
  void TearDown() override { fs::remove_all(run_); }
  void write(const std::string& file, const Json& j) { std::ofstream(run_ / file) << j.dump(); }

  fs::path run_;
  sim::GroundTruth gt_;
};

TEST_F(FleetRun, EveryFleetFigureFromTheRunDirectory) {
  std::vector<std::string> warnings;
  const Json report = fleetReport(gt_, run_ / "world", run_, warnings);
  EXPECT_EQ(warnings.size(), 2u) << "no trajectories: the per-agent figures are missing";
  EXPECT_EQ(report["scenario"], "synthetic");
  EXPECT_EQ(report["seed"], 4);
  const Json& a = report["agents"]["a"];
  const Json& b = report["agents"]["b"];
  EXPECT_NEAR(a["alignment_error_m"]["b"].get<double>(), 0.05, 1e-9);
  EXPECT_NEAR(a["alignment_error_deg"]["b"].get<double>(), 0.5, 1e-6);
  EXPECT_FALSE(a["alignment_error_m"].contains("ghost")) << "not a robot of the world";
  EXPECT_EQ(a["alignment_via"]["b"], Json({"a", "b"}));
  EXPECT_EQ(a["alignment_via"]["ghost"], Json({"a", "ghost"}));
  EXPECT_EQ(b["alignment_via"]["a"], Json({"b", "c", "a"}));
  EXPECT_NEAR(b["alignment_error_deg"]["a"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(a["alignment_consistency_m"]["b"].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(b["alignment_consistency_deg"]["a"].get<double>(), 0.0, 1e-5);
  EXPECT_DOUBLE_EQ(a["time_to_align_s"].get<double>(), 41.5) << "the ghost does not count";
  EXPECT_DOUBLE_EQ(b["time_to_align_s"].get<double>(), 44.0);
  EXPECT_DOUBLE_EQ(a["time_to_complete_map_s"].get<double>(), 60.0);
  EXPECT_TRUE(b["time_to_complete_map_s"].is_null()) << "b wrote no timeline";
  EXPECT_EQ(a["bytes_sent"], 1000);
  EXPECT_EQ(a["bytes_received"], 2048);
  EXPECT_EQ(a["rejected_samples"], 2);
  EXPECT_EQ(b["bytes_sent"], 0);
  EXPECT_EQ(a["baseline_raw_clouds_bytes"], 123456);
  EXPECT_EQ(a["baseline_keyframe_descriptors_bytes"], 7890);
  EXPECT_FALSE(b.contains("baseline_raw_clouds_bytes"));

  const std::string table = fleetTable(report);
  EXPECT_NE(table.find("b: 5.0 cm 0.50\u00b0"), std::string::npos) << table;
  EXPECT_NE(table.find("2 KiB"), std::string::npos) << table;
}

TEST_F(FleetRun, MergedMapTakesEachAgentsOwnRoomsIntoTheFirstAgentsFrame) {
  const auto layers = mergedMapLayers({"a", "b"}, run_);
  ASSERT_EQ(layers.size(), 2u);
  EXPECT_EQ(layers[0].agent, "a");
  ASSERT_EQ(layers[0].rooms.size(), 1u);
  EXPECT_TRUE(layers[0].rooms[0].first.isApprox(Vector3(3, 0, 0)));
  ASSERT_EQ(layers[1].rooms.size(), 1u) << "b's copy of a's room is not b's";
  EXPECT_EQ(layers[1].rooms[0].second, "b:1");
  EXPECT_TRUE(layers[1].rooms[0].first.isApprox((T_a_b_true * P) * Vector3(1, 0, 0), 1e-9));
  const std::string svg = sim::renderMergedMap(layers, "a");
  EXPECT_NE(svg.find(">a:4</text>"), std::string::npos);
  EXPECT_NE(svg.find("colours by source agent: a  b"), std::string::npos);
  EXPECT_EQ(sim::renderMergedMap({}, "a"), "");
}

}  // namespace
}  // namespace sgraphs::eval
