// People walking through the building (effects.people): vertical cylinders that walk straight
// back and forth along a space's long axis at constant speed, turning at the ends. They occlude
// and return points; the robots walk through them (they do not change any path).
#pragma once

#include <cstdint>
#include <vector>

#include "sim/building.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace sgraphs::sim {

struct Walker {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();  // m, world xy: the two ends of the walk
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double speed = 1.2;     // m/s
  double start_m = 0.0;   // m walked (on the from-to-from cycle) at t = 0
  double radius = 0.25;   // m
  double height = 1.8;    // m

  Eigen::Vector2d positionAt(double t) const;  // t: robot time, s
};

// One walker per person, in spec.spaces in turn (default: corridors, then rooms), on a line
// parallel to the space's long axis at a random offset, each starting at a random point of its
// walk. seed: the run seed (people differ from run to run).
std::vector<Walker> placeWalkers(const Building& building, const PeopleSpec& spec, std::uint64_t seed);

// A world plus the walkers where they are at one time.
class PeopleWorld final : public World {
 public:
  PeopleWorld(const World& base, const std::vector<Walker>& walkers, double floor_z);
  void setTime(double t);  // robot time, s
  std::optional<RayHit> raycast(const Vector3& origin_world, const Vector3& direction_world,
                                double max_range) const override;

 private:
  const World& base_;
  const std::vector<Walker>& walkers_;
  std::vector<RoundObject> bodies_;
};

}  // namespace sgraphs::sim
