#include "sim/building.hpp"

#include <algorithm>
#include <cmath>

#include "sim/rng.hpp"

namespace sgraphs::sim {
namespace {

constexpr double kEps = 1e-6;
constexpr double kDoorMargin = 0.1;       // m: a door keeps this far from the corners
constexpr double kRobotClearance = 0.45;  // m: clutter keeps this far from the robot's loop

Side opposite(Side s) { return static_cast<Side>((static_cast<int>(s) + 2) % 4); }

// Outward unit normal of a side in xy.
Eigen::Vector2d outward(Side s) {
  switch (s) {
    case Side::South: return {0, -1};
    case Side::East: return {1, 0};
    case Side::North: return {0, 1};
    case Side::West: return {-1, 0};
  }
  return {0, 0};
}

bool alongX(Side s) { return s == Side::South || s == Side::North; }

struct Rect {
  Eigen::Vector2d min, max;
  bool intersects(const Rect& o, double gap = 0.0) const {
    return min.x() < o.max.x() + gap && o.min.x() < max.x() + gap && min.y() < o.max.y() + gap &&
           o.min.y() < max.y() + gap;
  }
};

// Point on the interior face line of side s of space sp.
double faceLine(const SpaceSpec& sp, Side s) {
  switch (s) {
    case Side::South: return sp.min.y();
    case Side::East: return sp.max.x();
    case Side::North: return sp.max.y();
    case Side::West: return sp.min.x();
  }
  return 0;
}

WallFace makeFace(const SpaceSpec& sp, Side s) {
  WallFace f;
  f.side = s;
  const Eigen::Vector2d n2 = Eigen::Vector2d::Zero() - outward(s);  // no -0 in files
  f.plane_world.n = Vector3(n2.x(), n2.y(), 0.0);
  const double line = faceLine(sp, s);
  f.plane_world.d = (alongX(s) ? -n2.y() * line : -n2.x() * line) + 0.0;
  return f;
}

// An opening through a wall: the doorway's footprint across the whole wall thickness.
struct Opening {
  bool along_x;
  double line_in, line_out;  // across-axis range (sorted)
  double lo, hi;             // along-axis range
};

void addWallBox(std::vector<Box>& boxes, bool along_x, double a0, double a1, double c0, double c1,
                double z0, double z1) {
  if (a1 - a0 < 1e-4) return;
  Box b;
  b.surface = Surface::Wall;
  b.min = along_x ? Vector3(a0, c0, z0) : Vector3(c0, a0, z0);
  b.max = along_x ? Vector3(a1, c1, z1) : Vector3(c1, a1, z1);
  boxes.push_back(b);
}

// Canonical room frame: origin at the centre, rotated by quarter turns so that the first door
// is on the canonical south wall.
struct CanonicalFrame {
  Eigen::Vector2d centre;
  int quarter_turns = 0;  // canonical -> world rotation, counter-clockwise
  Eigen::Vector2d half;   // canonical half extents

