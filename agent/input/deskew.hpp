// Motion compensation of a LiDAR sweep ("deskewing"). A spinning LiDAR takes its points over
// the sweep while the sensor moves, so a scan is not a snapshot of one sensor pose. Given the
// sensor's motion over the sweep, each point is moved into the sensor frame at the frame's
// stamp (time 0), assuming constant velocity (a constant twist) over the sweep:
//
//   T_0_t = exp((t / dt) * log(T_0_dt)),   p_0 = T_0_t * p_t
//
// where T_0_dt is the sensor pose at time dt in the sensor frame at time 0 (e.g. the motion
// between the previous and the current frame), and p_t a point measured at time t (seconds
// after the stamp; negative for sweeps stamped at their end).
#pragma once

#include <vector>

#include "agent/input/sensor_source.hpp"
#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs::input {

// exp(s * log(T)): the pose a constant twist reaches in the fraction s of the time T takes.
Isometry3 interpolateSE3(const Isometry3& T, double s);

// The points of `scan` in the sensor frame at time 0. Without times (or with a number of times
// that is not one per point), or with dt_s <= 0, the points are returned unchanged. Points
// with a non-finite time are left as they are.
PointCloud deskew(const TimedScan& scan, const Isometry3& T_0_dt, double dt_s);

// The same in place, for callers that own the points.
void deskewInPlace(PointCloud& points, const std::vector<float>& time_s, const Isometry3& T_0_dt,
                   double dt_s);

}  // namespace sgraphs::input
