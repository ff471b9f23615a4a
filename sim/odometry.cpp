#include "sim/odometry.hpp"

#include <cmath>

namespace sgraphs::sim {

std::vector<Isometry3> simulateOdometry(const std::vector<Isometry3>& T_world_sensor_true,
                                        const OdometryNoise& noise, Rng& rng) {
  std::vector<Isometry3> T_odom_sensor;
  if (T_world_sensor_true.empty()) return T_odom_sensor;
  T_odom_sensor.reserve(T_world_sensor_true.size());
  T_odom_sensor.push_back(Isometry3::Identity());
  const double s_h = noise.heading_sigma_deg * M_PI / 180.0;
  const double s_turn = noise.turn_heading_sigma_deg * M_PI / 180.0;
  for (std::size_t k = 1; k < T_world_sensor_true.size(); ++k) {
    const Isometry3 delta = T_world_sensor_true[k - 1].inverse() * T_world_sensor_true[k];
    const double ds = delta.translation().head<2>().norm();
    const double dyaw = std::abs(yawOf(delta));
    // Always four draws per step, so the stream stays aligned whatever the motion.
    const double nx = rng.normal(noise.translation_sigma * std::sqrt(ds));
    const double ny = rng.normal(noise.translation_sigma * std::sqrt(ds));
    const double nz = rng.normal(noise.z_sigma * std::sqrt(ds));
    const double nyaw = rng.normal(std::sqrt(s_h * s_h * ds + s_turn * s_turn * dyaw));
    Isometry3 next = T_odom_sensor.back() * delta * makePose(nx, ny, nz, nyaw);
    next.linear() = Eigen::AngleAxisd(yawOf(next), Vector3::UnitZ()).toRotationMatrix();  // no roll/pitch creep
    T_odom_sensor.push_back(next);
  }
  return T_odom_sensor;
}

}  // namespace sgraphs::sim
