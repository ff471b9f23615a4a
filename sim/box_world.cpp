#include "sim/box_world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sgraphs::sim {

float surfaceIntensity(Surface surface) {
  switch (surface) {
    case Surface::Wall: return 0.5f;
    case Surface::Floor: return 0.3f;
    case Surface::Ceiling: return 0.4f;
    case Surface::Clutter: return 0.8f;
    case Surface::Pillar: return 0.6f;
  }
  return 0.5f;
}

double raycastRound(const RoundObject& object, const Vector3& o, const Vector3& d, Vector3* normal) {
  if (object.shape == RoundShape::Sphere) {
    const Vector3 oc = o - object.centre;
    const double b = oc.dot(d), c = oc.squaredNorm() - object.radius * object.radius;
    if (c <= 0.0) return -1.0;
    const double disc = b * b - c;
    if (disc < 0.0) return -1.0;
    const double t = -b - std::sqrt(disc);
    if (t <= 0.0) return -1.0;
    *normal = (o + t * d - object.centre) / object.radius;
    return t;
  }
  const Eigen::Vector2d oc = o.head<2>() - object.centre.head<2>();
  const double z0 = object.centre.z(), z1 = z0 + object.height;
  const double r2 = object.radius * object.radius;
  if (oc.squaredNorm() <= r2 && o.z() >= z0 && o.z() <= z1) return -1.0;
  // The top cap, seen from above.
  if (d.z() < 0.0 && o.z() > z1) {
    const double t = (z1 - o.z()) / d.z();
    if ((oc + t * d.head<2>()).squaredNorm() <= r2) {
      *normal = Vector3::UnitZ();
      return t;
    }
  }
  const double a = d.head<2>().squaredNorm();
  if (a < 1e-12) return -1.0;
  const double b = oc.dot(d.head<2>()), c = oc.squaredNorm() - r2;
  const double disc = b * b - a * c;
  if (c <= 0.0 || disc < 0.0) return -1.0;
  const double t = (-b - std::sqrt(disc)) / a;
  const double z = o.z() + t * d.z();
  if (t <= 0.0 || z < z0 || z > z1) return -1.0;
  const Eigen::Vector2d n = (oc + t * d.head<2>()) / object.radius;
  *normal = Vector3(n.x(), n.y(), 0.0);
  return t;
}

double wallRelief(const WallReliefSpec& relief, int axis, double face, double along, double z) {
  // Phases from the face's position and orientation: each face has its own pattern.
  const double phi = 7.31 * face + 1.7 * axis, psi = 3.17 * face + 0.9 * axis;
  const double k = 2.0 * M_PI / relief.wavelength;
  return relief.amplitude * std::sin(k * along + phi) * std::sin(k * z + psi);
}

