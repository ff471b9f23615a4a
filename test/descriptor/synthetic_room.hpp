// Synthetic rooms for descriptor and broker tests: a box room (walls, floor, optional
// ceiling) with door gaps and clutter boxes, sampled on a regular grid in the room frame
// (origin at the floor centre). Ground truth is exact by construction.
#pragma once

#include <cmath>
#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs::test {

struct DoorGap {
  int wall = 0;            // 0: +x wall, 1: -x wall, 2: +y wall, 3: -y wall
  double centre_m = 0.0;   // position along the wall (its y for x-walls, x for y-walls)
  double width_m = 0.9;
  double height_m = 2.0;
};

struct ClutterBox {
  Vector3 min_room;
  Vector3 max_room;
};

struct RoomSpec {
  double size_x_m = 6.0;
  double size_y_m = 4.0;
  double height_m = 2.8;
  bool ceiling = true;
  std::vector<DoorGap> doors;
  std::vector<ClutterBox> clutter;
};

inline bool inDoor(const RoomSpec& spec, int wall, double along, double z) {
  for (const auto& d : spec.doors) {
    if (d.wall == wall && std::abs(along - d.centre_m) < 0.5 * d.width_m && z < d.height_m) {
      return true;
    }
  }
  return false;
}

inline PointCloud sampleRoom(const RoomSpec& spec, double step_m = 0.05) {
  PointCloud points;
  const double hx = 0.5 * spec.size_x_m, hy = 0.5 * spec.size_y_m, h = spec.height_m;
  for (double z = 0.0; z <= h; z += step_m) {
    for (double y = -hy; y <= hy; y += step_m) {
      if (!inDoor(spec, 0, y, z)) points.emplace_back(hx, y, z);
      if (!inDoor(spec, 1, y, z)) points.emplace_back(-hx, y, z);
    }
    for (double x = -hx; x <= hx; x += step_m) {
      if (!inDoor(spec, 2, x, z)) points.emplace_back(x, hy, z);
      if (!inDoor(spec, 3, x, z)) points.emplace_back(x, -hy, z);
    }
  }
  for (double x = -hx; x <= hx; x += step_m) {
    for (double y = -hy; y <= hy; y += step_m) {
      points.emplace_back(x, y, 0.0);
      if (spec.ceiling) points.emplace_back(x, y, h);
    }
  }
  for (const auto& box : spec.clutter) {
    const Vector3 lo = box.min_room, hi = box.max_room;
    for (double x = lo.x(); x <= hi.x(); x += step_m) {
      for (double y = lo.y(); y <= hi.y(); y += step_m) points.emplace_back(x, y, hi.z());
      for (double z = lo.z(); z <= hi.z(); z += step_m) {
        points.emplace_back(x, lo.y(), z);
        points.emplace_back(x, hi.y(), z);
      }
    }
    for (double y = lo.y(); y <= hi.y(); y += step_m) {
      for (double z = lo.z(); z <= hi.z(); z += step_m) {
        points.emplace_back(lo.x(), y, z);
        points.emplace_back(hi.x(), y, z);
      }
    }
  }
  return points;
}

// An office-like room: one door, a desk and a cabinet, so it has no rotational symmetry.
// No ceiling by default: a VLP-16 (+-15 degrees) at robot height hardly sees it indoors.
inline RoomSpec officeRoom(double size_x_m = 6.0, double size_y_m = 4.0, bool ceiling = false) {
  RoomSpec spec;
  spec.ceiling = ceiling;
  spec.size_x_m = size_x_m;
  spec.size_y_m = size_y_m;
  spec.doors.push_back({3, -0.3 * size_x_m, 0.9, 2.0});
  spec.clutter.push_back({Vector3(0.5 * size_x_m - 1.2, -0.5 * size_y_m + 0.1, 0.0),
                          Vector3(0.5 * size_x_m - 0.1, -0.5 * size_y_m + 0.8, 0.75)});
  spec.clutter.push_back({Vector3(-0.5 * size_x_m + 0.1, 0.5 * size_y_m - 0.5, 0.0),
                          Vector3(-0.5 * size_x_m + 1.0, 0.5 * size_y_m - 0.1, 1.8)});
  return spec;
}

inline PointCloud transformCloud(const Isometry3& T_b_a, const PointCloud& points_a) {
  PointCloud points_b;
  points_b.reserve(points_a.size());
  for (const auto& p : points_a) points_b.push_back(T_b_a * p);
  return points_b;
}

}  // namespace sgraphs::test
