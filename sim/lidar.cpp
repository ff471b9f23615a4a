#include "sim/lidar.hpp"

#include <cmath>

namespace sgraphs::sim {

LidarModel vlp16() {
  LidarModel m;
  for (int i = 0; i < 16; ++i) m.elevations_rad.push_back((-15.0 + 2.0 * i) * M_PI / 180.0);
  return m;
}

LidarModel hdl64() {
  LidarModel m;
  for (int i = 0; i < 64; ++i) m.elevations_rad.push_back((-24.9 + 26.9 * i / 63.0) * M_PI / 180.0);
  m.max_range = 120.0;
  m.range_sigma = 0.015;
  return m;
}

LidarModel lidarModel(LidarKind kind) { return kind == LidarKind::Hdl64 ? hdl64() : vlp16(); }

namespace {

// One azimuth step: every ring from one pose.
inline void castStep(const World& world, const Matrix3& R, const Vector3& origin, double ca, double sa,
                     const std::vector<double>& cos_el, const std::vector<double>& sin_el, const LidarModel& model,
                     Rng& rng, Scan& scan) {
  for (std::size_t i = 0; i < cos_el.size(); ++i) {
    const Vector3 dir_sensor(cos_el[i] * ca, cos_el[i] * sa, sin_el[i]);
    // Draw both numbers for every ray so the stream does not depend on what was hit.
    const double noise = rng.normal(model.range_sigma);
    const bool dropped = rng.bernoulli(model.dropout);
    const auto hit = world.raycast(origin, R * dir_sensor, model.max_range);
    if (!hit || dropped) continue;
    const double range = hit->range + noise;
    if (range < model.min_range || range > model.max_range) continue;
    scan.points_sensor.push_back(dir_sensor * range);
    scan.intensity.push_back(hit->intensity);
  }
}

Scan reserveScan(const LidarModel& model, bool timed) {
  Scan scan;
  const std::size_t rays = model.elevations_rad.size() * static_cast<std::size_t>(model.azimuth_steps);
  scan.points_sensor.reserve(rays);
  scan.intensity.reserve(rays);
  if (timed) scan.time_s.reserve(rays);
  return scan;
}

}  // namespace

Scan simulateScan(const World& world, const Isometry3& T_world_sensor, const LidarModel& model, Rng& rng) {
  Scan scan = reserveScan(model, false);
  const Matrix3 R = T_world_sensor.linear();
  const Vector3 origin = T_world_sensor.translation();
  std::vector<double> cos_el, sin_el;
  for (const double e : model.elevations_rad) {
    cos_el.push_back(std::cos(e));
    sin_el.push_back(std::sin(e));
  }
  // Firing order: all rings at one azimuth, then the next azimuth.
  for (int j = 0; j < model.azimuth_steps; ++j) {
    const double az = 2.0 * M_PI * j / model.azimuth_steps;
    castStep(world, R, origin, std::cos(az), std::sin(az), cos_el, sin_el, model, rng, scan);
  }
  return scan;
}

Scan simulateSweep(SweepScene& scene, const LidarModel& model, Rng& rng) {
  Scan scan = reserveScan(model, true);
  std::vector<double> cos_el, sin_el;
  for (const double e : model.elevations_rad) {
    cos_el.push_back(std::cos(e));
    sin_el.push_back(std::sin(e));
  }
  const double step_s = 1.0 / (model.azimuth_steps * model.rate_hz);
  for (int j = 0; j < model.azimuth_steps; ++j) {
    const double az = 2.0 * M_PI * j / model.azimuth_steps;
    const double t = j * step_s;
    const Isometry3 T = scene.T_world_sensor(t);
    castStep(scene.worldAt(t), T.linear(), T.translation(), std::cos(az), std::sin(az), cos_el, sin_el, model, rng,
             scan);
    scan.time_s.resize(scan.points_sensor.size(), static_cast<float>(t));
  }
  return scan;
}

}  // namespace sgraphs::sim
