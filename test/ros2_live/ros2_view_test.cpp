// The agent's ROS 2 views (ros2.enabled) as RViz 2 would read them, by another vendor
// (cyclone_ros2_reader: Cyclone DDS, its own idlc types, RViz's default reliable volatile
// reader, the ROS 2 type names): construction_site robot a replayed at 100x real time. The
// last MarkerArray holds map.json's rooms (a CUBE and a label each, centres within 1 cm), the
// walls as a line list, all in frame "a/map" after a DELETEALL; the last Path is
// trajectory.tum (same count, last pose within 1 cm). The fleet's figures are those of the same
// run without the views. Domains 140 and 141.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "test/ros2_live/publisher_process.hpp"
#include "test/support/agent_process.hpp"

namespace sgraphs::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace std::chrono_literals;

constexpr int kDomainOn = 140;
constexpr int kDomainOff = 141;
constexpr int kCube = 1, kLineList = 5, kText = 9, kDeleteAll = 3;  // visualization_msgs/Marker

Json readJson(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  return in ? Json::parse(in) : Json::object();
}

Eigen::Vector3d vec(const Json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// The poses of a TUM file: stamp, x, y, z (comment lines skipped).
std::vector<std::array<double, 4>> readTum(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::vector<std::array<double, 4>> poses;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::array<double, 4> p{};
    if (fields >> p[0] >> p[1] >> p[2] >> p[3]) poses.push_back(p);
  }
  return poses;
}

// Robot a replayed at 100x real time from kStartDelayS after now: by then the bare peer b has
// matched a's writers, so that every sample a sends is counted as sent to b in both runs.
constexpr double kStartDelayS = 3.0;

std::vector<std::string> runOfA(bool views) {
  return {"input.type=sim",
          "input.scenario=construction_site",
          "input.robot=a",
          "input.seed=1",
          "input.rate=100",
          "input.start_unix_s=" + std::to_string(unixNow() + kStartDelayS),
          "agent.linger_s=0",
          "agent.stats_period_s=1",
          std::string("ros2.enabled=") + (views ? "true" : "false")};
}

