#include "sim/simulation.hpp"

#include "sim/odometry.hpp"
#include "sim/rng.hpp"
#ifdef SGRAPHS_SIM_OCTOMAP
#include "sim/octree_world.hpp"
#endif

namespace sgraphs::sim {

Simulation::Simulation(Scenario scenario, std::uint64_t seed, const std::string& only_robot)
    : scenario_(std::move(scenario)), seed_(seed), building_(buildBuilding(scenario_)) {
  if (scenario_.octree_file.empty()) {
    world_ = std::make_unique<BoxWorld>(building_);
  } else {
#ifdef SGRAPHS_SIM_OCTOMAP
    try {
      world_ = std::make_unique<OctreeWorld>(scenario_.octree_file);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(scenario_.source + ": world.octree: " + e.what());
    }
#else
    throw ScenarioError(scenario_.source + ": world.octree: this build has no OctoMap support");
#endif
  }
  if (!only_robot.empty() && !scenario_.findRobot(only_robot)) {
    std::string names;
    for (const auto& r : scenario_.robots) names += (names.empty() ? "" : ", ") + r.name;
    throw ScenarioError(scenario_.source + ": no robot '" + only_robot + "' (robots: " + names + ")");
  }
  for (const auto& spec : scenario_.robots) {
    if (!only_robot.empty() && spec.name != only_robot) continue;
    RobotRun run;
    run.spec = spec;
    run.route = spec.waypoints.empty() ? planRoute(building_, spec, scenario_.source)
                                       : planWaypointRoute(*world_, building_, spec, scenario_.source);
    run.lidar = lidarModel(spec.lidar);
    run.T_world_sensor = sampleTrajectory(run.route, spec, building_.floorZ(), kFrameRateHz);
    run.T_world_odom = run.T_world_sensor.front();
    Rng rng(streamSeed(seed_, spec.name, "odometry"));
    run.T_odom_sensor = simulateOdometry(run.T_world_sensor, spec.odometry, rng);
    robots_.push_back(std::move(run));
  }
}

const RobotRun* Simulation::robot(const std::string& name) const {
  for (const auto& r : robots_)
    if (r.spec.name == name) return &r;
  return nullptr;
}

Scan Simulation::scan(const RobotRun& robot, std::size_t index) const {
  if (index >= robot.frames()) return {};
  Rng rng(streamSeed(seed_, robot.spec.name, "scan", index));
  return simulateScan(*world_, robot.T_world_sensor[index], robot.lidar, rng);
}

}  // namespace sgraphs::sim
