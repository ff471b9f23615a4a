#include "agent/input/deskew.hpp"

#include <cmath>

namespace sgraphs::input {

Isometry3 interpolateSE3(const Isometry3& T, double s) { return expSE3(s * logSE3(T)); }

void deskewInPlace(PointCloud& points, const std::vector<float>& time_s, const Isometry3& T_0_dt,
                   double dt_s) {
  if (time_s.size() != points.size() || !(dt_s > 0.0)) return;
  const Vector6 xi_per_s = logSE3(T_0_dt) / dt_s;  // the sweep's constant twist
  // Scanners fire points in groups that share one time (a firing block, a column): the pose
  // is evaluated once per run of equal times, not once per point.
  Isometry3 T_0_t = Isometry3::Identity();
  float last_time = 0.0f;
  bool have_pose = false;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float t = time_s[i];
    if (!std::isfinite(t)) continue;
    if (!have_pose || t != last_time) {
      T_0_t = expSE3(static_cast<double>(t) * xi_per_s);
      last_time = t;
      have_pose = true;
    }
    points[i] = T_0_t * points[i];
  }
}

PointCloud deskew(const TimedScan& scan, const Isometry3& T_0_dt, double dt_s) {
  PointCloud points = scan.points_sensor;
  deskewInPlace(points, scan.time_s, T_0_dt, dt_s);
  return points;
}

}  // namespace sgraphs::input
