// agent.state_dir end to end on loopback: construction_site with two agents replaying at rate 4
// on one shared clock, each saving its state. A fault-free run, then the same seed with agent b
// SIGKILLed once it has aligned (about 45 s of robot time) and restarted 10 s later from its state
// dir. b's final map must match the fault-free one: the same rooms, room centres and wall
// planes within 2 cm and 0.2 deg, the same alignment within 2 cm and 0.2 deg, no vertex or
// keyframe twice; its stats show the restart; a saw the same b go on (no stale samples).
// DDS domains 220 and 221.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "test/support/agent_process.hpp"
#include "tools/launch/fleet.hpp"

namespace sgraphs::test {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::json;

constexpr double kRate = 4.0;
// b aligns at about 44 s. The 10 s down at rate 4 are 40 s of b's walk that it never plays
// (the shared clock goes on); killed at 44-48 s it still walks 10 s or more of left_3 after the
// restart. Killed after about 55 s, it would pass left_3 while down and never map it: a true loss
// that the map comparison reports.
constexpr double kKillAfterRobotS = 44.0;
constexpr auto kDowntime = 10s;
constexpr double kCentreM = 0.02, kPlaneM = 0.02, kPlaneDeg = 0.2;
// A peer's room in our map is its vertex as last published: it lags the peer's final estimate
// by up to publish.distance_m (2 cm) in each run.
constexpr double kImportedM = kCentreM + 2 * 0.02;

Json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return Json::object();
  Json j = Json::parse(in, nullptr, false);
  return j.is_discarded() ? Json::object() : j;
}

launch::FleetConfig fleetConfig(const std::filesystem::path& out, int domain) {
  launch::FleetConfig config;
  config.agent_binary = std::string(SGRAPHS_BIN_DIR) + "/sgraphs-agent";
  config.out = out;
  config.domain_id = domain;
  config.replay.scenario = "construction_site";
  config.replay.seed = 1;
  config.replay.rate = kRate;
  for (const std::string name : {"a", "b"}) {
    // A save every 0.5 s (2 s of robot time): the kill lands just after one.
    config.agent_sets[name] = {"agent.state_dir=" + (out / name / "state").string(),
                               "agent.stats_period_s=0.25", "agent.state_period_s=0.5"};
  }
  return config;
}

bool runToEnd(launch::Fleet& fleet) {
  for (const auto& [name, code] : fleet.wait(std::chrono::minutes(6))) {
    EXPECT_EQ(code, 0) << name << " (see its agent.log)";
    if (code != 0) return false;
  }
  return true;
}

double angleDeg(const Json& n1, const Json& n2) {
  double dot = 0.0;
  for (int i = 0; i < 3; ++i) dot += n1[i].get<double>() * n2[i].get<double>();
  return std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
}

double distance2d(const Json& a, const Json& b) {
  return std::hypot(a[0].get<double>() - b[0].get<double>(),
                    a[1].get<double>() - b[1].get<double>());
}

// The map's planes by (source agent, id): imported walls keep their owner's ids.
using PlaneKey = std::pair<std::string, int>;
std::map<PlaneKey, Json> planesById(const Json& map) {
  std::map<PlaneKey, Json> planes;
  for (const Json& p : map["planes"])
    planes[{p["source_agent"].get<std::string>(), p["id"].get<int>()}] = p;
  return planes;
}

