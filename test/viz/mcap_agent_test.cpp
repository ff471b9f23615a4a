// An agent's map.mcap read by a client nobody here wrote: test/viz/clients/check_mcap.mjs
// (@mcap/core's indexed and streaming readers, CRCs checked, every JSON message validated
// against @foxglove/schemas). One agent maps construction_site robot a as fast as it can; the
// recording must have messages on every channel, none invalid, the map's robot time as its last
// log time, and as many rooms in its last scene as map.json holds. A second agent is killed
// mid-run: its unfinished recording still streams every snapshot it had written. A third stops
// on bad input (exit 3): its recording is finished all the same.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/viz/mcap_writer.hpp"
#include "test/input/ros_fixtures.hpp"
#include "test/support/agent_process.hpp"
#include "test/viz/mcap_walk.hpp"

namespace sgraphs::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const fs::path kClients = fs::path(SGRAPHS_SOURCE_DIR) / "test/viz/clients";

std::vector<std::string> simSets(const std::string& rate) {
  return {"input.type=sim",        "input.scenario=construction_site",
          "input.robot=a",         "input.seed=1",
          "input.rate=" + rate,    "agent.linger_s=0",
          "agent.stats_period_s=1"};
}

// check_mcap.mjs's JSON summary of `file` (extra: e.g. " --stream").
Json checkMcap(const fs::path& file, const std::string& extra = "") {
  const std::string command =
      "cd '" + kClients.string() + "' && node check_mcap.mjs '" + file.string() + "'" + extra;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;) out.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status != 0)
    throw std::runtime_error(command + " failed (status " + std::to_string(status) + ")");
  return Json::parse(out);
}

Json readJson(const fs::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

// Rooms drawn in a last_scene summary: the cubes of every "<agent>/rooms" entity.
int roomsDrawn(const Json& entities) {
  int rooms = 0;
  for (const auto& [id, counts] : entities.items()) {
    const std::string suffix = "/rooms";
    if (id.size() > suffix.size() &&
        id.compare(id.size() - suffix.size(), suffix.size(), suffix) == 0)
      rooms += counts.value("cubes", 0);
  }
  return rooms;
}

class McapRecording : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kClients / "node_modules/@mcap/core"))
        << kClients << "/node_modules is missing: run scripts/setup (npm ci in test/viz/clients)";
    dir_ = testDir("mcap");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(McapRecording, AgentsRecordingReadsInMcapCoreAndMatchesItsMap) {
  AgentProcess agent("a", dir_, 152, simSets("0"));
  ASSERT_EQ(agent.wait(std::chrono::seconds(300)), 0) << "see " << agent.dir() / "agent.log";
  const Json map = readJson(agent.dir() / "map.json");
  const Json stats = readJson(agent.dir() / "stats.json");
  const Json check = checkMcap(agent.dir() / "map.mcap");

  ASSERT_TRUE(check.value("complete", false)) << check.dump(1);
  EXPECT_EQ(check["header"]["profile"], "");
  EXPECT_EQ(check["invalid_count"], 0) << check["invalid"].dump(1);
  std::map<std::string, int> channels;
  int messages = 0;
  for (const auto& c : check["channels"]) {
    channels[c["topic"]] = c["messages"];
    messages += c["messages"].get<int>();
    EXPECT_GT(c["messages"].get<int>(), 0) << c["topic"] << " has no messages";
    EXPECT_EQ(c["message_encoding"], "json");
    EXPECT_EQ(c["schema_encoding"], "jsonschema");
  }
  EXPECT_TRUE(channels.count("/a/map/scene")) << check["channels"].dump();
  EXPECT_TRUE(channels.count("/a/map/trajectory/a")) << check["channels"].dump();
  // The summary, the index and a plain pass from the start agree on every message.
  EXPECT_EQ(check["statistics"]["messages"], messages);
  EXPECT_EQ(check["stream"]["messages"], messages);
  EXPECT_TRUE(check["stream"]["done"].get<bool>());
  EXPECT_EQ(check["statistics"]["chunks"], check["chunk_indexes"]);
  // Log time is robot time: the last snapshot is the map at the end of the input.
  const double end_s = std::stod(check["statistics"]["end_time"].get<std::string>()) * 1e-9;
  EXPECT_NEAR(end_s, stats["robot_time_s"].get<double>(), 1e-3);

  const int rooms_in_map = static_cast<int>(map["rooms"].size());
  ASSERT_GT(rooms_in_map, 0);
  ASSERT_TRUE(check["last_scene"].contains("/a/map/scene"));
  EXPECT_EQ(roomsDrawn(check["last_scene"]["/a/map/scene"]), rooms_in_map);
}