TEST(Ros2View, AnotherVendorReadsTheMapAndTrajectoryAsRviz2Would) {
  const fs::path dir = testDir("ros2-view");
  struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};

  CycloneProcess reader("cyclone_ros2_reader",
                        {std::to_string(testDomain(kDomainOn)), "a", "300", "volatile"},
                        dir / "reader.json");
  std::this_thread::sleep_for(500ms);  // its readers exist before the agent's first map
  {
    // A bare peer b takes what a sends on the fleet's topics, so that there are bytes to compare.
    AgentProcess peer("b", dir / "on", kDomainOn, {});
    ASSERT_TRUE(eventually(20s, [&] { return peer.read("stats.json").has_value(); }))
        << "b did not start";
    AgentProcess agent("a", dir / "on", kDomainOn, runOfA(true));
    ASSERT_EQ(agent.wait(300s), 0) << "the agent did not end";
    peer.stop();
  }
  ASSERT_EQ(reader.wait(60s), 0) << reader.output();
  const Json read = Json::parse(reader.output());
  const Json map = readJson(dir / "on" / "a" / "map.json");
  ASSERT_EQ(read["matched"], 1) << "the reader never matched the agent's writers";
  ASSERT_TRUE(read["map"].is_object()) << "no MarkerArray read";
  ASSERT_TRUE(read["path"].is_object()) << "no Path read";
  std::cout << "read " << read["maps"] << " maps and " << read["paths"] << " paths; namespaces "
            << read["map"]["namespaces"].dump() << '\n';

  // The map: DELETEALL first, then a CUBE and a label per room of map.json, one line list.
  const Json& markers = read["map"]["markers"];
  ASSERT_FALSE(markers.empty());
  EXPECT_EQ(markers[0]["action"], kDeleteAll);
  std::map<int, const Json*> cubes, labels;
  const Json* walls = nullptr;
  for (const Json& m : markers) {
    EXPECT_EQ(m["frame_id"], "a/map") << m.dump();
    if (m["ns"] == "a/rooms" && m["type"] == kCube) cubes[m["id"].get<int>()] = &m;
    if (m["ns"] == "a/labels" && m["type"] == kText) labels[m["id"].get<int>()] = &m;
    if (m["ns"] == "a/walls" && m["type"] == kLineList) walls = &m;
  }
  ASSERT_FALSE(map["rooms"].empty());
  EXPECT_EQ(cubes.size(), map["rooms"].size());
  EXPECT_EQ(labels.size(), map["rooms"].size());
  for (const Json& room : map["rooms"]) {
    const int id = room["id"].get<int>();
    SCOPED_TRACE("room " + std::to_string(id));
    ASSERT_EQ(cubes.count(id), 1u) << "no CUBE of it";
    const Json& cube = *cubes.at(id);
    const Eigen::Vector3d centre = vec(room["centre"]);
    const Eigen::Vector3d drawn = vec(cube["position"]);
    if (room["kind"] == "four_wall") {
      EXPECT_LT((drawn - centre).norm(), 0.01)
          << "drawn at " << drawn.transpose() << ", map " << centre.transpose();
    } else {
      // A corridor is drawn over its walls' extent: its centre moves along its axis only.
      const Json& q = cube["orientation"];
      const double yaw = 2.0 * std::atan2(q[2].get<double>(), q[3].get<double>());
      const Eigen::Vector3d across(-std::sin(yaw), std::cos(yaw), 0.0);
      EXPECT_LT(std::abs(across.dot(drawn - centre)), 0.01) << "drawn at " << drawn.transpose();
      EXPECT_NEAR(drawn.z(), centre.z(), 0.01);
    }
    ASSERT_EQ(labels.count(id), 1u) << "no label of it";
    EXPECT_NE((*labels.at(id))["text"].get<std::string>().find(std::to_string(id)),
              std::string::npos);
  }
  ASSERT_NE(walls, nullptr) << "no line list of a's walls";
  EXPECT_GT((*walls)["points"].get<int>(), 0);
  EXPECT_EQ((*walls)["points"].get<int>() % 8, 0) << "not whole wall outlines";

  // The path: trajectory.tum, as written at the end (the view's last publication is after it).
  const Json& path = read["path"];
  const auto tum = readTum(dir / "on" / "a" / "trajectory.tum");
  ASSERT_FALSE(tum.empty());
  EXPECT_EQ(path["frame_id"], "a/map");
  EXPECT_TRUE(path["pose_frames_ok"].get<bool>());
  EXPECT_EQ(path["poses"].get<std::size_t>(), tum.size());
  const Eigen::Vector3d last(path["last"][0].get<double>(), path["last"][1].get<double>(),
                             path["last"][2].get<double>());
  const Eigen::Vector3d tum_last(tum.back()[1], tum.back()[2], tum.back()[3]);
  EXPECT_LT((last - tum_last).norm(), 0.01)
      << "path ends at " << last.transpose() << ", trajectory.tum at " << tum_last.transpose();
  EXPECT_NEAR(path["last_stamp"].get<double>(), tum.back()[0], 1e-3);

  // The view's own figures: every map and path written (a pair at least per map read), none failed.
  const Json views = readJson(dir / "on" / "a" / "stats.json")["ros2_view"];
  EXPECT_EQ(views["failed"], 0);
  EXPECT_GE(views["published"].get<int>(), 2 * read["maps"].get<int>());

  // Without the views: the same fleet figures (the views have a participant of their own).
  {
    AgentProcess peer("b", dir / "off", kDomainOff, {});
    ASSERT_TRUE(eventually(20s, [&] { return peer.read("stats.json").has_value(); }))
        << "b did not start";
    AgentProcess agent("a", dir / "off", kDomainOff, runOfA(false));
    ASSERT_EQ(agent.wait(300s), 0) << "the agent without views did not end";
    peer.stop();
  }
  const Json on = readJson(dir / "on" / "a" / "stats.json");
  const Json off = readJson(dir / "off" / "a" / "stats.json");
  ASSERT_EQ(on["topics"].size(), off["topics"].size());
  std::uint64_t map_bytes = 0;
  for (const auto& [topic, figures] : off["topics"].items()) {
    // Status goes out once per status period, to a and from b: its figures follow the runs'
    // durations. Every other topic carries the map, the same in both runs.
    if (topic == "sgraphs/status") continue;
    SCOPED_TRACE(topic);
    ASSERT_TRUE(on["topics"].contains(topic));
    for (const char* figure :
         {"samples_sent", "bytes_sent", "samples_received", "bytes_received"}) {
      EXPECT_EQ(on["topics"][topic][figure], figures[figure]) << figure;
    }
    map_bytes += figures["bytes_sent"].get<std::uint64_t>();
  }
  EXPECT_GT(map_bytes, 0u) << "a sent b nothing: no figures to compare";
  std::cout << "a sent b " << map_bytes << " bytes of its map, with and without the views\n";
  EXPECT_EQ(readJson(dir / "off" / "a" / "map.json")["rooms"].size(), map["rooms"].size());
}

