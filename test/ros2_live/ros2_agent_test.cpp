// sgraphs-agent with input.type ros2, fed live by a ROS 2-style publisher of another vendor
// (cyclone_ros2_publisher: construction_site robot a, exported with 5 Hz scans and 10 Hz
// odometry, played at kRate on loopback), against the same robot through input.type sim: the
// same rooms (kind, centre, size) with the same walls, and an ATE within 1 cm of the sim run's.
// The scans are thinned, so the keyframes differ a little; the map must not. Domain 199.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "sim/eval/trajectory_error.hpp"
#include "sim/export.hpp"
#include "sim/ground_truth.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "test/ros2_live/publisher_process.hpp"
#include "test/support/agent_process.hpp"

namespace sgraphs::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using namespace std::chrono_literals;

constexpr int kDomain = 199;
constexpr double kRate = 4.0;  // robot seconds per wall second: ~34 s for the 135 s walk

Json readJson(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  return in ? Json::parse(in) : Json::object();
}

Vector3 vec(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// The map's planes by id: normal n and offset d of n . x + d = 0.
std::map<int, std::pair<Vector3, double>> planesById(const Json& map) {
  std::map<int, std::pair<Vector3, double>> planes;
  for (const Json& p : map["planes"]) planes[p["id"].get<int>()] = {vec(p["n"]), p["d"].get<double>()};
  return planes;
}

// Every room of `expected` is in `actual`: the same kind, centre within 5 cm, size within 5 cm,
// and each of its walls within 1 deg and 3 cm of one of the matched room's walls.
void expectSameRooms(const Json& expected, const Json& actual) {
  ASSERT_FALSE(expected["rooms"].empty());
  EXPECT_EQ(actual["rooms"].size(), expected["rooms"].size());
  const auto expected_planes = planesById(expected);
  const auto actual_planes = planesById(actual);
  for (const Json& room : expected["rooms"]) {
    const Vector3 centre = vec(room["centre"]);
    SCOPED_TRACE("room at " + std::to_string(centre.x()) + ", " + std::to_string(centre.y()));
    const Json* match = nullptr;
    for (const Json& other : actual["rooms"]) {
      if (other["kind"] == room["kind"] && (vec(other["centre"]) - centre).head<2>().norm() < 0.05) match = &other;
    }
    ASSERT_NE(match, nullptr) << "no room of the ros2 run there";
    EXPECT_NEAR((*match)["length_m"].get<double>(), room["length_m"].get<double>(), 0.05);
    EXPECT_NEAR((*match)["width_m"].get<double>(), room["width_m"].get<double>(), 0.05);
    for (const Json& id : room["planes"]) {
      const auto& [n, d] = expected_planes.at(id.get<int>());
      bool found = false;
      for (const Json& other_id : (*match)["planes"]) {
        const auto& [n2, d2] = actual_planes.at(other_id.get<int>());
        const double cos = n.dot(n2);
        if (std::abs(cos) > std::cos(1.0 * M_PI / 180.0) && std::abs(d - (cos > 0 ? d2 : -d2)) < 0.03) found = true;
      }
      EXPECT_TRUE(found) << "wall " << id << " (n " << n.transpose() << ", d " << d << ") has no match";
    }
  }
}

double ate(const fs::path& trajectory, const fs::path& ground_truth) {
  const auto result = eval::absoluteTrajectoryError(sim::readTum(trajectory.string()), sim::readTum(ground_truth.string()));
  EXPECT_TRUE(result.ok) << trajectory;
  return result.rmse_m;
}

TEST(Ros2Agent, LiveTopicsOfAnotherVendorGiveTheMapOfTheSimulatedRobot) {
  const fs::path dir = fs::temp_directory_path() / ("sgraphs-ros2-agent-" + std::to_string(getpid()));
  fs::remove_all(dir);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() { fs::remove_all(dir); }
  } cleanup{dir};

  // The dataset the publisher plays, and the ground truth.
  {
    sim::Simulation sim(sim::loadScenario(std::string(SGRAPHS_SOURCE_DIR) + "/configs/scenarios/construction_site.yaml"),
                        1, "a");
    sim::ExportOptions options;
    options.scan_hz = 5.0;
    const auto result = sim::exportDataset(sim, (dir / "dataset").string(), options);
    ASSERT_TRUE(result.ok) << result.error;
  }
  const fs::path robot_dir = dir / "dataset" / "a";
  const std::vector<std::string> common = {"input.robot=a", "input.rate=0", "agent.linger_s=0",
                                           "agent.stats_period_s=1"};

  // The same robot simulated.
  {
    auto sets = common;
    sets.insert(sets.end(), {"input.type=sim", "input.scenario=construction_site", "input.seed=1"});
    AgentProcess agent("a", dir / "sim", kDomain, sets);
    ASSERT_EQ(agent.wait(300s), 0) << "the sim agent did not end";
  }

  // Live ROS 2 topics: the agent waits for the first message, ends 3 s after the last.
  {
    auto sets = common;
    sets.insert(sets.end(), {"input.type=ros2", "input.cloud_topic=/points", "input.odom_topic=/odom",
                             "input.ros2_wait_s=60", "input.ros2_idle_s=3"});
    AgentProcess agent("a", dir / "ros2", kDomain, sets);
    PublisherProcess publisher(testDomain(kDomain), robot_dir, kRate, "sensor", 0, 0.0, dir / "publisher.json");
    ASSERT_EQ(publisher.wait(300s), 0) << publisher.output();
    std::cout << "published " << publisher.output();
    ASSERT_EQ(agent.wait(120s), 0) << "the ros2 agent did not end";
    // Everything published was taken: the input's summary line in the agent's log.
    const Json published = Json::parse(publisher.output());
    const std::string expected = std::to_string(published["clouds"].get<int>()) + " clouds and " +
                                 std::to_string(published["odometry"].get<int>()) +
                                 " odometry messages received, 0 and 0 dropped";
    std::ifstream log(dir / "ros2" / "a" / "agent.log");
    std::string line, summary;
    while (std::getline(log, line)) {
      if (line.find("ROS 2 input ended") != std::string::npos) summary = line;
    }
    EXPECT_NE(summary.find(expected), std::string::npos) << "expected '" << expected << "' in: " << summary;
  }

  const Json sim_map = readJson(dir / "sim" / "a" / "map.json");
  const Json ros2_map = readJson(dir / "ros2" / "a" / "map.json");
  expectSameRooms(sim_map, ros2_map);
  const double sim_ate = ate(dir / "sim" / "a" / "trajectory.tum", robot_dir / "groundtruth.tum");
  const double ros2_ate = ate(dir / "ros2" / "a" / "trajectory.tum", robot_dir / "groundtruth.tum");
  std::cout << "ATE sim " << sim_ate << " m, ros2 " << ros2_ate << " m; rooms " << sim_map["rooms"].size() << " / "
            << ros2_map["rooms"].size() << ", planes " << sim_map["planes"].size() << " / "
            << ros2_map["planes"].size() << '\n';
  EXPECT_NEAR(ros2_ate, sim_ate, 0.01);
}

}  // namespace
}  // namespace sgraphs::test