// Every room of `expected` (own and imported) is in `actual`, once, with its centre and walls:
// own ones within 2 cm and 0.2 deg, imported ones within kImportedM and 0.2 deg.
void expectSameRooms(const Json& expected, const Json& actual) {
  const std::string self = expected["agent"].get<std::string>();
  const auto expected_planes = planesById(expected), actual_planes = planesById(actual);
  ASSERT_FALSE(expected["rooms"].empty());
  EXPECT_EQ(actual["rooms"].size(), expected["rooms"].size());
  EXPECT_EQ(actual_planes.size(), actual["planes"].size()) << "a plane twice";
  double worst_centre_m = 0.0, worst_wall_m = 0.0, worst_wall_deg = 0.0;
  for (const Json& room : expected["rooms"]) {
    const std::string what =
        room["source_agent"].get<std::string>() + " room " + std::to_string(room["id"].get<int>());
    const Json* match = nullptr;
    int near = 0;
    for (const Json& other : actual["rooms"]) {
      if (other["source_agent"] != room["source_agent"] || other["kind"] != room["kind"]) continue;
      if (distance2d(other["centre"], room["centre"]) < 0.5) {
        ++near;
        match = &other;
      }
    }
    ASSERT_EQ(near, 1) << what << ": not once in the resumed map";
    const std::string source = room["source_agent"].get<std::string>();
    const double tolerance_m = source == self ? kCentreM : kImportedM;
    EXPECT_LE(distance2d((*match)["centre"], room["centre"]), tolerance_m) << what;
    if (source == self)
      worst_centre_m = std::max(worst_centre_m, distance2d((*match)["centre"], room["centre"]));
    // Its walls: each within the tolerance of one of the matched room's walls.
    for (const Json& id : room["planes"]) {
      const auto wall = expected_planes.find({source, id.get<int>()});
      if (wall == expected_planes.end()) continue;  // an imported wall that is one of ours
      bool found = false;
      for (const Json& other_id : (*match)["planes"]) {
        const auto other = actual_planes.find({source, other_id.get<int>()});
        if (other == actual_planes.end()) continue;
        const double deg = angleDeg(other->second["n"], wall->second["n"]);
        const double m =
            std::abs(other->second["d"].get<double>() - wall->second["d"].get<double>());
        if (deg <= kPlaneDeg && m <= (source == self ? kPlaneM : kImportedM)) {
          found = true;
          if (source == self) {
            worst_wall_m = std::max(worst_wall_m, m);
            worst_wall_deg = std::max(worst_wall_deg, deg);
          }
        }
      }
      EXPECT_TRUE(found) << what << ": wall " << id << " n " << wall->second["n"] << " d "
                         << wall->second["d"];
    }
  }
  std::cout << self << ": " << expected["rooms"].size() << " rooms; own rooms: worst centre "
            << worst_centre_m << " m, worst wall " << worst_wall_m << " m / " << worst_wall_deg
            << " deg\n";
}

void expectSameAlignment(const Json& expected, const Json& actual, const std::string& peer) {
  ASSERT_TRUE(expected.contains(peer) && actual.contains(peer)) << "no alignment with " << peer;
  const Json& e = expected[peer]["T_self_peer"];
  const Json& a = actual[peer]["T_self_peer"];
  EXPECT_LE(std::sqrt(std::pow(e["x"].get<double>() - a["x"].get<double>(), 2) +
                      std::pow(e["y"].get<double>() - a["y"].get<double>(), 2) +
                      std::pow(e["z"].get<double>() - a["z"].get<double>(), 2)),
            0.02)
      << peer;
  const double dot = std::abs(e["qx"].get<double>() * a["qx"].get<double>() +
                              e["qy"].get<double>() * a["qy"].get<double>() +
                              e["qz"].get<double>() * a["qz"].get<double>() +
                              e["qw"].get<double>() * a["qw"].get<double>());
  EXPECT_LE(2.0 * std::acos(std::min(1.0, dot)) * 180.0 / M_PI, 0.2) << peer;
  std::cout << "alignment with " << peer << ": "
            << 2.0 * std::acos(std::min(1.0, dot)) * 180.0 / M_PI << " deg, "
            << e["x"].get<double>() - a["x"].get<double>() << ", "
            << e["y"].get<double>() - a["y"].get<double>() << " m apart\n";
}

// No keyframe twice: trajectory stamps strictly increasing.
void expectNoDuplicateKeyframes(const std::filesystem::path& trajectory) {
  std::ifstream in(trajectory);
  ASSERT_TRUE(in) << trajectory;
  double last = -1.0, stamp = 0.0;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    stamp = std::stod(line);
    EXPECT_GT(stamp, last) << "keyframe at " << stamp << " s twice or out of order";
    last = stamp;
    ++n;
  }
  EXPECT_GT(n, 20u);
}

std::uint64_t staleRejections(const Json& stats) {
  std::uint64_t n = 0;
  for (const char* reason : {"descriptor_stale", "geometry_stale"}) {
    n += stats["broker"]["rejected"].value(reason, std::uint64_t{0});
  }
  return n;
}

