#include "agent/input/deskew_source.hpp"

#include <utility>

#include "agent/input/deskew.hpp"

namespace sgraphs::input {

DeskewSource::DeskewSource(std::unique_ptr<SensorSource> inner) : inner_(std::move(inner)) {}

std::optional<SensorFrame> DeskewSource::next() {
  std::optional<SensorFrame> frame = inner_->next();
  if (!frame) return std::nullopt;
  Motion motion;
  motion.index = frame->index;
  if (previous_) {
    motion.T_previous_current = previous_->T_odom_sensor.inverse() * frame->T_odom_sensor;
    motion.dt_s = frame->stamp_s - previous_->stamp_s;
  }
  recent_.push_back(motion);
  if (recent_.size() > kRecentFrames) recent_.pop_front();
  previous_ = frame;
  return frame;
}

TimedScan DeskewSource::timedScan(const SensorFrame& frame) {
  TimedScan scan = inner_->timedScan(frame);
  if (scan.time_s.empty()) return scan;
  for (const Motion& motion : recent_) {
    if (motion.index != frame.index) continue;
    deskewInPlace(scan.points_sensor, scan.time_s, motion.T_previous_current, motion.dt_s);
    scan.time_s.clear();
    break;
  }
  return scan;
}

PointCloud DeskewSource::scan(const SensorFrame& frame) {
  return std::move(timedScan(frame).points_sensor);
}

}  // namespace sgraphs::input