  Eigen::Vector2d toWorld(const Eigen::Vector2d& p) const {
    Eigen::Vector2d q = p;
    for (int i = 0; i < quarter_turns; ++i) q = Eigen::Vector2d(-q.y(), q.x());
    return centre + q;
  }
  Eigen::Vector2d toCanonical(const Eigen::Vector2d& p_world) const {
    Eigen::Vector2d q = p_world - centre;
    for (int i = 0; i < quarter_turns; ++i) q = Eigen::Vector2d(q.y(), -q.x());
    return q;
  }
  Rect rectToWorld(const Rect& r) const {
    const Eigen::Vector2d a = toWorld(r.min), b = toWorld(r.max);
    return {a.cwiseMin(b), a.cwiseMax(b)};
  }
};

CanonicalFrame canonicalFrame(const Space& space, const std::vector<Door>& doors, std::size_t index) {
  CanonicalFrame f;
  f.centre = space.centre();
  Side first = Side::South;
  for (const auto& d : doors) {
    if (d.space_a == index) { first = d.side_a; break; }
    if (d.space_b == index) { first = opposite(d.side_a); break; }
  }
  // South -> 0, East -> 1 (canonical south (0,-1) turned to (1,0)), North -> 2, West -> 3.
  f.quarter_turns = static_cast<int>(first);
  const Eigen::Vector2d size = space.spec.max - space.spec.min;
  f.half = (f.quarter_turns % 2 == 0) ? 0.5 * size : 0.5 * Eigen::Vector2d(size.y(), size.x());
  return f;
}

void addClutter(Building& b, std::size_t index, const RoundClutterSpec& round) {
  const Space& space = b.spaces[index];
  const ClutterSpec& spec = space.spec.clutter;
  const bool has_round = space.spec.kind == SpaceKind::Room && (round.cylinders > 0 || round.spheres > 0);
  if (spec.boxes == 0 && spec.pillars == 0 && !has_round) return;
  const CanonicalFrame f = canonicalFrame(space, b.doors, index);
  const std::uint64_t seed = spec.seed_given ? spec.seed : stableHash(space.spec.name, mixSeed(b.spec.seed));
  Rng rng(streamSeed(seed, "clutter", "room"));

  const double band = space.loop_inset - kRobotClearance;  // m of floor next to each wall
  std::vector<Rect> keep_out;  // canonical: the walk from each door to the loop stays free
  for (const auto& d : b.doors) {
    if (d.space_a != index && d.space_b != index) continue;
    const Eigen::Vector2d c = f.toCanonical(d.centre);
    const Eigen::Vector2d into = f.toCanonical(f.centre + (d.space_a == index ? d.into_b : -d.into_b));
    // `into` points out of this room through the door; the keep-out zone extends inwards.
    const Eigen::Vector2d inward = -into;
    const Eigen::Vector2d along(-inward.y(), inward.x());
    const double half_w = 0.5 * d.width + 0.4, depth = space.loop_inset + 0.3;
    const Eigen::Vector2d p0 = c - along * half_w, p1 = c + along * half_w + inward * depth;
    keep_out.push_back({p0.cwiseMin(p1), p0.cwiseMax(p1)});
  }
  std::vector<Rect> placed;
  auto tryPlace = [&](double len, double depth, double offset_from_wall, int wall, double t) -> bool {
    // Wall 0: canonical south, 1: east, 2: north, 3: west; t in [0, 1] along it.
    const double hw = f.half.x(), hh = f.half.y();
    const double wall_len = (wall % 2 == 0) ? 2 * hw : 2 * hh;
    if (len > wall_len - 0.4) return false;
    const double a = -0.5 * wall_len + 0.2 + t * (wall_len - 0.4 - len);
    const double c0 = offset_from_wall, c1 = offset_from_wall + depth;
    Rect r;
    switch (wall) {
      case 0: r = {{a, -hh + c0}, {a + len, -hh + c1}}; break;
      case 2: r = {{a, hh - c1}, {a + len, hh - c0}}; break;
      case 1: r = {{hw - c1, a}, {hw - c0, a + len}}; break;
      default: r = {{-hw + c0, a}, {-hw + c1, a + len}}; break;
    }
    for (const auto& k : keep_out)
      if (r.intersects(k)) return false;
    for (const auto& p : placed)
      if (r.intersects(p, 0.15)) return false;
    placed.push_back(r);
    return true;
  };
  auto emit = [&](Surface surface, double height) {
    const Rect w = f.rectToWorld(placed.back());
    Box box;
    box.surface = surface;
    box.min = Vector3(w.min.x(), w.min.y(), b.floorZ());
    box.max = Vector3(w.max.x(), w.max.y(), b.floorZ() + height);
    b.boxes.push_back(box);
  };
  for (int i = 0; i < spec.boxes; ++i) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const int wall = static_cast<int>(rng.uniform() * 4.0);
      const double len = rng.uniform(0.5, 1.5), depth = rng.uniform(0.3, std::max(0.31, band));
      const double height = rng.uniform(0.45, 1.2), t = rng.uniform();
      if (depth <= band && tryPlace(len, depth, 0.0, wall, t)) {
        emit(Surface::Clutter, height);
        break;
      }
    }
  }
  for (int i = 0; i < spec.pillars; ++i) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      const int wall = static_cast<int>(rng.uniform() * 4.0);
      const double size = rng.uniform(0.25, 0.4), offset = rng.uniform(0.05, 0.3), t = rng.uniform();
      if (offset + size <= band && tryPlace(size, size, offset, wall, t)) {
        emit(Surface::Pillar, b.spec.ceiling_height);
        break;
      }
    }
  }
  if (!has_round) return;
  // Own stream: the boxes and pillars stay where they are without round clutter.
  Rng round_rng(streamSeed(seed, "clutter", "round"));
  for (int i = 0; i < round.cylinders + round.spheres; ++i) {
    const bool cylinder = i < round.cylinders;
    for (int attempt = 0; attempt < 50; ++attempt) {
      const int wall = static_cast<int>(round_rng.uniform() * 4.0);
      const double r = cylinder ? round_rng.uniform(0.15, 0.3) : round_rng.uniform(0.2, 0.35);
      const double height = round_rng.uniform(0.4, 1.2), offset = round_rng.uniform(0.05, 0.3);
      const double t = round_rng.uniform();
      if (offset + 2 * r > band || !tryPlace(2 * r, 2 * r, offset, wall, t)) continue;
      const Rect w = f.rectToWorld(placed.back());
      const Eigen::Vector2d c = 0.5 * (w.min + w.max);
      RoundObject o;
      o.shape = cylinder ? RoundShape::Cylinder : RoundShape::Sphere;
      o.radius = r;
      o.height = cylinder ? height : 2 * r;
      o.centre = Vector3(c.x(), c.y(), b.floorZ() + (cylinder ? 0.0 : r));
      b.round.push_back(o);
      break;
    }
  }
}

