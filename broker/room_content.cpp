#include "broker/room_content.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "broker/room_checks.hpp"
#include "common/registration/voxel_grid.hpp"

namespace sgraphs::broker {
namespace {

constexpr double kBinM = 0.1;  // histogram bin for the outline (m)

std::map<long, int> histogram(const std::vector<double>& values) {
  std::map<long, int> bins;
  for (const double v : values) ++bins[static_cast<long>(std::floor(v / kBinM))];
  return bins;
}

// Points within 0.15 m of the lines at +-half along values.
std::size_t nearBoth(const std::vector<double>& values, double half) {
  std::size_t n = 0;
  for (const double v : values) n += std::abs(std::abs(v) - half) < 0.15 ? 1 : 0;
  return n;
}

// The floor: the fullest bin below the median height.
double floorOf(const std::vector<double>& zs) {
  std::vector<double> sorted = zs;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  long best_bin = 0;
  int best = -1;
  for (const auto& [bin, count] : histogram(zs)) {
    if ((static_cast<double>(bin) + 0.5) * kBinM < median && count > best) {
      best = count;
      best_bin = bin;
    }
  }
  return (static_cast<double>(best_bin) + 0.5) * kBinM;
}

// The ceiling: the top of the points (a LiDAR's narrow vertical field sees little of it, so
// it is no peak), the 99.5th percentile.
double ceilingOf(const std::vector<double>& zs) {
  std::vector<double> sorted = zs;
  std::sort(sorted.begin(), sorted.end());
  return sorted[static_cast<std::size_t>(0.995 * static_cast<double>(sorted.size() - 1))];
}

// Sharpness of the points' histograms along x and y after a yaw: walls along the axes make
// few, full bins.
double peakiness(const PointCloud& points, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::vector<double> xs, ys;
  xs.reserve(points.size());
  ys.reserve(points.size());
  for (const auto& p : points) {
    xs.push_back(c * p.x() + s * p.y());
    ys.push_back(-s * p.x() + c * p.y());
  }
  double score = 0.0;
  for (const auto* values : {&xs, &ys}) {
    for (const auto& [bin, count] : histogram(*values)) {
      score += static_cast<double>(count) * static_cast<double>(count);
    }
  }
  return score;
}

// The yaw of from + k step, k = 0 .. steps - 1, whose histograms are the sharpest.
double sharpestYaw(const PointCloud& points, double from, double step, int steps) {
  double best_yaw = from, best_score = -1.0;
  for (int k = 0; k < steps; ++k) {
    const double yaw = from + static_cast<double>(k) * step;
    const double score = peakiness(points, yaw);
    if (score > best_score) {
      best_score = score;
      best_yaw = yaw;
    }
  }
  return best_yaw;
}

}  // namespace

double wallHeading(const PointCloud& points_room) {
  constexpr double kDeg = M_PI / 180.0;
  return sharpestYaw(points_room, 0.0, 1.0 * kDeg, 90);
}

Eigen::Vector2d longAxis(const PointCloud& points_room) {
  constexpr double kDeg = M_PI / 180.0;
  if (points_room.size() < 10) return Eigen::Vector2d::UnitX();
  const double coarse = wallHeading(points_room);
  const double yaw = sharpestYaw(points_room, coarse - 1.0 * kDeg, 0.1 * kDeg, 21);
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), v(-u.y(), u.x());
  PointCloud turned;  // the points with u along x and v along y
  turned.reserve(points_room.size());
  for (const auto& p : points_room) turned.emplace_back(u.dot(p.head<2>()), v.dot(p.head<2>()), p.z());
  const Eigen::Vector2d extent = extentOf(turned);
  return extent.x() >= extent.y() ? u : v;
}

PointCloud roomContent(const PointCloud& points_room, const Eigen::Vector2d& size_m,
                       const RoomContentConfig& config) {
  PointCloud content;
  if (points_room.size() < 10 || !size_m.allFinite() || (size_m.array() <= 0.0).any()) {
    return content;
  }
  const double best_yaw = wallHeading(points_room);
  const double c = std::cos(best_yaw), s = std::sin(best_yaw);
  std::vector<double> xs, ys, zs;
  for (const auto& p : points_room) {
    xs.push_back(c * p.x() + s * p.y());
    ys.push_back(-s * p.x() + c * p.y());
    zs.push_back(p.z());
  }
  // The room frame's origin is the room's centre (on the floor) and the wall pairs are
  // size_m apart: the walls stand at +-half a width along the outline's axes, the pair that
  // holds more points there deciding which width goes along which axis.
  Eigen::Vector2d half = 0.5 * size_m;
  if (nearBoth(xs, half.y()) + nearBoth(ys, half.x()) > nearBoth(xs, half.x()) + nearBoth(ys, half.y())) {
    std::swap(half.x(), half.y());
  }
  const double hx = half.x() - config.wall_margin_m, hy = half.y() - config.wall_margin_m;
  const double z0 = floorOf(zs) + config.floor_margin_m;
  const double z1 = ceilingOf(zs) - config.floor_margin_m;
  for (std::size_t i = 0; i < points_room.size(); ++i) {
    if (std::abs(xs[i]) < hx && std::abs(ys[i]) < hy && zs[i] > z0 && zs[i] < z1) {
      content.push_back(points_room[i]);
    }
  }
  return content;
}

double contentOverlap(const PointCloud& content_source, const GaussianVoxelMap& target_fine,
                      const Isometry3& T_target_source, double max_distance_m, int min_points) {
  if (static_cast<int>(content_source.size()) < std::max(min_points, 1) || target_fine.empty()) {
    return -1.0;
  }
  const double inv = target_fine.inverseResolution();
  const double max_sq = max_distance_m * max_distance_m;
  std::size_t near = 0;
  for (const auto& p_source : content_source) {
    const Vector3 p = T_target_source * p_source;
    const Eigen::Vector3i centre = voxelCoordinates(p, inv);
    bool found = false;
    for (int dx = -1; dx <= 1 && !found; ++dx) {
      for (int dy = -1; dy <= 1 && !found; ++dy) {
        for (int dz = -1; dz <= 1 && !found; ++dz) {
          const auto key = packVoxelKey(centre.x() + dx, centre.y() + dy, centre.z() + dz);
          if (!key) continue;
          const GaussianVoxel* voxel = target_fine.find(*key);
          found = voxel != nullptr && (voxel->mean - p).squaredNorm() <= max_sq;
        }
      }
    }
    near += found ? 1 : 0;
  }
  return static_cast<double>(near) / static_cast<double>(content_source.size());
}

}  // namespace sgraphs::broker
