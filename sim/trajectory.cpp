#include "sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace sgraphs::sim {
namespace {

constexpr double kApproach = 0.6;  // m: robots line up this far in front of a door

std::string xy(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(3);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

// The loop inside a room: a rectangle inset from the walls, walked counter-clockwise.
struct Loop {
  Eigen::Vector2d min, max;
  double perimeter() const { return 2.0 * ((max - min).x() + (max - min).y()); }
  // Perimeter coordinate of a point on the rectangle, starting at min, going along +x.
  double coord(const Eigen::Vector2d& p) const {
    const double w = (max - min).x(), h = (max - min).y();
    if (std::abs(p.y() - min.y()) < 1e-9) return p.x() - min.x();
    if (std::abs(p.x() - max.x()) < 1e-9) return w + p.y() - min.y();
    if (std::abs(p.y() - max.y()) < 1e-9) return w + h + max.x() - p.x();
    return 2 * w + h + max.y() - p.y();
  }
  std::vector<Eigen::Vector2d> corners() const {
    return {min, {max.x(), min.y()}, max, {min.x(), max.y()}};
  }
  // Nearest point of the rectangle's boundary.
  Eigen::Vector2d project(const Eigen::Vector2d& p) const {
    Eigen::Vector2d q = p.cwiseMax(min).cwiseMin(max);
    if ((q - p).norm() > 1e-12) return q;  // p was outside: the clamp lies on the boundary
    const double dl = q.x() - min.x(), dr = max.x() - q.x(), db = q.y() - min.y(), dt = max.y() - q.y();
    const double m = std::min({dl, dr, db, dt});
    if (m == dl) q.x() = min.x(); else if (m == dr) q.x() = max.x(); else if (m == db) q.y() = min.y(); else q.y() = max.y();
    return q;
  }
  // Waypoints walking from a to b along the boundary (both on it); full = once around.
  // a and b by value: callers pass elements of `out`, which the pushes may reallocate.
  void walk(const Eigen::Vector2d a, const Eigen::Vector2d b, bool full, std::vector<Eigen::Vector2d>& out) const {
    const double P = perimeter(), sa = coord(a);
    double ccw = std::fmod(coord(b) - sa + P, P);
    bool forward = true;
    if (full) ccw = P;
    else if (ccw > 0.5 * P) forward = false;
    const double span = forward ? ccw : P - ccw;
    std::vector<std::pair<double, Eigen::Vector2d>> steps;
    const auto cs = corners();
    const double cc[4] = {0.0, (max - min).x(), (max - min).x() + (max - min).y(),
                          2 * (max - min).x() + (max - min).y()};
    for (int i = 0; i < 4; ++i) {
      double ds = forward ? std::fmod(cc[i] - sa + P, P) : std::fmod(sa - cc[i] + P, P);
      if (ds > 1e-9 && ds < span - 1e-9) steps.push_back({ds, cs[i]});
    }
    std::sort(steps.begin(), steps.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& s : steps) out.push_back(s.second);
    out.push_back(b);
  }
};

Loop loopOf(const Space& s) {
  const Eigen::Vector2d inset = Eigen::Vector2d::Constant(s.loop_inset);
  return {s.spec.min + inset, s.spec.max - inset};
}

// Spaces from `from` to `to` through doors (breadth first): the doors to pass, in order.
bool findDoors(const Building& b, std::size_t from, std::size_t to, std::vector<std::size_t>& doors) {
  std::vector<int> via(b.spaces.size(), -1);
  std::vector<bool> seen(b.spaces.size(), false);
  std::deque<std::size_t> queue{from};
  seen[from] = true;
  while (!queue.empty()) {
    const std::size_t s = queue.front();
    queue.pop_front();
    if (s == to) break;
    for (std::size_t d = 0; d < b.doors.size(); ++d) {
      const Door& door = b.doors[d];
      const std::size_t n = door.space_a == s ? door.space_b : (door.space_b == s ? door.space_a : s);
      if (n == s || seen[n]) continue;
      seen[n] = true;
      via[n] = static_cast<int>(d);
      queue.push_back(n);
    }
  }
  if (!seen[to]) return false;
  doors.clear();
  for (std::size_t s = to; s != from;) {
    const Door& door = b.doors[via[s]];
    doors.push_back(static_cast<std::size_t>(via[s]));
    s = door.space_a == s ? door.space_b : door.space_a;
  }
  std::reverse(doors.begin(), doors.end());
  return true;
}

}  // namespace

Route planRoute(const Building& b, const RobotSpec& robot, const std::string& source) {
  const std::string who = source + ": robots (" + robot.name + ")";
  Route route;
  const int start_space = b.spaceAt(robot.start);
  if (start_space < 0)
    throw ScenarioError(who + ".start: waypoint " + xy(robot.start) + " is not inside any room or corridor");
  if (!b.isFree(robot.start, kRobotRadius))
    throw ScenarioError(who + ".start: waypoint " + xy(robot.start) + " is inside a wall or clutter");

  auto& pts = route.waypoints;
  pts.push_back(robot.start);
  std::size_t cur = static_cast<std::size_t>(start_space);
  bool on_loop = false;
  auto noteVisit = [&](std::size_t s) {
    const auto& name = b.spaces[s].spec.name;
    if (b.spaces[s].spec.kind == SpaceKind::Room &&
        std::find(route.rooms_visited.begin(), route.rooms_visited.end(), name) == route.rooms_visited.end())
      route.rooms_visited.push_back(name);
  };
  noteVisit(cur);
  // Inside a room, every move runs along (or onto) its loop, which clutter keeps clear of.
  auto moveInside = [&](const Eigen::Vector2d& target_on_loop) {
    const Space& s = b.spaces[cur];
    if (s.spec.kind == SpaceKind::Corridor) {
      pts.push_back(target_on_loop);
      return;
    }
    const Loop loop = loopOf(s);
    if (!on_loop) {
      pts.push_back(loop.project(pts.back()));
      on_loop = true;
    }
    loop.walk(pts.back(), target_on_loop, false, pts);
  };

  for (const auto& target_name : robot.rooms) {
    const std::size_t target = static_cast<std::size_t>(b.findSpace(target_name));
    std::vector<std::size_t> doors;
    if (!findDoors(b, cur, target, doors))
      throw ScenarioError(who + " cannot reach room '" + target_name + "' from '" + b.spaces[cur].spec.name +
                          "' (no chain of doors leads there)");
    for (const std::size_t di : doors) {
      const Door& d = b.doors[di];
      const Eigen::Vector2d u = d.space_a == cur ? d.into_b : Eigen::Vector2d(-d.into_b);
      const std::size_t next = d.space_a == cur ? d.space_b : d.space_a;
      const Eigen::Vector2d mid = d.centre + d.into_b * (0.5 * b.spec.wall_thickness);
      const Eigen::Vector2d before = mid - u * (0.5 * b.spec.wall_thickness + kApproach);
      const Eigen::Vector2d after = mid + u * (0.5 * b.spec.wall_thickness + kApproach);
      if (b.spaces[cur].spec.kind == SpaceKind::Room) moveInside(loopOf(b.spaces[cur]).project(before));
      pts.push_back(before);
      pts.push_back(after);
      cur = next;
      on_loop = false;
      noteVisit(cur);
      if (b.spaces[cur].spec.kind == SpaceKind::Room) moveInside(loopOf(b.spaces[cur]).project(after));
    }
    const Space& s = b.spaces[cur];
    if (s.spec.kind == SpaceKind::Room) {
      const Loop loop = loopOf(s);
      if (!on_loop) {
        pts.push_back(loop.project(pts.back()));
        on_loop = true;
      }
      loop.walk(pts.back(), pts.back(), true, pts);
    } else {
      pts.push_back(s.centre());
    }
  }

  // Drop repeated points, then check that the whole path keeps clear of walls and clutter.
  std::vector<Eigen::Vector2d> clean{pts.front()};
  for (const auto& p : pts)
    if ((p - clean.back()).norm() > 1e-6) clean.push_back(p);
  pts = clean;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double len = (pts[i + 1] - pts[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.05)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = pts[i] + (pts[i + 1] - pts[i]) * (static_cast<double>(k) / n);
      if (!b.isFree(p, kRobotRadius - 0.05)) {
        const int sp = b.spaceAt(p);
        throw ScenarioError(who + ": path passes through a wall or clutter at " + xy(p) +
                            (sp >= 0 ? " in '" + b.spaces[sp].spec.name + "'" : std::string()));
      }
    }
  }
  return route;
}

