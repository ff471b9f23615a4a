// sgraphs-monitor against real agents on loopback: the 2-robot construction_site run (rate 4,
// shared clock, ros2.enabled so that the agents publish their paths) watched by the monitor with
// its web page and Foxglove server on. Checked against the agents' own outputs: both agents
// reported, their room counts equal to map.json's own rooms, the alignment a <-> b as the agents
// published it, the exit once they are gone; the Foxglove scenes and trajectories (through
// @foxglove/ws-protocol's client), each trajectory ending where the agent's trajectory.tum does
// and b's, merged into a's frame, where b truly ended (world.yaml); the page's pixels inside
// ground-truth rooms (world.yaml, moved into a's map frame by a's start pose) in the tint of the
// agent that mapped them and on the trajectories in the agent's colour; and that the monitor
// never wrote: no user DataWriter in discovery, no more samples received by an agent than its
// peer sent, no RTPS DATA from a user writer of either of its participants in a tshark capture.
// DDS domain 122.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "common/viz/scene.hpp"
#include "test/monitor/monitor_checks.hpp"
#include "test/monitor/monitor_support.hpp"
#include "test/support/agent_process.hpp"
#include "tools/launch/fleet.hpp"

namespace sgraphs::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Json = nlohmann::json;

constexpr int kDomain = 122;
constexpr int kWidth = 800, kHeight = 600;  // the page's map viewport (tools/monitor/web_page.hpp)

// A ground-truth room in the reference agent's map frame, with the agents that visit it.
struct TruthRoom {
  std::string name;
  Eigen::Vector2d centre;
  Eigen::Vector2d half;  // half extents along the world axes (the map axes turn with T)
  std::set<std::string> visited_by;
};

int ownRooms(const Json& map) {
  int n = 0;
  for (const auto& r : map["rooms"]) n += r["source_agent"] == map["agent"] ? 1 : 0;
  return n;
}

