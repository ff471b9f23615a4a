// One simulated scenario: the building, its ray-casting world and each robot's ground-truth
// and odometry trajectory at the frame rate. This is the single code path behind both the sim
// sensor source and `sgraphs-sim export`, so the two give identical frames and scans.
//
// Frames: robot time t_k = k / frame_rate_hz. The sensor frame sits sensor_height above the
// robot's footprint, x forward, z up. T_world_odom = T_world_sensor_true(0), so that
// T_odom_sensor(0) = identity and, at ground truth, T_world_sensor = T_world_odom * T_odom_sensor.
//
// Random streams: clutter from building.seed (the building is fixed per scenario); odometry
// drift and LiDAR noise/dropouts from the run seed (--seed), one stream per robot and, for
// scans, per frame index: a scan depends only on (scenario, seed, robot, index).
//
// Effects (scenario.effects, all off by default): gait sway tilts T_world_sensor about the
// gravity-aligned body pose (T_world_odom = T_world_body(0), so T_odom_sensor(0) is the tilt at
// frame 0); motion distortion casts each azimuth step from the pose at its time (the body pose
// interpolated between frames, the sway at that time); people walk on their own (run seed).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/box_world.hpp"
#include "sim/building.hpp"
#include "sim/gait.hpp"
#include "sim/lidar.hpp"
#include "sim/people.hpp"
#include "sim/scenario.hpp"
#include "sim/trajectory.hpp"

namespace sgraphs::sim {

constexpr double kFrameRateHz = 10.0;

struct RobotRun {
  RobotSpec spec;
  Route route;
  LidarModel lidar;
  Isometry3 T_world_odom = Isometry3::Identity();
  std::vector<Isometry3> T_world_sensor;  // ground truth, one per frame
  std::vector<Isometry3> T_odom_sensor;   // drifting odometry, one per frame
  std::vector<Isometry3> T_world_body;    // ground truth without gait sway (= T_world_sensor without it)
  SwaySpec sway;
  SwayPhase sway_phase;

  std::size_t frames() const { return T_world_sensor.size(); }
  static double stamp(std::size_t index) { return static_cast<double>(index) / kFrameRateHz; }
  double duration_s() const { return frames() == 0 ? 0.0 : stamp(frames() - 1); }
  Isometry3 T_odom_sensor_true(std::size_t index) const { return T_world_odom.inverse() * T_world_sensor[index]; }
  // The true sensor pose tau seconds after frame `index` (tau = 0: T_world_sensor[index]).
  Isometry3 T_world_sensor_at(std::size_t index, double tau) const;
};

class Simulation {
 public:
  // Plans every robot (or only `only_robot` if non-empty; unknown name -> ScenarioError).
  // Throws ScenarioError on a bad scenario.
  Simulation(Scenario scenario, std::uint64_t seed, const std::string& only_robot = "");

  const Scenario& scenario() const { return scenario_; }
  std::uint64_t seed() const { return seed_; }
  const Building& building() const { return building_; }
  const World& world() const { return *world_; }  // boxes, or the scenario's octree
  const std::vector<RobotRun>& robots() const { return robots_; }
  const RobotRun* robot(const std::string& name) const;
  const std::vector<Walker>& walkers() const { return walkers_; }  // effects.people

  // The scan of one frame, in the sensor frame; the same for the same (seed, robot, index).
  // Const and without shared mutable state: safe to call from several threads. With motion
  // distortion, points are in the sensor frame at their own time and time_s is filled.
  Scan scan(const RobotRun& robot, std::size_t index) const;

 private:
  Scenario scenario_;
  std::uint64_t seed_;
  Building building_;
  std::unique_ptr<World> world_;
  std::vector<RobotRun> robots_;
  std::vector<Walker> walkers_;
};

}  // namespace sgraphs::sim
