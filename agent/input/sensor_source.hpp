// What an agent consumes: odometry frames in time order and, on demand, the LiDAR scan of a
// frame. The simulator and dataset directories implement it (sim/sensor_sources.hpp); the
// daemon and the offline pipeline only see this interface.
//
// Frames: the LiDAR's odometry pose T_odom_sensor, in the robot's own odometry frame (identity
// at the first frame, drifting afterwards). Scans: points in the sensor frame.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs::input {

struct SensorFrame {
  std::size_t index = 0;  // strictly increasing in time order (the source's frame number)
  double stamp_s = 0.0;   // robot time: seconds since the scenario's start
  Isometry3 T_odom_sensor = Isometry3::Identity();  // odometry pose of the LiDAR (drifting)
};

// A scan with the time of each point within its sweep, where the source knows it (ROS clouds
// with a t/time field, the simulator with motion distortion on).
struct TimedScan {
  PointCloud points_sensor;
  std::vector<float> time_s;  // per point: seconds after the frame's stamp; empty = not known
};

class SensorSource {
 public:
  virtual ~SensorSource() = default;
  virtual std::optional<SensorFrame> next() = 0;          // odometry, in time order; nullopt at end
  // Whether next() returns without waiting for data. Live sources wait for their robot; the
  // daemon asks first so that it goes on serving its peers meanwhile. Files are always ready.
  virtual bool ready() { return true; }
  virtual PointCloud scan(const SensorFrame& frame) = 0;  // points in the sensor frame (lazy)
  // The same points with their times; sources that know no times return none.
  virtual TimedScan timedScan(const SensorFrame& frame) { return {scan(frame), {}}; }
  virtual const std::string& robot() const = 0;
  virtual double duration_s() const = 0;
};

}  // namespace sgraphs::input
