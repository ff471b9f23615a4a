// What an agent consumes: odometry frames in time order and, on demand, the LiDAR scan of a
// frame. Two implementations: the simulator itself (input.type: sim, scans ray-cast lazily) and
// a dataset directory written by `sgraphs-sim export` or recorded elsewhere (input.type:
// dataset). Both go through the same simulator code, so for one scenario/seed/robot the sim
// source and an unthinned export give the same frames and scans.
//
// Frames: the LiDAR's odometry pose T_odom_sensor, in the robot's own odometry frame (identity
// at the first frame, drifting afterwards). Scans: points in the sensor frame.
//
// Dataset sources return only the frames that have a scan file; `index` is the simulator's
// frame index (the scan file's number), so a full-rate export gives 0, 1, 2, ... and an export
// thinned with --scan-hz 1 gives 0, 10, 20, ... (still strictly increasing, in time order).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs::sim {

struct SensorFrame {
  std::size_t index = 0;     // 0, 1, 2, ... in time order
  double stamp_s = 0.0;      // robot time: seconds since the scenario's start
  Isometry3 T_odom_sensor = Isometry3::Identity();  // odometry pose of the LiDAR (drifting)
};

class SensorSource {
 public:
  virtual ~SensorSource() = default;
  virtual std::optional<SensorFrame> next() = 0;           // odometry, in time order; nullopt at end
  virtual PointCloud scan(const SensorFrame& frame) = 0;   // points in the sensor frame (lazy)
  virtual const std::string& robot() const = 0;
  virtual double duration_s() const = 0;
};

// input.type: sim — no files; scans generated on demand. Throws std::runtime_error with a clear
// message on a bad scenario or an unknown robot.
std::unique_ptr<SensorSource> makeSimSource(const std::string& scenario_name_or_file,
                                            std::uint64_t seed, const std::string& robot);

// input.type: dataset — a directory written by `sgraphs-sim export` (DIR/<robot>/). Throws
// std::runtime_error if odometry.tum is missing or malformed.
std::unique_ptr<SensorSource> makeDatasetSource(const std::string& robot_dir);

}  // namespace sgraphs::sim