// Up to six pieces of a that lie outside cut (slabs below/above cut along each axis in turn).
std::vector<Box> subtractBox(Box a, const Box& cut) {
  std::vector<Box> pieces;
  for (int axis = 0; axis < 3; ++axis) {
    if (cut.min[axis] > a.min[axis]) {
      Box lo = a;
      lo.max[axis] = cut.min[axis];
      pieces.push_back(lo);
      a.min[axis] = cut.min[axis];
    }
    if (cut.max[axis] < a.max[axis]) {
      Box hi = a;
      hi.min[axis] = cut.max[axis];
      pieces.push_back(hi);
      a.max[axis] = cut.max[axis];
    }
  }
  return pieces;
}

// Moves the part of every wall box inside each glass band (the face's extent, one wall
// thickness deep, between the band's heights) from boxes to glass.
void cutGlass(Building& b, const std::vector<GlassSpec>& glass) {
  const double t = b.spec.wall_thickness;
  for (const auto& g : glass) {
    const int index = b.findSpace(g.space);
    if (index < 0) continue;  // checked when parsing
    const SpaceSpec& sp = b.spaces[index].spec;
    const bool ax = alongX(g.side);
    const double line = faceLine(sp, g.side);
    const double dir = ax ? outward(g.side).y() : outward(g.side).x();
    const double c0 = std::min(line, line + dir * t), c1 = std::max(line, line + dir * t);
    const double lo = ax ? sp.min.x() : sp.min.y(), hi = ax ? sp.max.x() : sp.max.y();
    Box region;
    region.min = ax ? Vector3(lo, c0, b.floorZ() + g.z_min) : Vector3(c0, lo, b.floorZ() + g.z_min);
    region.max = ax ? Vector3(hi, c1, b.floorZ() + g.z_max) : Vector3(c1, hi, b.floorZ() + g.z_max);
    std::vector<Box> kept;
    for (const auto& box : b.boxes) {
      const bool overlaps = box.surface == Surface::Wall && (box.min.array() < region.max.array() - kEps).all() &&
                            (region.min.array() < box.max.array() - kEps).all();
      if (!overlaps) {
        kept.push_back(box);
        continue;
      }
      Box pane = box;
      pane.min = box.min.cwiseMax(region.min);
      pane.max = box.max.cwiseMin(region.max);
      b.glass.push_back(pane);
      for (const auto& piece : subtractBox(box, region)) kept.push_back(piece);
    }
    b.boxes = std::move(kept);
  }
}

}  // namespace