TEST_F(McapRecording, KilledAgentLeavesTheSnapshotsItWrote) {
  AgentProcess agent("a", dir_, 153, simSets("4"));
  const fs::path file = agent.dir() / "map.mcap";
  // A few snapshots in (robot time 30 s at 4x is about 8 s of wall time), then a crash.
  ASSERT_TRUE(eventually(std::chrono::seconds(120), [&] {
    const auto s = agent.read("stats.json");
    return s && s->value("robot_time_s", 0.0) > 30.0;
  }));
  agent.kill();
  agent.wait(std::chrono::seconds(10));

  const Json check = checkMcap(file, " --stream");
  EXPECT_FALSE(check.value("complete", true));
  EXPECT_FALSE(check["stream"]["done"].get<bool>()) << "an unfinished file has no Footer";
  EXPECT_EQ(check["stream"]["bytes_left"], 0) << "the file ends with a whole chunk";
  EXPECT_EQ(check["invalid_count"], 0) << check["invalid"].dump(1);
  // A snapshot per agent.stats_period_s (1 s) for the seconds before the kill, every one whole.
  EXPECT_GE(check["stream"]["per_topic"].value("/a/map/scene", 0), 3) << check["stream"].dump();
  EXPECT_GE(check["stream"]["per_topic"].value("/a/map/trajectory/a", 0), 2)
      << check["stream"].dump();
}

// A ROS 2 recording made with McapWriter: odometry and a small cloud every 0.1 s for 2 s, in two
// chunks; a byte of the second chunk's cloud data flipped, so that its CRC fails mid-run.
void writeRecordingWithABadSecondChunk(const fs::path& path) {
  viz::McapWriterOptions options;
  options.compression = viz::McapWriterOptions::Compression::kNone;
  options.chunk_bytes = std::size_t{1} << 30;
  std::uint64_t second_start = 0, second_end = 0;
  {
    viz::McapWriter w(path.string(), options);
    const auto cloud =
        w.addChannel(w.addSchema(input::ros::kPointCloud2Ros2, "ros2msg", ""), "/points", "cdr");
    const auto odom =
        w.addChannel(w.addSchema(input::ros::kOdometryRos2, "ros2msg", ""), "/odom", "cdr");
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 2000; ++i)
      points.emplace_back(3.0f * std::cos(i * 0.01f), 3.0f * std::sin(i * 0.01f), 0.001f * i);
    for (int k = 0; k <= 20; ++k) {
      const double t = 0.1 * k;
      const auto ns = static_cast<std::uint64_t>(std::llround(t * 1e9));
      const auto bytes = [](const Bytes& b) { return std::string(b.begin(), b.end()); };
      w.write(odom, ns, bytes(serialise(odometryAt(t, {0.1 * k, 0, 0}, 0))));
      w.write(cloud, ns, bytes(serialise(xyzCloud(points, t))));
      if (k == 10) {
        w.flush();
        second_start = w.stats().bytes;
      }
    }
    w.flush();
    second_end = w.stats().bytes;
    w.close();
  }
  std::string file = readWholeFile(path.string());
  file[(second_start + second_end) / 2] ^= 0x10;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << file;
}

TEST_F(McapRecording, AgentStoppedByBadInputFinishesItsRecording) {
  const fs::path bag = dir_ / "bad.mcap";
  writeRecordingWithABadSecondChunk(bag);
  AgentProcess agent(
      "a", dir_, 154,
      {"input.type=bag", "input.path=" + bag.string(), "input.rate=0", "agent.linger_s=0"});
  ASSERT_EQ(agent.wait(std::chrono::seconds(120)), 3) << "see " << agent.dir() / "agent.log";
  EXPECT_NE(readWholeFile((agent.dir() / "agent.log").string()).find("chunk CRC mismatch"),
            std::string::npos)
      << "the agent did not stop on the bad chunk; see " << agent.dir() / "agent.log";
  const Json check = checkMcap(agent.dir() / "map.mcap");
  EXPECT_TRUE(check.value("complete", false)) << check.dump(1);
  EXPECT_TRUE(check["stream"]["done"].get<bool>());
  EXPECT_EQ(check["invalid_count"], 0) << check["invalid"].dump(1);
  ASSERT_FALSE(check["channels"].empty());
  EXPECT_EQ(check["channels"][0]["topic"], "/a/map/scene");
  // The last snapshot holds the frames of the first chunk (0 .. 1 s), played before the bad one.
  const double end_s = std::stod(check["statistics"]["end_time"].get<std::string>()) * 1e-9;
  EXPECT_GT(end_s, 0.5);
  EXPECT_LE(end_s, 1.0 + 1e-9);
  EXPECT_GT(check["channels"][0]["messages"].get<int>(), 0);
}

}  // namespace
}  // namespace sgraphs::test
