#include "agent/slam/keyframer.hpp"

#include <cmath>

namespace sgraphs::slam {

bool Keyframer::isKeyframe(const Isometry3& T_odom_sensor) const {
  if (!last_) return true;
  const Isometry3 T_last_sensor = last_->inverse() * T_odom_sensor;
  const double angle_deg = rotationAngle(T_last_sensor.linear()) * 180.0 / M_PI;
  return T_last_sensor.translation().norm() >= config_.min_distance_m ||
         angle_deg >= config_.min_angle_deg;
}

}  // namespace sgraphs::slam
