// Keyframer: a distance / angle gate on the odometry (S-Graphs' keyframe updater).
#pragma once

#include <optional>

#include "agent/slam/slam_config.hpp"
#include "common/geometry.hpp"

namespace sgraphs::slam {

class Keyframer {
 public:
  explicit Keyframer(const KeyframerConfig& config) : config_(config) {}

  // True if the pose has moved far enough from the last keyframe (the first pose always is);
  // the caller then makes it a keyframe and reports that with accept().
  bool isKeyframe(const Isometry3& T_odom_sensor) const;
  void accept(const Isometry3& T_odom_sensor) { last_ = T_odom_sensor; }
  // The pose of the last keyframe accepted (saved and restored with the agent's state).
  const std::optional<Isometry3>& last() const { return last_; }
  void restore(const std::optional<Isometry3>& last) { last_ = last; }

 private:
  KeyframerConfig config_;
  std::optional<Isometry3> last_;
};

}  // namespace sgraphs::slam
