// Whole scenarios with one agent process per robot over DDS (loopback, own
// domain), accelerated replay on a shared clock, judged from the demo's report.json.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "test/support/test_domain.hpp"

namespace sgraphs::test {
namespace {

using Json = nlohmann::json;

// Runs scripts/demo without setup against this build's binaries; returns report.json.
Json runScenario(const std::string& scenario, int domain, const std::string& out, double rate = 8) {
  std::filesystem::remove_all(out);
  const std::string command = std::string("SGRAPHS_BIN_DIR=") + SGRAPHS_BIN_DIR + " " +
                              SGRAPHS_SOURCE_DIR + "/scripts/demo --no-setup --scenario " + scenario +
                              " --rate " + std::to_string(rate) + " --domain " + std::to_string(testDomain(domain)) + " --out " + out +
                              " > " + out + ".log 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << "see " << out << ".log";
  std::ifstream in(out + "/report.json");
  if (!in) return Json::object();
  return Json::parse(in, nullptr, false);
}

// Alignments within direct_m (chains: chain_m) and max_deg of ground truth, far from any wrong
// match (metres, or a quarter turn). The error is measured at the peer's map origin, so a yaw
// error counts once per metre between the two origins; a chain (a-b, b-c give a-c) adds up
// the errors of its links. Both ends of a pair hold inverse transforms (T_a_b * T_b_a = I).
void expectAlignmentsRight(const Json& report, double direct_m, double chain_m, double max_deg = 1.0) {
  for (const auto& [name, agent] : report["agents"].items()) {
    for (const auto& [peer, error_m] : agent["alignment_error_m"].items()) {
      const bool direct = agent["alignment_via"][peer].size() == 2;
      EXPECT_LE(error_m.get<double>(), direct ? direct_m : chain_m) << name << " -> " << peer;
      EXPECT_LE(agent["alignment_error_deg"][peer].get<double>(), max_deg) << name << " -> " << peer;
      ASSERT_TRUE(agent["alignment_consistency_m"].contains(peer)) << peer << " does not hold " << name;
      EXPECT_LE(agent["alignment_consistency_m"][peer].get<double>(), 0.01) << name << " <-> " << peer;
      EXPECT_LE(agent["alignment_consistency_deg"][peer].get<double>(), 0.05) << name << " <-> " << peer;
    }
  }
}

TEST(Demo, TwoRobotsAlignAndCompleteTheMapFasterThanOne) {
  const std::string base = std::filesystem::temp_directory_path() / "sgraphs-demo-test";
  const Json two = runScenario("construction_site", 81, base + "-two");
  ASSERT_TRUE(two.contains("agents"));
  expectAlignmentsRight(two, 0.05, 0.05);  // 5 cm and 1 deg
  double two_complete = 0.0;
  for (const auto& [name, agent] : two["agents"].items()) {
    const std::string peer = name == "a" ? "b" : "a";
    ASSERT_TRUE(agent["alignment_error_m"].contains(peer)) << name << " never aligned";
    EXPECT_EQ(agent["rooms_in_map"], agent["rooms_gt"]) << name << ": every room, own or imported";
    EXPECT_LE(agent["room_centre_error_m"].get<double>(), 0.15) << name;
    EXPECT_LE(agent["rooms_in_map_centre_error_max_m"].get<double>(), 0.15) << name << ": own or imported";
    ASSERT_FALSE(agent["time_to_complete_map_s"].is_null()) << name;
    two_complete = std::max(two_complete, agent["time_to_complete_map_s"].get<double>());
  }

  const Json one = runScenario("construction_site_single", 82, base + "-single");
  ASSERT_TRUE(one.contains("agents"));
  const Json& single = one["agents"]["a"];
  ASSERT_FALSE(single["time_to_complete_map_s"].is_null());
  const double ratio = two_complete / single["time_to_complete_map_s"].get<double>();
  // The paper's Table I: 123 s with two robots against 203 s with one (0.61).
  EXPECT_LE(ratio, 0.65) << "two robots " << two_complete << " s, one robot "
                         << single["time_to_complete_map_s"];
}

// Four agents; every pair aligned directly or through a third, never wrongly.
TEST(Demo, FourAgentsOnOffice4) {
  const std::string out = std::filesystem::temp_directory_path() / "sgraphs-demo-test-office4";
  const Json report = runScenario("office_4", 83, out);
  ASSERT_TRUE(report.contains("agents"));
  // office_4's map origins are 20-35 m apart: 0.1 deg of yaw is 3.5-6 cm at the far origin.
  expectAlignmentsRight(report, 0.10, 0.12);
  std::map<std::string, std::set<std::string>> linked;
  for (const auto& [name, agent] : report["agents"].items()) {
    EXPECT_EQ(agent["rooms_in_map"], agent["rooms_gt"]) << name;
    EXPECT_LE(agent["rooms_in_map_centre_error_max_m"].get<double>(), 0.15) << name << ": own or imported";
    linked[name].insert(name);
    for (const auto& [peer, e] : agent["alignment_error_m"].items()) linked[name].insert(peer);
  }
  // Transitive closure of the alignment graph.
  for (int round = 0; round < 4; ++round) {
    for (auto& [name, set] : linked) {
      for (const auto& other : std::set<std::string>(set)) set.insert(linked[other].begin(), linked[other].end());
    }
  }
  for (const auto& [name, set] : linked) EXPECT_EQ(set.size(), linked.size()) << name;
}

// large_floor: 64 rooms of one size, each furnished differently, eight robots; neighbouring
// robots share one or two rooms, the west robots' rows through the spine at the end of one
// route. Every agent links to all seven others and ends with every space of the floor. The
// map origins are up to 45 m apart, and a link's error at the peer's origin holds both maps'
// errors at the shared rooms, a chain those of every map it goes through (docs/BENCHMARKS.md).
// Seed 1 in real time, one run: every link within 8.2 cm and 0.09 deg; the bounds are
// the ones a user mapping such a floor asks for. A wrong match is a room (6 m) off. Real time on
// two cores: about 6 minutes.
TEST(Demo, EightAgentsOnLargeFloor) {
  const std::string out = std::filesystem::temp_directory_path() / "sgraphs-demo-test-large-floor";
  const Json report = runScenario("large_floor", 84, out, 1.0);
  ASSERT_TRUE(report.contains("agents"));
  expectAlignmentsRight(report, 0.10, 0.10, 0.3);
  const size_t peers = report["agents"].size() - 1;
  EXPECT_EQ(report["agents"].size(), 8u);
  for (const auto& [name, agent] : report["agents"].items()) {
    EXPECT_EQ(agent["alignment_error_m"].size(), peers) << name << " is not linked to every other agent";
    EXPECT_EQ(agent["rooms_in_map"], agent["rooms_gt"]) << name << ": every room, own or imported";
  }
}

}  // namespace
}  // namespace sgraphs::test