Route planWaypointRoute(const World& world, const Building& b, const RobotSpec& robot,
                        const std::string& source) {
  const std::string who = source + ": robots (" + robot.name + ")";
  Route route;
  route.waypoints.push_back(robot.start);
  for (const auto& w : robot.waypoints) route.waypoints.push_back(w);
  // Blocked: something within the robot's radius at knee or chest height (or, in a box
  // building, the point inside a box, where rays would start inside and see nothing).
  auto blocked = [&](const Eigen::Vector2d& p) {
    if (!b.boxes.empty() && !b.isFree(p, kRobotRadius - 0.05)) return true;
    for (const double h : {0.3, 1.0}) {
      const Vector3 o(p.x(), p.y(), b.floorZ() + h);
      for (int k = 0; k < 8; ++k) {
        const double a = k * M_PI / 4.0;
        if (world.raycast(o, Vector3(std::cos(a), std::sin(a), 0.0), kRobotRadius - 0.05)) return true;
      }
    }
    return false;
  };
  for (std::size_t i = 0; i < route.waypoints.size(); ++i) {
    if (blocked(route.waypoints[i]))
      throw ScenarioError(who + (i == 0 ? ".start" : ".waypoints[" + std::to_string(i - 1) + "]") + ": waypoint " +
                          xy(route.waypoints[i]) + " is inside a wall or obstacle");
  }
  for (std::size_t i = 0; i + 1 < route.waypoints.size(); ++i) {
    const Eigen::Vector2d a = route.waypoints[i], d = route.waypoints[i + 1] - a;
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / 0.1)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = a + d * (static_cast<double>(k) / n);
      if (blocked(p)) throw ScenarioError(who + ": path passes through a wall or obstacle at " + xy(p));
      const int sp = b.spaceAt(p);
      if (sp >= 0 && b.spaces[sp].spec.kind == SpaceKind::Room &&
          std::find(route.rooms_visited.begin(), route.rooms_visited.end(), b.spaces[sp].spec.name) ==
              route.rooms_visited.end())
        route.rooms_visited.push_back(b.spaces[sp].spec.name);
    }
  }
  return route;
}