TEST(Monitor, WatchesATwoAgentRunWithoutWriting) {
  ASSERT_TRUE(fs::exists("/usr/bin/tshark")) << "tshark is missing (scripts/setup installs it)";
  ASSERT_FALSE(run("command -v chromium").empty()) << "chromium is missing (scripts/setup installs it)";
  const int domain = testDomain(kDomain);
  const fs::path dir = testDir("monitor");
  const std::string bin = SGRAPHS_BIN_DIR;
  ASSERT_EQ(std::system((bin + "/sgraphs-sim export --scenario construction_site --seed 1 --no-scans --out " +
                         (dir / "world").string() + " > /dev/null").c_str()), 0);
  const YAML::Node world = YAML::LoadFile((dir / "world" / "world.yaml").string());

  // Everything over UDP on lo (no shared memory), so that the capture sees it all.
  const int first_port = 7400 + 250 * domain;
  ChildProcess tshark({"tshark", "-q", "-i", "lo", "-f",
                       "udp portrange " + std::to_string(first_port) + "-" + std::to_string(first_port + 249),
                       "-w", (dir / "rtps.pcap").string()},
                      dir / "tshark.log", dir / "tshark.log");
  ASSERT_TRUE(eventually(15s, [&] { return fileText(dir / "tshark.log").find("Capturing on") != std::string::npos; }));

  DiscoveryWatcher watcher(domain);
  ASSERT_TRUE(watcher.started());

  ChildProcess monitor({bin + "/sgraphs-monitor", "--set", "dds.domain_id=" + std::to_string(domain), "--set",
                        "dds.shared_memory=false", "--http", "0", "--foxglove", "0", "--exit-when-gone", "30", "--wait", "90",
                        "--log-period", "2", "--fleet-json", (dir / "fleet.json").string()},
                       dir / "monitor.out", dir / "monitor.err");
  std::smatch match;
  std::string err;
  const std::regex started(
      "participant ([0-9a-f]{24}); paths on domain [0-9]+ as participant ([0-9a-f]{24}); page on "
      "http://127\\.0\\.0\\.1:([0-9]+)/; foxglove on ws://127\\.0\\.0\\.1:([0-9]+)");
  ASSERT_TRUE(eventually(15s, [&] {
    err = fileText(dir / "monitor.err");
    return std::regex_search(err, match, started);
  })) << err;
  const std::string prefix = match[1], paths_prefix = match[2], port = match[3], foxglove_port = match[4];

  launch::FleetConfig config;
  config.agent_binary = bin + "/sgraphs-agent";
  config.out = dir / "run";
  config.domain_id = domain;
  config.replay.scenario = "construction_site";
  config.replay.seed = 1;
  config.replay.rate = 4.0;
  config.sets = {"dds.shared_memory=false", "ros2.enabled=true"};
  // The views are taken while the agents, their input played, still serve their final maps.
  config.defaults.linger_s = 45.0;
  launch::Fleet fleet(config, {"a", "b"});
  std::string error;
  ASSERT_TRUE(fleet.start(error)) << error;
  const auto serving = [&](const Json& fleet_json) {
    int n = 0;
    for (const auto& agent : fleet_json.value("agents", Json::array()))
      n += agent.value("state", "") == "serving" && agent.value("alive", false);
    return n == 2;
  };
  ASSERT_TRUE(eventually(6min, [&] {
    const Json now = Json::parse(fileText(dir / "fleet.json"), nullptr, false);
    return !now.is_discarded() && serving(now);
  })) << "the agents did not both reach 'serving'; see " << dir / "fleet.json";
  // The maps of a run's end settle within a few broker rounds of the input's end.
  std::this_thread::sleep_for(5s);

  const std::string clients = std::string(SGRAPHS_SOURCE_DIR) + "/test/viz/clients";
  ASSERT_TRUE(fs::exists(clients + "/node_modules/@foxglove/ws-protocol"))
      << "no " << clients << "/node_modules (scripts/setup runs npm ci there)";
  const std::string foxglove_out = run("cd '" + clients + "' && node foxglove_client.mjs ws://127.0.0.1:" + foxglove_port +
                                       " --seconds 15 --expect-topics /a/map/scene,/b/map/scene,/tf,"
                                       "/a/map/trajectory/a,/a/map/trajectory/b,/b/map/trajectory/b 2>&1");
  const Eigen::Isometry3d T_world_a = isometry(world["robots"][0]["T_world_odom"]);
  ASSERT_EQ(world["robots"][0]["name"].as<std::string>(), "a");
  std::vector<TruthRoom> rooms;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& r : world["rooms"]) {
    TruthRoom room;
    room.name = r["name"].as<std::string>();
    const Eigen::Vector3d c(r["centre"][0].as<double>(), r["centre"][1].as<double>(), 0.0);
    room.centre = (T_world_a.inverse() * c).head<2>();
    // a's map axes are the world's turned by -90 deg: the extents swap.
    room.half = 0.5 * Eigen::Vector2d(r["size"][1].as<double>(), r["size"][0].as<double>());
    for (const auto& robot : world["robots"])
      for (const auto& v : robot["rooms_visited"])
        if (v.as<std::string>() == room.name) room.visited_by.insert(robot["name"].as<std::string>());
    lo = lo.cwiseMin(room.centre - room.half);
    hi = hi.cwiseMax(room.centre + room.half);
    if (r["kind"].as<std::string>() == "room") rooms.push_back(room);
  }
  ASSERT_NEAR(std::abs(T_world_a.rotation()(1, 0)), 1.0, 1e-6) << "a's start pose is no longer a quarter turn";
  lo -= Eigen::Vector2d(1.5, 1.5);
  hi += Eigen::Vector2d(1.5, 1.5);
  char bbox[128];
  std::snprintf(bbox, sizeof(bbox), "%.3f,%.3f,%.3f,%.3f", lo.x(), lo.y(), hi.x(), hi.y());
  const fs::path png = dir / "page.png";
  const std::string url = "http://127.0.0.1:" + port + "/?bbox=" + bbox;
  run("timeout 120 chromium --headless=new --no-sandbox --disable-gpu --hide-scrollbars --window-size=1280,600 "
      "--virtual-time-budget=5000 --screenshot=" + png.string() + " '" + url + "' > " + (dir / "chromium.log").string() + " 2>&1");
  ASSERT_TRUE(fs::exists(png)) << "no screenshot; see " << dir / "chromium.log";
  {
    const Json during = readJson(dir / "fleet.json");
    ASSERT_TRUE(serving(during)) << "the views were not taken while both agents ran";
  }
  for (const auto& [name, code] : fleet.wait(6min)) ASSERT_EQ(code, 0) << name << " (see its agent.log)";
  const Json maps[] = {readJson(dir / "run" / "a" / "map.json"), readJson(dir / "run" / "b" / "map.json")};

  // The monitor sees both go and ends by itself.
  EXPECT_EQ(monitor.wait(60s), 0) << fileText(dir / "monitor.err");
  const std::string out = fileText(dir / "monitor.out");
  EXPECT_NE(out.find("all agents gone"), std::string::npos) << out;
  EXPECT_NE(out.find("agent=a state=mapping alive=yes"), std::string::npos) << "no live log line of a";
  EXPECT_NE(out.find("linked=b chain=-"), std::string::npos) << "a not shown linked to b";
  tshark.stop(SIGINT);

  // What it reported against what the agents wrote.
  const Json fleet_json = readJson(dir / "fleet.json");
  ASSERT_EQ(fleet_json["agents"].size(), 2u) << fleet_json.dump(1);
  EXPECT_EQ(fleet_json["reference"], "a");  // both linked once: the smaller name
  EXPECT_EQ(fleet_json["alive"], 0);
  EXPECT_TRUE(fleet_json["rejected"].empty()) << fleet_json["rejected"];
  for (int i = 0; i < 2; ++i) {
    const Json& agent = fleet_json["agents"][i];
    const std::string name = agent["name"], peer = name == "a" ? "b" : "a";
    SCOPED_TRACE(name);
    ASSERT_GT(ownRooms(maps[i]), 0);
    EXPECT_EQ(agent["rooms_seen"].get<int>(), ownRooms(maps[i])) << "room vertices read vs own rooms of map.json";
    EXPECT_EQ(agent["rooms"].get<int>(), ownRooms(maps[i])) << "the status' room count";
    EXPECT_EQ(agent["linked"], Json::array({peer}));
    ASSERT_EQ(agent["alignments"].size(), 1u);
    const Json& seen = agent["alignments"][0];
    const Json own = readJson(dir / "run" / name / "alignments.json")[peer]["own_estimate"];
    ASSERT_TRUE(own.contains("T_self_peer")) << name << " has no estimate of " << peer;
    EXPECT_EQ(seen["peer"], peer);
    EXPECT_FALSE(seen["withdrawn"].get<bool>());
    EXPECT_EQ(seen["revision"], own["revision"]);
    for (const char* axis : {"x", "y", "z"})
      EXPECT_NEAR(seen["T_self_peer"][axis].get<double>(), own["T_self_peer"][axis].get<double>(), 1e-6) << axis;
    EXPECT_GT(agent["topics"]["sgraphs/status"]["samples"].get<int>(), 10);
    EXPECT_GT(agent["topics"]["sgraphs/room_vertices"]["bytes"].get<int>(), 0);
  }
  ASSERT_EQ(fleet_json["chains"].size(), 1u);
  EXPECT_EQ(fleet_json["chains"][0]["to"], "b");
  EXPECT_TRUE(fleet_json["chains"][0]["via"].empty());

  // Foxglove: the merged scene in a's frame holds both agents' rooms (latched: a client that
  // connects late gets them), b's own scene its rooms, /tf the transform a -> b.
  // The client's summary is its last line.
  const std::size_t last_line = foxglove_out.rfind('\n', foxglove_out.find_last_not_of('\n'));
  const Json foxglove = Json::parse(foxglove_out.substr(last_line == std::string::npos ? 0 : last_line + 1), nullptr, false);
  ASSERT_TRUE(foxglove.contains("messages")) << foxglove_out;
  EXPECT_TRUE(foxglove["missingTopics"].empty()) << foxglove_out;
  EXPECT_TRUE(foxglove["failures"].empty()) << foxglove["failures"];
  const auto cubes = [&](const std::string& topic, const std::string& entity) {
    for (const auto& e : foxglove["last"][topic]["message"]["entities"])
      if (e["id"] == entity) return static_cast<int>(e["cubes"].size());
    return 0;
  };
  EXPECT_EQ(cubes("/a/map/scene", "a/rooms"), ownRooms(maps[0]));
  EXPECT_EQ(cubes("/a/map/scene", "b/rooms"), ownRooms(maps[1]));
  EXPECT_EQ(cubes("/b/map/scene", "b/rooms"), ownRooms(maps[1]));
  ASSERT_FALSE(foxglove["last"]["/tf"]["message"]["transforms"].empty());
  EXPECT_EQ(foxglove["last"]["/tf"]["message"]["transforms"][0]["parent_frame_id"], "a/map");
  EXPECT_EQ(foxglove["last"]["/tf"]["message"]["transforms"][0]["child_frame_id"], "b/map");

  // Trajectories: each agent's own ends where its trajectory.tum does (the path of its last
  // map, as the agent wrote it); b's in a's frame is b's own moved by /tf's a -> b, and ends
  // where b truly ended (world.yaml's start poses and b's last pose; the alignment's error and
  // b's drift over its route are centimetres).
  const std::vector<Eigen::Isometry3d> tum[] = {tumPoses(dir / "run" / "a" / "trajectory.tum"),
                                                 tumPoses(dir / "run" / "b" / "trajectory.tum")};
  const auto trajectory = [&](const std::string& topic) { return positions(foxglove["last"][topic]["message"]); };
  const std::vector<Eigen::Vector3d> a_in_a = trajectory("/a/map/trajectory/a"), b_in_b = trajectory("/b/map/trajectory/b"),
                                     b_in_a = trajectory("/a/map/trajectory/b");
  ASSERT_FALSE(tum[0].empty() || tum[1].empty());
  ASSERT_EQ(a_in_a.size(), tum[0].size());
  ASSERT_EQ(b_in_b.size(), tum[1].size());
  ASSERT_EQ(b_in_a.size(), tum[1].size());
  EXPECT_LE((a_in_a.back() - tum[0].back().translation()).norm(), 0.01);
  EXPECT_LE((b_in_b.back() - tum[1].back().translation()).norm(), 0.01);
  const Eigen::Isometry3d T_a_b = frameTransform(foxglove["last"]["/tf"]["message"]["transforms"][0]);
  for (std::size_t i = 0; i < b_in_a.size(); ++i)
    ASSERT_LE((b_in_a[i] - T_a_b * b_in_b[i]).norm(), 1e-6) << "pose " << i;
  ASSERT_EQ(world["robots"][1]["name"].as<std::string>(), "b");
  const Eigen::Isometry3d T_world_b = isometry(world["robots"][1]["T_world_odom"]);
  const Eigen::Vector3d b_truth_in_a = T_world_a.inverse() * T_world_b * tum[1].back().translation();
  EXPECT_LE((b_in_a.back() - b_truth_in_a).head<2>().norm(), 0.15)
      << "b's last pose in a's frame: " << b_in_a.back().transpose() << ", truly " << b_truth_in_a.transpose();

  // The page: rooms in the colour of the agent that mapped them (both mapped "central": the
  // later name, b, is drawn on top), and the background outside every room.
  const double s = std::min(kWidth / (hi.x() - lo.x()), kHeight / (hi.y() - lo.y()));
  const double ox = (kWidth - s * (hi.x() - lo.x())) / 2, oy = (kHeight - s * (hi.y() - lo.y())) / 2;
  const auto pixel = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2i(static_cast<int>(ox + s * (p.x() - lo.x())), static_cast<int>(oy + s * (hi.y() - p.y())));
  };
  // A room's pixels are taken where no trajectory is drawn over it (3 px wide, on top); they
  // must not all be skipped (each agent's tint is still asked for below).
  const double clear_m = 4.0 / s;
  std::vector<Eigen::Vector2i> points;
  std::vector<std::string> expected;  // an agent's name, or "" for the background
  std::vector<std::string> what;
  for (const auto& room : rooms) {
    const std::string owner = *room.visited_by.rbegin();
    for (const Eigen::Vector2d& f : {Eigen::Vector2d(0, 0), Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(-0.4, 0.4),
                                     Eigen::Vector2d(0.4, -0.4), Eigen::Vector2d(-0.4, -0.4)}) {
      const Eigen::Vector2d p = room.centre + room.half.cwiseProduct(f);
      if (distanceToPolyline(p, a_in_a) < clear_m || distanceToPolyline(p, b_in_a) < clear_m) continue;
      points.push_back(pixel(p));
      expected.push_back(owner);
      what.push_back(room.name + " (" + owner + ")");
    }
  }
  points.push_back(pixel(lo + Eigen::Vector2d(0.5, 0.5)));  // a margin corner, outside every room
  expected.push_back("");
  what.push_back("background");
  const std::size_t room_points = points.size();
  // Then each trajectory's poses, in its agent's full colour (b's drawn after a's, over it).
  for (const auto& [agent, poses] : {std::pair{"a", &a_in_a}, std::pair{"b", &b_in_a}}) {
    for (const auto& p : *poses) {
      points.push_back(pixel(p.head<2>()));
      expected.push_back(agent);
    }
  }
  const auto colours = pixels(png, points);
  ASSERT_EQ(colours.size(), points.size());
  std::set<std::string> agents_found;
  std::map<std::string, int> seen = {{"a", 0}, {"b", 0}};  // trajectory pixels right
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Rgb colour = hexColour(viz::agentColourHex(expected[i].empty() ? "a" : expected[i]));
    if (i >= room_points) {
      seen[expected[i]] += same(colours[i], colour);
      continue;
    }
    const Rgb want = expected[i].empty() ? Rgb{255, 255, 255} : tint(colour);
    EXPECT_TRUE(same(colours[i], want)) << what[i] << " at pixel " << points[i].transpose() << ": "
                                        << text(colours[i]) << ", expected " << text(want);
    if (!expected[i].empty() && same(colours[i], want)) agents_found.insert(expected[i]);
  }
  EXPECT_EQ(agents_found, (std::set<std::string>{"a", "b"}));
  // Where the routes cross, b's line covers a's; most of each is its own colour.
  EXPECT_GE(seen["a"], 0.6 * a_in_a.size()) << "pixels of a's trajectory in a's colour";
  EXPECT_GE(seen["b"], 0.9 * b_in_a.size()) << "pixels of b's trajectory in b's colour";

  // Read-only on the wire: its readers were announced, no writer; no user DATA in the capture.
  const std::set<std::string> topics{"sgraphs/status", "sgraphs/room_descriptors", "sgraphs/room_vertices",
                                     "sgraphs/plane_vertices", "sgraphs/geometry_requests",
                                     "sgraphs/room_geometry", "sgraphs/alignments"};
  EXPECT_EQ(watcher.readersOf(prefix), topics);
  EXPECT_TRUE(watcher.writersOf(prefix).empty());
  EXPECT_EQ(watcher.readersOf(paths_prefix), (std::set<std::string>{"rt/sgraphs/a/path", "rt/sgraphs/b/path"}));
  EXPECT_TRUE(watcher.writersOf(paths_prefix).empty());
  const auto writes = [&](const std::string& participant) {
    const std::string counts = run("python3 " + std::string(SGRAPHS_SOURCE_DIR) + "/test/monitor/rtps_writes.py " +
                                   (dir / "rtps.pcap").string() + " " + participant + " 2>&1");
    std::cout << participant << " in the capture: " << counts;
    std::array<int, 3> n{-1, -1, -1};  // datagrams, builtin DATA, user DATA
    EXPECT_EQ(std::sscanf(counts.c_str(), "datagrams %d builtin_data %d user_data %d", &n[0], &n[1], &n[2]), 3)
        << counts;
    return n;
  };
  // And what the agents counted: on every topic, no more samples received than the peer sent.
  for (const std::string name : {"a", "b"}) {
    const std::string peer = name == "a" ? "b" : "a";
    const Json stats = readJson(dir / "run" / name / "stats.json"), peer_stats = readJson(dir / "run" / peer / "stats.json");
    ASSERT_TRUE(stats.contains("topics") && peer_stats.contains("topics")) << name;
    for (const auto& [topic, counts] : stats["topics"].items()) {
      EXPECT_LE(counts["samples_received"].get<int>(), peer_stats["topics"][topic]["samples_sent"].get<int>())
          << name << " received on " << topic << " more than " << peer << " sent";
    }
  }
  const auto of_monitor = writes(prefix);
  EXPECT_GT(of_monitor[1], 0) << "the capture shows no discovery DATA of the monitor: wrong prefix?";
  EXPECT_EQ(of_monitor[2], 0) << "the monitor wrote user samples";
  const auto of_paths = writes(paths_prefix);
  EXPECT_GT(of_paths[1], 0) << "the capture shows no discovery DATA of the monitor's path reader";
  EXPECT_EQ(of_paths[2], 0) << "the monitor's path reader wrote user samples";
  // The same count finds the agents' samples: the check can see user DATA when there is some.
  const auto agents = watcher.writersOfTopic("sgraphs/status");
  ASSERT_EQ(agents.size(), 2u);
  for (const auto& agent : agents) EXPECT_GT(writes(agent)[2], 100) << "agent " << agent;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sgraphs::test
