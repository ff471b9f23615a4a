// The building built from a scenario: axis-aligned boxes (wall pieces with doorway gaps and
// lintels, clutter, pillars) between a floor and a ceiling plane, plus what the ground truth
// and the path planner need: each space's interior wall faces (planes with their extent) and
// the doors that connect spaces.
//
// Walls are built outside each space's interior, one wall thickness deep; two spaces exactly
// one thickness apart share a wall, and a door of either cuts through it. Clutter is generated
// in a canonical room frame that has the room's first door on its south wall, so rooms with the
// same size, doors and clutter seed are identical up to a rotation (symmetric_corridor).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "sim/scenario.hpp"

namespace sgraphs::sim {

enum class Surface : std::uint8_t { Wall, Floor, Ceiling, Clutter, Pillar };

struct Box {
  Vector3 min = Vector3::Zero();  // m, world
  Vector3 max = Vector3::Zero();
  Surface surface = Surface::Wall;
};

// Clutter that is not a box: a vertical cylinder standing on the floor, or a sphere.
enum class RoundShape : std::uint8_t { Cylinder, Sphere };
struct RoundObject {
  RoundShape shape = RoundShape::Cylinder;
  Vector3 centre = Vector3::Zero();  // m, world: cylinder: centre of its base; sphere: centre
  double radius = 0.2;               // m
  double height = 0.8;               // m, cylinder only
};

struct Segment2 {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // m, world xy
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
};

// The interior face of one side of a space; the normal points into the space.
struct WallFace {
  Side side = Side::South;
  Plane plane_world;
  std::vector<Segment2> segments;  // the face minus its doorways
};

struct Door {
  std::size_t space_a = 0, space_b = 0;
  Side side_a = Side::South;                         // wall of a it is in (b: the opposite)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // m, on a's interior face
  Eigen::Vector2d into_b = Eigen::Vector2d::Zero();  // unit xy, from a to b through the wall
  double width = 1.0;                                // m
};

struct Space {
  SpaceSpec spec;
  std::array<WallFace, 4> faces;  // indexed by Side
  double loop_inset = 1.0;        // m: the robot's loop runs this far from the walls
  Eigen::Vector2d centre() const { return 0.5 * (spec.min + spec.max); }
  bool contains(const Eigen::Vector2d& p, double margin = 0.0) const;
};

struct Building {
  BuildingSpec spec;
  std::vector<Space> spaces;
  std::vector<Door> doors;
  std::vector<Box> boxes;          // what the LiDAR sees
  std::vector<RoundObject> round;  // what it sees too (effects.round_clutter)
  std::vector<Box> glass;          // wall pieces it sees through (effects.glass); they still block the robot

  double floorZ() const { return spec.floor_z; }
  double ceilingZ() const { return spec.floor_z + spec.ceiling_height; }
  int spaceAt(const Eigen::Vector2d& p) const;       // index, or -1 outside every space
  int findSpace(const std::string& name) const;      // index, or -1
  // True if no box, glass pane or round object below door height comes within `clearance` of p (m).
  bool isFree(const Eigen::Vector2d& p, double clearance) const;
};

// Throws ScenarioError (door leading outside, door not fitting its wall).
Building buildBuilding(const Scenario& scenario);

}  // namespace sgraphs::sim
