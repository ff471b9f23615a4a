// Synthetic clouds with known planes and rooms for the S-Graph unit tests: walls are vertical
// rectangles (end points a, b, heights), sampled on a grid with Gaussian noise and expressed
// in the sensor frame. Walls are one-sided (a wall's visible face is to the left of a -> b,
// as for a room listed counter-clockwise); there is no other occlusion, so each test places
// walls the sensor could see.
#pragma once

#include <random>
#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs::slam::testing {

struct Wall {
  Eigen::Vector2d a, b;      // end points (world, top-down)
  double z0 = 0.0, z1 = 2.5;  // bottom and top
};

struct Slab {                // horizontal rectangle (floor / ceiling)
  Eigen::Vector2d min, max;
  double z = 0.0;
};

// Four walls of an axis-aligned room [x0, x1] x [y0, y1] (the inside faces).
inline std::vector<Wall> boxRoom(double x0, double y0, double x1, double y1) {
  return {{{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
}

inline PointCloud sampleScene(const std::vector<Wall>& walls, const std::vector<Slab>& slabs,
                              const Isometry3& T_world_sensor, double spacing_m = 0.08,
                              double noise_m = 0.005, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  const Isometry3 T_sensor_world = T_world_sensor.inverse();
  PointCloud points;
  for (const Wall& w : walls) {
    const Eigen::Vector2d ab = w.b - w.a, ap = T_world_sensor.translation().head<2>() - w.a;
    if (ab.x() * ap.y() - ab.y() * ap.x() <= 0.0) continue;  // seen from behind
    const double length = (w.b - w.a).norm();
    for (double s = 0.0; s <= length; s += spacing_m)
      for (double z = w.z0; z <= w.z1; z += spacing_m) {
        const Eigen::Vector2d xy = w.a + (w.b - w.a) * (s / length);
        const Vector3 p(xy.x() + noise(rng), xy.y() + noise(rng), z + noise(rng));
        points.push_back(T_sensor_world * p);
      }
  }
  for (const Slab& f : slabs)
    for (double x = f.min.x(); x <= f.max.x(); x += spacing_m)
      for (double y = f.min.y(); y <= f.max.y(); y += spacing_m)
        points.push_back(T_sensor_world * Vector3(x, y, f.z + noise(rng)));
  return points;
}

}  // namespace sgraphs::slam::testing