bool Space::contains(const Eigen::Vector2d& p, double margin) const {
  return p.x() > spec.min.x() + margin && p.x() < spec.max.x() - margin && p.y() > spec.min.y() + margin &&
         p.y() < spec.max.y() - margin;
}

int Building::spaceAt(const Eigen::Vector2d& p) const {
  for (std::size_t i = 0; i < spaces.size(); ++i)
    if (spaces[i].contains(p)) return static_cast<int>(i);
  return -1;
}

int Building::findSpace(const std::string& name) const {
  for (std::size_t i = 0; i < spaces.size(); ++i)
    if (spaces[i].spec.name == name) return static_cast<int>(i);
  return -1;
}

bool Building::isFree(const Eigen::Vector2d& p, double clearance) const {
  for (const auto* list : {&boxes, &glass}) {
    for (const auto& box : *list) {
      if (box.min.z() > floorZ() + spec.door_height - kEps) continue;  // lintels are overhead
      const double dx = std::max({box.min.x() - p.x(), 0.0, p.x() - box.max.x()});
      const double dy = std::max({box.min.y() - p.y(), 0.0, p.y() - box.max.y()});
      if (dx * dx + dy * dy < clearance * clearance) return false;
    }
  }
  for (const auto& o : round)
    if ((o.centre.head<2>() - p).norm() < clearance + o.radius) return false;
  return true;
}