// A reader that joins late gets the last map written when it asks for transient local, and
// nothing when volatile. With ros2.period_s far longer than the run, the only map and path
// written before the agent stops are the first ones (after its first frame, with a keyframe or
// so of the trajectory.tum written at the end). Domain 142.
TEST(Ros2View, ALateTransientLocalReaderGetsTheLastMap) {
  const fs::path dir = testDir("ros2-view-late");
  struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};
  const int domain = testDomain(142);
  AgentProcess agent(
      "a", dir, 142,
      {"input.type=sim", "input.scenario=construction_site", "input.robot=a", "input.rate=0",
       "agent.linger_s=60", "agent.stats_period_s=0.5", "ros2.enabled=true", "ros2.period_s=1000"});
  ASSERT_TRUE(eventually(120s, [&] {
    const auto stats = agent.read("stats.json");
    return stats && stats->value("input_ended", false);
  })) << "a's input did not end";
  // A few of the writer's heartbeat periods: the historical sample may come on the answer to one.
  CycloneProcess late("cyclone_ros2_reader", {std::to_string(domain), "a", "6", "transient_local"},
                      dir / "late.json");
  CycloneProcess live("cyclone_ros2_reader", {std::to_string(domain), "a", "6", "volatile"},
                      dir / "live.json");
  ASSERT_EQ(late.wait(30s), 0) << late.output();
  ASSERT_EQ(live.wait(30s), 0) << live.output();
  EXPECT_EQ(agent.stop(), 0);
  const Json tl = Json::parse(late.output());
  const Json vol = Json::parse(live.output());
  EXPECT_EQ(tl["matched"], 1);
  EXPECT_EQ(vol["matched"], 1);
  EXPECT_EQ(tl["maps"], 1)
      << "the transient local reader did not get the map written before it joined";
  EXPECT_EQ(tl["paths"], 1);
  ASSERT_TRUE(tl["map"].is_object());
  ASSERT_FALSE(tl["map"]["markers"].empty());
  EXPECT_EQ(tl["map"]["markers"][0]["action"], kDeleteAll);
  ASSERT_TRUE(tl["path"].is_object());
  EXPECT_EQ(tl["path"]["frame_id"], "a/map");
  const auto tum = readTum(dir / "a" / "trajectory.tum");
  EXPECT_GT(tum.size(), 10u);
  EXPECT_LE(tl["path"]["poses"].get<std::size_t>(), 2u)
      << "not the first path: " << tum.size() << " poses at the end";
  EXPECT_EQ(vol["maps"], 0) << "a volatile reader got a map written before it joined";
  EXPECT_EQ(vol["paths"], 0);
}

}  // namespace
}  // namespace sgraphs::test
