// A spinning LiDAR's sweep of a box room, generated analytically: the sensor moves with a
// constant twist during the sweep and each ray is cast from the pose at its own time, so the
// points carry the motion distortion a real sweep has, and the undistorted scan is known.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "agent/input/sensor_source.hpp"
#include "common/geometry.hpp"

namespace sgraphs::input::testing {

struct BoxRoomSweep {
  TimedScan distorted;     // point k measured at time_s[k] in the sensor frame at that time
  PointCloud undistorted;  // the same points in the sensor frame at time 0
};

// Range to the inside of the axis-aligned box [lo, hi] from origin o along unit d (o inside).
inline double rangeInBox(const Vector3& o, const Vector3& d, const Vector3& lo, const Vector3& hi) {
  double range = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] > 1e-12) range = std::min(range, (hi[axis] - o[axis]) / d[axis]);
    if (d[axis] < -1e-12) range = std::min(range, (lo[axis] - o[axis]) / d[axis]);
  }
  return range;
}

// 16 rings over +-15 deg, `azimuth_steps` columns over one revolution taking sweep_s; the
// column at step j fires at time t0_s + j / azimuth_steps * sweep_s. T_world_sensor(t) =
// T_world_sensor0 * exp(t * xi_per_s).
inline BoxRoomSweep sweepBoxRoom(const Isometry3& T_world_sensor0, const Vector6& xi_per_s,
                                 double sweep_s, double t0_s = 0.0, int azimuth_steps = 900) {
  const Vector3 lo(-6.0, -4.0, -1.0), hi(8.0, 5.0, 2.0);
  BoxRoomSweep sweep;
  for (int j = 0; j < azimuth_steps; ++j) {
    const double t = t0_s + sweep_s * j / azimuth_steps;
    const Isometry3 T_world_sensor = T_world_sensor0 * expSE3(t * xi_per_s);
    const double azimuth = 2.0 * M_PI * j / azimuth_steps;
    for (int ring = 0; ring < 16; ++ring) {
      const double elevation = (-15.0 + 2.0 * ring) * M_PI / 180.0;
      const Vector3 d_sensor(std::cos(elevation) * std::cos(azimuth),
                             std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
      const Vector3 o = T_world_sensor.translation();
      const Vector3 d = T_world_sensor.linear() * d_sensor;
      const Vector3 p_world = o + rangeInBox(o, d, lo, hi) * d;
      sweep.distorted.points_sensor.push_back(T_world_sensor.inverse() * p_world);
      sweep.distorted.time_s.push_back(static_cast<float>(t));
      sweep.undistorted.push_back(T_world_sensor0.inverse() * p_world);
    }
  }
  return sweep;
}

inline double maxDistance(const PointCloud& a, const PointCloud& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, (a[i] - b[i]).norm());
  }
  return worst;
}

}  // namespace sgraphs::input::testing