std::vector<Isometry3> sampleTrajectory(const Route& route, const RobotSpec& robot, double floor_z,
                                        double rate_hz) {
  // Piecewise motion: turn in place towards the next waypoint, then walk straight to it.
  struct Piece {
    double t0, t1;
    Eigen::Vector2d p0, p1;
    double yaw0, yaw1;
  };
  std::vector<Piece> pieces;
  double t = 0.0, yaw = robot.start_yaw;
  const auto& w = route.waypoints;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const Eigen::Vector2d step = w[i + 1] - w[i];
    const double heading = std::atan2(step.y(), step.x());
    const double turn = wrapAngle(heading - yaw);
    if (std::abs(turn) > 1e-9) {
      const double dt = std::abs(turn) / robot.turn_rate;
      pieces.push_back({t, t + dt, w[i], w[i], yaw, yaw + turn});
      t += dt;
      yaw += turn;
    }
    const double dt = step.norm() / robot.speed;
    pieces.push_back({t, t + dt, w[i], w[i + 1], yaw, yaw});
    t += dt;
  }
  const double z = floor_z + robot.sensor_height;
  std::vector<Isometry3> poses;
  const std::size_t frames = static_cast<std::size_t>(std::floor(t * rate_hz + 1e-9)) + 1;
  poses.reserve(frames);
  std::size_t p = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const double tk = static_cast<double>(k) / rate_hz;
    while (p + 1 < pieces.size() && tk > pieces[p].t1) ++p;
    if (pieces.empty()) {
      poses.push_back(makePose(w[0].x(), w[0].y(), z, robot.start_yaw));
      continue;
    }
    const Piece& pc = pieces[p];
    const double s = pc.t1 > pc.t0 ? std::clamp((tk - pc.t0) / (pc.t1 - pc.t0), 0.0, 1.0) : 1.0;
    const Eigen::Vector2d xy_k = pc.p0 + s * (pc.p1 - pc.p0);
    poses.push_back(makePose(xy_k.x(), xy_k.y(), z, wrapAngle(pc.yaw0 + s * (pc.yaw1 - pc.yaw0))));
  }
  return poses;
}

}  // namespace sgraphs::sim
