#include "sim/people.hpp"

#include <algorithm>
#include <cmath>

#include "sim/box_world.hpp"
#include "sim/rng.hpp"

namespace sgraphs::sim {

Eigen::Vector2d Walker::positionAt(double t) const {
  const double length = (to - from).norm();
  if (length < 1e-9) return from;
  // Distance along the cycle from -> to -> from, folded onto [0, length].
  const double s = std::fmod(start_m + speed * std::max(0.0, t), 2.0 * length);
  const double along = s <= length ? s : 2.0 * length - s;
  return from + (to - from) * (along / length);
}

std::vector<Walker> placeWalkers(const Building& building, const PeopleSpec& spec, std::uint64_t seed) {
  std::vector<int> where;
  for (const auto& name : spec.spaces) where.push_back(building.findSpace(name));
  if (where.empty()) {
    for (const SpaceKind kind : {SpaceKind::Corridor, SpaceKind::Room})
      for (std::size_t i = 0; i < building.spaces.size(); ++i)
        if (building.spaces[i].spec.kind == kind) where.push_back(static_cast<int>(i));
  }
  std::vector<Walker> walkers;
  if (where.empty()) return walkers;
  for (int k = 0; k < spec.count; ++k) {
    const Space& space = building.spaces[where[static_cast<std::size_t>(k) % where.size()]];
    Rng rng(streamSeed(seed, "people", "walker", static_cast<std::uint64_t>(k)));
    const Eigen::Vector2d lo = space.spec.min, hi = space.spec.max;
    const int long_axis = (hi - lo).x() >= (hi - lo).y() ? 0 : 1, across = 1 - long_axis;
    const double margin = spec.radius + 0.3;
    const double half_across = std::max(0.0, 0.5 * (hi - lo)[across] - margin);
    const double offset = 0.5 * (lo + hi)[across] + rng.uniform(-half_across, half_across);
    Walker w;
    w.from[long_axis] = lo[long_axis] + margin;
    w.to[long_axis] = hi[long_axis] - margin;
    w.from[across] = w.to[across] = offset;
    w.speed = spec.speed;
    w.radius = spec.radius;
    w.height = spec.height;
    w.start_m = rng.uniform(0.0, 2.0 * (w.to - w.from).norm());
    walkers.push_back(w);
  }
  return walkers;
}

PeopleWorld::PeopleWorld(const World& base, const std::vector<Walker>& walkers, double floor_z)
    : base_(base), walkers_(walkers) {
  for (const auto& w : walkers_) {
    RoundObject body;
    body.shape = RoundShape::Cylinder;
    body.radius = w.radius;
    body.height = w.height;
    body.centre = Vector3(w.from.x(), w.from.y(), floor_z);
    bodies_.push_back(body);
  }
  setTime(0.0);
}

void PeopleWorld::setTime(double t) {
  for (std::size_t i = 0; i < walkers_.size(); ++i) bodies_[i].centre.head<2>() = walkers_[i].positionAt(t);
}

std::optional<RayHit> PeopleWorld::raycast(const Vector3& o, const Vector3& d, double max_range) const {
  auto hit = base_.raycast(o, d, max_range);
  for (const auto& body : bodies_) {
    Vector3 n;
    const double t = raycastRound(body, o, d, &n);
    if (t > 0.0 && t < (hit ? hit->range : max_range)) hit = RayHit{t, n, 0.35f};
  }
  return hit;
}

}  // namespace sgraphs::sim
