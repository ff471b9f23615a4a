// input.odometry: lidar — a source whose odometry is the LiDAR odometry of another source's
// scans (agent/input/lidar_odometry.hpp). Frames keep the inner source's index and stamp;
// T_odom_sensor is the estimate (identity at the first frame) and scan() the deskewed points.
// Every frame's scan is decoded and registered in next(), keyframe or not.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "agent/input/lidar_odometry.hpp"
#include "agent/input/sensor_source.hpp"

namespace sgraphs::input {

class LidarOdometrySource final : public SensorSource {
 public:
  // deskew false: the scans' per-point times are ignored (input.deskew).
  LidarOdometrySource(std::unique_ptr<SensorSource> inner, const LidarOdometrySettings& settings,
                      bool deskew = true);

  std::optional<SensorFrame> next() override;
  bool ready() override { return inner_->ready(); }
  // The deskewed scan of the frame next() returned last; an earlier frame's scan is the inner
  // source's, as it was recorded (consumers ask for the frame they were just given).
  PointCloud scan(const SensorFrame& frame) override;
  const std::string& robot() const override { return inner_->robot(); }
  double duration_s() const override { return inner_->duration_s(); }

  const LidarOdometry& odometry() const { return odometry_; }
  const LidarOdometryResult& lastResult() const { return last_result_; }
  std::size_t rejected() const { return rejected_; }  // registrations that kept the prediction

 private:
  std::unique_ptr<SensorSource> inner_;
  LidarOdometry odometry_;
  LidarOdometryResult last_result_;
  std::optional<std::size_t> last_index_;
  PointCloud last_points_sensor_;  // deskewed
  std::size_t rejected_ = 0;
  bool deskew_ = true;
};

}  // namespace sgraphs::input
