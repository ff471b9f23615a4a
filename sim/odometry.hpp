// Odometry with drift, in the robot's own frame (identity at the first frame). Each true
// increment Delta_k = T_true(k-1)^-1 T_true(k) is perturbed in the sensor frame,
//   T_odom(k) = T_odom(k-1) * Delta_k * N_k,  N_k = (nx, ny, nz, nyaw) with
//   nx, ny ~ N(0, s_t^2 * ds),  nz ~ N(0, s_z^2 * ds),  nyaw ~ N(0, s_h^2 * ds + s_turn^2 * |dyaw|),
// where ds is the distance walked and dyaw the heading change of the increment: a random walk
// in translation and heading, so errors grow with sqrt(distance) in heading, and the heading
// error makes the position error grow faster. Roll and pitch stay exact (gravity-aligned).
//
// A swaying body (effects.sway) tilts the sensor by R_tilt(k) in every frame. The odometry then
// reports the attitude as an IMU-aided odometry does: the drifting heading, and roll and pitch
// measured against gravity (true tilt plus white noise, not a random walk),
//   R_odom(k) = Rz(yaw_odom(k)) * R_tilt(k) * Rx(n_r) Ry(n_p),  n_r, n_p ~ N(0, s_imu^2),
// which is what the agent's gravity factor expects of gravity-aligned odometry.
#pragma once

#include <vector>

#include "common/geometry.hpp"
#include "sim/rng.hpp"
#include "sim/scenario.hpp"

namespace sgraphs::sim {

std::vector<Isometry3> simulateOdometry(const std::vector<Isometry3>& T_world_sensor_true,
                                        const OdometryNoise& noise, Rng& rng);

// Replaces the attitude of each (gravity-aligned) odometry pose as above; sigma in rad.
void reportImuAttitude(std::vector<Isometry3>& T_odom_sensor, const std::vector<Matrix3>& R_tilt, double sigma_rad,
                       Rng& rng);

}  // namespace sgraphs::sim
