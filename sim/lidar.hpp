// Spinning multi-ring LiDAR by ray casting. One scan = every (ring, azimuth step) ray, either
// all from the sensor pose of the frame (simulateScan: no motion distortion), or each azimuth
// step from the pose at its own time in the sweep (simulateSweep: as a real spinning LiDAR).
// Returns are the true range plus Gaussian noise; a random fraction drops out; returns below
// min_range (the robot's own body) or beyond max_range are lost.
#pragma once

#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"
#include "sim/rng.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace sgraphs::sim {

struct LidarModel {
  std::vector<double> elevations_rad;  // one per ring
  int azimuth_steps = 1800;            // per revolution
  double rate_hz = 10.0;
  double min_range = 0.5;              // m
  double max_range = 100.0;            // m
  double range_sigma = 0.02;           // m, Gaussian range noise
  double dropout = 0.03;               // probability that a return is lost
};

LidarModel vlp16();  // 16 rings over +-15 deg (2 deg apart), 0.2 deg azimuth
LidarModel hdl64();  // 64 rings from -24.9 to +2 deg, 0.2 deg azimuth
LidarModel lidarModel(LidarKind kind);

struct Scan {
  PointCloud points_sensor;
  std::vector<float> intensity;  // one per point
  std::vector<float> time_s;     // per point: s after the sweep's start; empty = not timed
};

// rng drives noise and dropouts; give each scan its own stream for reproducibility.
Scan simulateScan(const World& world, const Isometry3& T_world_sensor, const LidarModel& model, Rng& rng);

// What may change during one sweep: the sensor's pose and the world (people walking).
class SweepScene {
 public:
  virtual ~SweepScene() = default;
  // t: seconds after the sweep's start, in [0, 1 / rate_hz).
  virtual Isometry3 T_world_sensor(double t) const = 0;
  // The world as it is at t; the reference stays valid until the next call.
  virtual const World& worldAt(double t) = 0;
};

// Azimuth step j fires at t_j = j / (azimuth_steps * rate_hz) (all rings at once), from the
// pose at t_j; each point is in the sensor frame at its own time, with time_s = t_j. The random
// stream is drawn exactly as by simulateScan: a static scene gives the same points.
Scan simulateSweep(SweepScene& scene, const LidarModel& model, Rng& rng);

}  // namespace sgraphs::sim