TEST(Restart, AKilledAgentResumesFromItsStateAndEndsWithTheFaultFreeMap) {
  const auto dir = testDir("restart");
  std::string error;

  launch::Fleet clean(fleetConfig(dir / "clean", 220), {"a", "b"});
  ASSERT_TRUE(clean.start(error)) << error;
  ASSERT_TRUE(runToEnd(clean));

  launch::Fleet faulty(fleetConfig(dir / "faulty", 221), {"a", "b"});
  ASSERT_TRUE(faulty.start(error)) << error;
  const auto b_dir = dir / "faulty" / "b";
  // Killed once it has aligned with a, about 50 s of robot time in, just after a save (what
  // happens between the last save and the crash is lost on top of the downtime).
  auto saves = [&] {
    const Json stats = readJson(b_dir / "stats.json");
    return stats.contains("state") ? stats["state"].value("saves", 0) : 0;
  };
  int saves_seen = 0;
  ASSERT_TRUE(eventually(5min,
                         [&] {
                           const Json stats = readJson(b_dir / "stats.json");
                           saves_seen = saves();
                           return stats.value("robot_time_s", 0.0) >= kKillAfterRobotS &&
                                  !stats.value("alignments", Json::array()).empty();
                         }))
      << "b did not align within its first " << kKillAfterRobotS << " s";
  ASSERT_TRUE(eventually(1min, [&] { return saves() > saves_seen; }));
  const double killed_robot_s = readJson(b_dir / "stats.json").value("robot_time_s", 0.0);
  faulty.agent("b").kill();
  std::this_thread::sleep_for(kDowntime);
  ASSERT_TRUE(faulty.restart("b", error)) << error;
  ASSERT_TRUE(runToEnd(faulty));

  const Json stats = readJson(b_dir / "stats.json");
  ASSERT_EQ(stats.value("restarts", 0), 1) << stats.dump(1);
  const Json& recovered = stats["recovered"];
  std::cout << "b killed at robot time " << killed_robot_s << " s; resumed: " << recovered.dump()
            << '\n';
  EXPECT_GT(recovered["keyframes"].get<int>(), 10);
  EXPECT_GE(recovered["rooms"].get<int>(), 1);
  EXPECT_GE(recovered["alignments"].get<int>(), 1);
  EXPECT_GT(recovered["peer_rooms"].get<int>(), 0);
  EXPECT_GT(recovered["frames_skipped"].get<int>(), 0)
      << "the shared clock went on while b was down";
  EXPECT_LE(recovered["saved_robot_time_s"].get<double>(), killed_robot_s + 1.0);

  // The same b went on: a holds it aligned since the first time and refused none of its samples.
  const Json a_stats = readJson(dir / "faulty" / "a" / "stats.json");
  EXPECT_EQ(staleRejections(a_stats), 0u) << a_stats["broker"].dump();
  EXPECT_EQ(a_stats.value("rejected_total", 0), 0);
  const Json clean_a_alignments = readJson(dir / "clean" / "a" / "alignments.json");
  const Json a_alignments = readJson(dir / "faulty" / "a" / "alignments.json");
  ASSERT_TRUE(a_alignments.contains("b"));
  EXPECT_LE(a_alignments["b"]["time_found_s"].get<double>(), killed_robot_s)
      << "a's first alignment with b stays";
  const Json b_alignments = readJson(b_dir / "alignments.json");
  ASSERT_TRUE(b_alignments.contains("a"));
  EXPECT_LE(b_alignments["a"]["time_found_s"].get<double>(), killed_robot_s)
      << "b's first alignment with a stays";
  EXPECT_GT(b_alignments["a"]["time_found_s"].get<double>(), 0.0);

  // b's final map and alignment against the fault-free run's.
  expectSameRooms(readJson(dir / "clean" / "b" / "map.json"), readJson(b_dir / "map.json"));
  expectSameAlignment(readJson(dir / "clean" / "b" / "alignments.json"), b_alignments, "a");
  expectSameAlignment(clean_a_alignments, a_alignments, "b");
  expectNoDuplicateKeyframes(b_dir / "trajectory.tum");
  // Nothing of a's map lost or doubled either.
  expectSameRooms(readJson(dir / "clean" / "a" / "map.json"),
                  readJson(dir / "faulty" / "a" / "map.json"));
}

}  // namespace
}  // namespace sgraphs::test