Building buildBuilding(const Scenario& scenario) {
  Building b;
  b.spec = scenario.building;
  const double t = b.spec.wall_thickness;
  const std::string& src = scenario.source;
  for (const auto& sp : scenario.spaces) {
    Space s;
    s.spec = sp;
    for (int k = 0; k < 4; ++k) s.faces[k] = makeFace(sp, static_cast<Side>(k));
    const double smallest = (sp.max - sp.min).minCoeff();
    s.loop_inset = std::clamp(0.3 * smallest, 0.8, 1.5);
    if (sp.kind == SpaceKind::Corridor) s.loop_inset = 0.5 * smallest;
    b.spaces.push_back(std::move(s));
  }

  // Doors: find the space behind each one; a door declared from both sides is kept once.
  for (std::size_t i = 0; i < b.spaces.size(); ++i) {
    const SpaceSpec& sp = b.spaces[i].spec;
    for (const auto& ds : sp.doors) {
      const std::string what = "door on the " + std::string(sideName(ds.side)) + " wall of '" + sp.name + "'";
      const bool ax = alongX(ds.side);
      const double lo = ax ? sp.min.x() : sp.min.y(), hi = ax ? sp.max.x() : sp.max.y();
      const double c = 0.5 * (lo + hi) + ds.offset;
      if (c - 0.5 * ds.width < lo + kDoorMargin || c + 0.5 * ds.width > hi - kDoorMargin)
        throw ScenarioError(src + ": " + what + " does not fit on that wall");
      const double line = faceLine(sp, ds.side);
      const Eigen::Vector2d centre = ax ? Eigen::Vector2d(c, line) : Eigen::Vector2d(line, c);
      const Eigen::Vector2d out = outward(ds.side);
      const Eigen::Vector2d probe = centre + out * (t + 0.05);
      const int j = b.spaceAt(probe);
      if (j < 0) throw ScenarioError(src + ": " + what + " leads outside the building (no room or corridor behind it)");
      const Eigen::Vector2d along = ax ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
      const Space& other = b.spaces[j];
      if (!other.contains(probe + along * (0.5 * ds.width + kDoorMargin)) ||
          !other.contains(probe - along * (0.5 * ds.width + kDoorMargin)))
        throw ScenarioError(src + ": " + what + " opens only partly into '" + other.spec.name + "'");
      // The same doorway declared from both sides: centres one wall thickness apart.
      bool duplicate = false;
      const std::size_t uj = static_cast<std::size_t>(j);
      for (const auto& d : b.doors) {
        const bool same_pair = (d.space_a == i && d.space_b == uj) || (d.space_b == i && d.space_a == uj);
        if (same_pair && (d.centre - centre).norm() < t + 0.5 * d.width) duplicate = true;
      }
      if (duplicate) continue;
      Door d;
      d.space_a = i;
      d.space_b = static_cast<std::size_t>(j);
      d.side_a = ds.side;
      d.centre = centre;
      d.into_b = out;
      d.width = ds.width;
      b.doors.push_back(d);
    }
  }

  std::vector<Opening> openings;
  for (const auto& d : b.doors) {
    const bool ax = alongX(d.side_a);
    const double line = ax ? d.centre.y() : d.centre.x();
    const double dir = ax ? d.into_b.y() : d.into_b.x();
    const double c = ax ? d.centre.x() : d.centre.y();
    const double l0 = line - 1e-3 * dir, l1 = line + (t + 1e-3) * dir;
    openings.push_back({ax, std::min(l0, l1), std::max(l0, l1), c - 0.5 * d.width, c + 0.5 * d.width});
  }

  const double z0 = b.floorZ(), z1 = b.ceilingZ(), zd = z0 + b.spec.door_height;
  for (auto& s : b.spaces) {
    const SpaceSpec& sp = s.spec;
    for (int k = 0; k < 4; ++k) {
      const Side side = static_cast<Side>(k);
      const bool ax = alongX(side);
      const double line = faceLine(sp, side);
      const double dir = ax ? outward(side).y() : outward(side).x();
      const double c0 = std::min(line, line + dir * t), c1 = std::max(line, line + dir * t);
      const double face_lo = ax ? sp.min.x() : sp.min.y(), face_hi = ax ? sp.max.x() : sp.max.y();
      // Cut the wall (extended over the corners) and the face at every opening through it.
      std::vector<std::pair<double, double>> cuts;
      for (const auto& o : openings)
        if (o.along_x == ax && o.line_in < c1 - kEps && o.line_out > c0 + kEps && o.hi > face_lo - t &&
            o.lo < face_hi + t)
          cuts.push_back({o.lo, o.hi});
      std::sort(cuts.begin(), cuts.end());
      double wall_from = face_lo - t, face_from = face_lo;
      auto facePoint = [&](double a) { return ax ? Eigen::Vector2d(a, line) : Eigen::Vector2d(line, a); };
      for (const auto& [lo, hi] : cuts) {
        addWallBox(b.boxes, ax, wall_from, lo, c0, c1, z0, z1);
        if (lo > face_from + 1e-4) s.faces[k].segments.push_back({facePoint(face_from), facePoint(std::min(lo, face_hi))});
        wall_from = hi;
        face_from = std::max(face_from, hi);
      }
      addWallBox(b.boxes, ax, wall_from, face_hi + t, c0, c1, z0, z1);
      if (face_hi > face_from + 1e-4) s.faces[k].segments.push_back({facePoint(face_from), facePoint(face_hi)});
    }
  }
  for (const auto& o : openings) addWallBox(b.boxes, o.along_x, o.lo, o.hi, o.line_in, o.line_out, zd, z1);

  cutGlass(b, scenario.effects.glass);
  for (std::size_t i = 0; i < b.spaces.size(); ++i) addClutter(b, i, scenario.effects.round_clutter);
  return b;
}

}  // namespace sgraphs::sim
