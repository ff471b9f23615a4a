// Spinning multi-ring LiDAR by ray casting. One scan = every (ring, azimuth step) ray from the
// sensor pose of the frame (no motion distortion: the robot walks < 0.1 m per sweep).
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
};

// rng drives noise and dropouts; give each scan its own stream for reproducibility.
Scan simulateScan(const World& world, const Isometry3& T_world_sensor, const LidarModel& model, Rng& rng);

}  // namespace sgraphs::sim
