#include "agent/input/lidar_odometry_source.hpp"

#include <utility>

namespace sgraphs::input {

LidarOdometrySource::LidarOdometrySource(std::unique_ptr<SensorSource> inner,
                                         const LidarOdometrySettings& settings, bool deskew)
    : inner_(std::move(inner)), odometry_(settings), deskew_(deskew) {}

std::optional<SensorFrame> LidarOdometrySource::next() {
  std::optional<SensorFrame> frame = inner_->next();
  if (!frame) return std::nullopt;
  TimedScan scan = inner_->timedScan(*frame);
  if (!deskew_) scan.time_s.clear();
  last_result_ = odometry_.registerScan(scan.points_sensor, scan.time_s, frame->stamp_s);
  if (odometry_.scans() > 1 && !last_result_.registered) ++rejected_;
  last_index_ = frame->index;
  last_points_sensor_ = std::move(scan.points_sensor);
  frame->T_odom_sensor = last_result_.T_odom_sensor;
  return frame;
}

PointCloud LidarOdometrySource::scan(const SensorFrame& frame) {
  if (last_index_ && *last_index_ == frame.index) return last_points_sensor_;
  return inner_->scan(frame);
}

}  // namespace sgraphs::input
