#include "sim/simulation.hpp"

#include <algorithm>

#include "sim/odometry.hpp"
#include "sim/rng.hpp"
#ifdef SGRAPHS_SIM_OCTOMAP
#include "sim/octree_world.hpp"
#endif

namespace sgraphs::sim {
namespace {

// One robot's sweep: the pose over the sweep (fixed without motion distortion) and the people
// where they are (at the frame's stamp without motion distortion).
class RobotSweep final : public SweepScene {
 public:
  RobotSweep(const World& world, const RobotRun& robot, std::size_t index, const std::vector<Walker>& walkers,
             double floor_z, bool distorted)
      : world_(world), robot_(robot), index_(index), distorted_(distorted), people_(world, walkers, floor_z),
        has_people_(!walkers.empty()) {}

  Isometry3 T_world_sensor(double t) const override {
    return distorted_ ? robot_.T_world_sensor_at(index_, t) : robot_.T_world_sensor[index_];
  }
  const World& worldAt(double t) override {
    if (!has_people_) return world_;
    people_.setTime(RobotRun::stamp(index_) + (distorted_ ? t : 0.0));
    return people_;
  }

 private:
  const World& world_;
  const RobotRun& robot_;
  std::size_t index_;
  bool distorted_;
  PeopleWorld people_;
  bool has_people_;
};

}  // namespace

Isometry3 RobotRun::T_world_sensor_at(std::size_t index, double tau) const {
  if (tau == 0.0 || index >= frames()) return T_world_sensor[std::min(index, frames() - 1)];
  const double s = std::clamp(tau * kFrameRateHz, 0.0, 1.0);
  const Isometry3& a = T_world_body[index];
  const Isometry3& b = index + 1 < frames() ? T_world_body[index + 1] : a;
  Isometry3 T = Isometry3::Identity();
  T.translation() = (1.0 - s) * a.translation() + s * b.translation();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  if (sway.enabled()) T.linear() = T.linear() * swayRotation(sway, sway_phase, stamp(index) + tau);
  return T;
}

Simulation::Simulation(Scenario scenario, std::uint64_t seed, const std::string& only_robot)
    : scenario_(std::move(scenario)), seed_(seed), building_(buildBuilding(scenario_)) {
  if (scenario_.octree_file.empty()) {
    world_ = std::make_unique<BoxWorld>(building_, 1.0, scenario_.effects.wall_relief);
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
    run.T_world_body = sampleTrajectory(run.route, spec, building_.floorZ(), kFrameRateHz);
    run.T_world_sensor = run.T_world_body;
    run.T_world_odom = run.T_world_body.front();
    Rng rng(streamSeed(seed_, spec.name, "odometry"));
    run.T_odom_sensor = simulateOdometry(run.T_world_body, spec.odometry, rng);
    run.sway = scenario_.effects.sway;
    if (run.sway.enabled()) {
      run.sway_phase = swayPhase(scenario_.building.seed, spec.name);
      std::vector<Matrix3> tilt;
      for (std::size_t k = 0; k < run.frames(); ++k) {
        tilt.push_back(swayRotation(run.sway, run.sway_phase, RobotRun::stamp(k)));
        run.T_world_sensor[k].linear() = run.T_world_body[k].linear() * tilt.back();
      }
      Rng imu(streamSeed(seed_, spec.name, "imu"));
      reportImuAttitude(run.T_odom_sensor, tilt, run.sway.imu_sigma_deg * M_PI / 180.0, imu);
    }
    robots_.push_back(std::move(run));
  }
  if (scenario_.effects.people.count > 0) walkers_ = placeWalkers(building_, scenario_.effects.people, seed_);
}

const RobotRun* Simulation::robot(const std::string& name) const {
  for (const auto& r : robots_)
    if (r.spec.name == name) return &r;
  return nullptr;
}

Scan Simulation::scan(const RobotRun& robot, std::size_t index) const {
  if (index >= robot.frames()) return {};
  Rng rng(streamSeed(seed_, robot.spec.name, "scan", index));
  const bool distorted = scenario_.effects.motion_distortion;
  if (!distorted && walkers_.empty()) return simulateScan(*world_, robot.T_world_sensor[index], robot.lidar, rng);
  RobotSweep sweep(*world_, robot, index, walkers_, building_.floorZ(), distorted);
  Scan scan = simulateSweep(sweep, robot.lidar, rng);
  if (!distorted) scan.time_s.clear();
  return scan;
}

}  // namespace sgraphs::sim