BoxWorld::BoxWorld(std::vector<Box> boxes, double floor_z, double ceiling_z, double cell_size,
                   std::vector<RoundObject> round, WallReliefSpec relief)
    : boxes_(std::move(boxes)), floor_z_(floor_z), ceiling_z_(ceiling_z), cell_(cell_size),
      round_(std::move(round)), relief_(relief) {
  Eigen::Vector2d lo(0, 0), hi(1, 1);
  if (!boxes_.empty()) {
    lo = boxes_[0].min.head<2>();
    hi = boxes_[0].max.head<2>();
    for (const auto& b : boxes_) {
      lo = lo.cwiseMin(b.min.head<2>());
      hi = hi.cwiseMax(b.max.head<2>());
    }
  }
  for (const auto& r : round_) {
    lo = lo.cwiseMin(r.centre.head<2>() - Eigen::Vector2d::Constant(r.radius));
    hi = hi.cwiseMax(r.centre.head<2>() + Eigen::Vector2d::Constant(r.radius));
  }
  grid_min_ = lo - Eigen::Vector2d::Constant(cell_);
  nx_ = static_cast<int>(std::ceil((hi.x() - grid_min_.x()) / cell_)) + 1;
  ny_ = static_cast<int>(std::ceil((hi.y() - grid_min_.y()) / cell_)) + 1;
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx_) * ny_);
  for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
    const auto& b = boxes_[i];
    const int x0 = static_cast<int>(std::floor((b.min.x() - grid_min_.x()) / cell_));
    const int x1 = static_cast<int>(std::floor((b.max.x() - grid_min_.x()) / cell_));
    const int y0 = static_cast<int>(std::floor((b.min.y() - grid_min_.y()) / cell_));
    const int y1 = static_cast<int>(std::floor((b.max.y() - grid_min_.y()) / cell_));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) cells[static_cast<std::size_t>(y) * nx_ + x].push_back(i);
  }
  cell_start_.reserve(cells.size() + 1);
  cell_start_.push_back(0);
  for (const auto& c : cells) {
    cell_boxes_.insert(cell_boxes_.end(), c.begin(), c.end());
    cell_start_.push_back(static_cast<std::uint32_t>(cell_boxes_.size()));
  }
  if (round_.empty()) return;
  std::vector<std::vector<std::uint32_t>> round_cells(cells.size());
  for (std::uint32_t i = 0; i < round_.size(); ++i) {
    const Eigen::Vector2d rmin = round_[i].centre.head<2>() - Eigen::Vector2d::Constant(round_[i].radius) - grid_min_;
    const Eigen::Vector2d rmax = round_[i].centre.head<2>() + Eigen::Vector2d::Constant(round_[i].radius) - grid_min_;
    for (int y = static_cast<int>(std::floor(rmin.y() / cell_)); y <= static_cast<int>(std::floor(rmax.y() / cell_)); ++y)
      for (int x = static_cast<int>(std::floor(rmin.x() / cell_)); x <= static_cast<int>(std::floor(rmax.x() / cell_)); ++x)
        round_cells[static_cast<std::size_t>(y) * nx_ + x].push_back(i);
  }
  round_start_.push_back(0);
  for (const auto& c : round_cells) {
    cell_round_.insert(cell_round_.end(), c.begin(), c.end());
    round_start_.push_back(static_cast<std::uint32_t>(cell_round_.size()));
  }
}

