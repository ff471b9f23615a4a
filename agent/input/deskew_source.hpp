// A source whose scans are deskewed (agent/input/deskew.hpp) with the motion of its own
// odometry: the sweep of frame k is corrected with the motion from frame k-1 to frame k,
// taken as the velocity over the sweep (constant velocity). Scans without times pass through
// unchanged, and so do the frames and everything else.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "agent/input/sensor_source.hpp"

namespace sgraphs::input {

class DeskewSource final : public SensorSource {
 public:
  explicit DeskewSource(std::unique_ptr<SensorSource> inner);

  std::optional<SensorFrame> next() override;
  bool ready() override { return inner_->ready(); }
  PointCloud scan(const SensorFrame& frame) override;
  TimedScan timedScan(const SensorFrame& frame) override;  // deskewed: the times are dropped
  const std::string& robot() const override { return inner_->robot(); }
  double duration_s() const override { return inner_->duration_s(); }

 private:
  struct Motion {
    std::size_t index = 0;
    Isometry3 T_previous_current = Isometry3::Identity();  // from the frame before
    double dt_s = 0.0;                                     // 0: first frame, no motion known
  };
  // Recent frames only: consumers ask for the scan of the frame they were just given.
  static constexpr std::size_t kRecentFrames = 16;

  std::unique_ptr<SensorSource> inner_;
  std::optional<SensorFrame> previous_;
  std::deque<Motion> recent_;
};

}  // namespace sgraphs::input
