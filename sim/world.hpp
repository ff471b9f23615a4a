// What the LiDAR sees: anything that can answer "where does this ray first hit?". The box world
// of the simulated buildings is one implementation; an occupancy octree of a real building
// (shared/data/building_fr079) would be another.
#pragma once

#include <optional>

#include "common/geometry.hpp"

namespace sgraphs::sim {

struct RayHit {
  double range = 0.0;                // m along the unit direction
  Vector3 normal = Vector3::UnitZ();  // surface normal at the hit, facing the ray origin
  float intensity = 0.0f;            // surface reflectivity in [0, 1]
};

class World {
 public:
  virtual ~World() = default;
  // direction_world must be unit length. Returns the first hit closer than max_range.
  virtual std::optional<RayHit> raycast(const Vector3& origin_world, const Vector3& direction_world,
                                        double max_range) const = 0;
};

}  // namespace sgraphs::sim
