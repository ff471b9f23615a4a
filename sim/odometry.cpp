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

void reportImuAttitude(std::vector<Isometry3>& T_odom_sensor, const std::vector<Matrix3>& R_tilt, double sigma_rad,
                       Rng& rng) {
  for (std::size_t k = 0; k < T_odom_sensor.size() && k < R_tilt.size(); ++k) {
    const double n_roll = rng.normal(sigma_rad), n_pitch = rng.normal(sigma_rad);
    const Matrix3 R_yaw = Eigen::AngleAxisd(yawOf(T_odom_sensor[k]), Vector3::UnitZ()).toRotationMatrix();
    const Matrix3 R_noise =
        (Eigen::AngleAxisd(n_roll, Vector3::UnitX()) * Eigen::AngleAxisd(n_pitch, Vector3::UnitY())).toRotationMatrix();
    T_odom_sensor[k].linear() = R_yaw * R_tilt[k] * R_noise;
  }
}

}  // namespace sgraphs::sim