std::optional<RayHit> BoxWorld::raycast(const Vector3& o, const Vector3& d, double max_range) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Vector3 inv(d.x() != 0 ? 1.0 / d.x() : kInf, d.y() != 0 ? 1.0 / d.y() : kInf,
                    d.z() != 0 ? 1.0 / d.z() : kInf);

  // Floor and ceiling bound every ray that is not horizontal.
  double best = max_range;
  RayHit hit;
  bool found = false;
  if (d.z() < 0 && o.z() > floor_z_) {
    const double t = (floor_z_ - o.z()) * inv.z();
    if (t < best) {
      best = t;
      hit = {t, Vector3::UnitZ(), surfaceIntensity(Surface::Floor)};
      found = true;
    }
  } else if (d.z() > 0 && o.z() < ceiling_z_) {
    const double t = (ceiling_z_ - o.z()) * inv.z();
    if (t < best) {
      best = t;
      hit = {t, -Vector3::UnitZ(), surfaceIntensity(Surface::Ceiling)};
      found = true;
    }
  }

  // Clip the ray to the grid in xy.
  const Eigen::Vector2d gmax = grid_min_ + cell_ * Eigen::Vector2d(nx_, ny_);
  double t_enter = 0.0, t_leave = best;
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < grid_min_[a] || o[a] >= gmax[a]) return found ? std::optional<RayHit>(hit) : std::nullopt;
      continue;
    }
    double t0 = (grid_min_[a] - o[a]) * inv[a], t1 = (gmax[a] - o[a]) * inv[a];
    if (t0 > t1) std::swap(t0, t1);
    t_enter = std::max(t_enter, t0);
    t_leave = std::min(t_leave, t1);
  }
  if (t_enter >= t_leave) return found ? std::optional<RayHit>(hit) : std::nullopt;

  const Eigen::Vector2d p = o.head<2>() + t_enter * d.head<2>() - grid_min_;
  int cx = std::clamp(static_cast<int>(p.x() / cell_), 0, nx_ - 1);
  int cy = std::clamp(static_cast<int>(p.y() / cell_), 0, ny_ - 1);
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  const double dt_x = std::abs(cell_ * inv.x()), dt_y = std::abs(cell_ * inv.y());
  double next_x = d.x() == 0 ? kInf
                             : ((cx + (step_x > 0 ? 1 : 0)) * cell_ + grid_min_.x() - o.x()) * inv.x();
  double next_y = d.y() == 0 ? kInf
                             : ((cy + (step_y > 0 ? 1 : 0)) * cell_ + grid_min_.y() - o.y()) * inv.y();
  int hit_box = -1, hit_round = -1;
  int hit_axis = 0;
  Vector3 round_normal = Vector3::UnitZ();
  while (true) {
    const std::size_t cell = static_cast<std::size_t>(cy) * nx_ + cx;
    for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
      const Box& b = boxes_[cell_boxes_[k]];
      // Slab test; the entry axis gives the face normal.
      double tmin = -kInf, tmax = kInf;
      int axis = 0;
      for (int a = 0; a < 3; ++a) {
        double t0 = (b.min[a] - o[a]) * inv[a], t1 = (b.max[a] - o[a]) * inv[a];
        if (std::isnan(t0) || std::isnan(t1)) {  // d[a] == 0 with o on a face: treat as inside the slab
          if (o[a] < b.min[a] || o[a] > b.max[a]) { tmin = kInf; break; }
          continue;
        }
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > tmin) { tmin = t0; axis = a; }
        tmax = std::min(tmax, t1);
      }
      if (tmin <= tmax && tmin > 0.0 && tmin < best) {
        best = tmin;
        hit_box = static_cast<int>(cell_boxes_[k]);
        hit_axis = axis;
        hit_round = -1;
      }
    }
    if (!round_start_.empty()) {
      for (std::uint32_t k = round_start_[cell]; k < round_start_[cell + 1]; ++k) {
        Vector3 n;
        const double t = raycastRound(round_[cell_round_[k]], o, d, &n);
        if (t > 0.0 && t < best) {
          best = t;
          hit_round = static_cast<int>(cell_round_[k]);
          hit_box = -1;
          round_normal = n;
        }
      }
    }
    const double t_exit = std::min(next_x, next_y);
    if (best <= t_exit || t_exit >= t_leave) break;
    if (next_x < next_y) {
      cx += step_x;
      next_x += dt_x;
      if (cx < 0 || cx >= nx_) break;
    } else {
      cy += step_y;
      next_y += dt_y;
      if (cy < 0 || cy >= ny_) break;
    }
  }
  if (hit_round >= 0) return RayHit{best, round_normal, surfaceIntensity(Surface::Clutter)};
  if (hit_box >= 0) {
    Vector3 n = Vector3::Zero();
    n[hit_axis] = d[hit_axis] > 0 ? -1.0 : 1.0;
    const Surface surface = boxes_[hit_box].surface;
    if (relief_.amplitude > 0.0 && surface == Surface::Wall && hit_axis < 2) {
      const Vector3 p = o + best * d;
      const double delta = wallRelief(relief_, hit_axis, p[hit_axis], p[1 - hit_axis], p.z());
      // Moving the surface by delta towards the viewer shortens the ray by delta / cos(incidence);
      // grazing rays are capped at 4 delta.
      best = std::max(1e-3, best - delta / std::max(0.25, std::abs(d[hit_axis])));
    }
    return RayHit{best, n, surfaceIntensity(surface)};
  }
  return found ? std::optional<RayHit>(hit) : std::nullopt;
}

}  // namespace sgraphs::sim
