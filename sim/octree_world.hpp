// A World from an OctoMap occupancy octree (.bt), e.g. the real floor in
// shared/data/building_fr079: rays stop at the first occupied voxel's surface. Unknown space
// counts as free (real maps have holes where the scanner never looked). Separate target
// (sgraphs_sim_octree) so that the core simulator does not depend on OctoMap.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/world.hpp"

namespace octomap {
class OcTree;
}

namespace sgraphs::sim {

class OctreeWorld final : public World {
 public:
  // Throws std::runtime_error if the file cannot be read as a binary octree.
  explicit OctreeWorld(const std::string& bt_file);
  ~OctreeWorld() override;

  std::optional<RayHit> raycast(const Vector3& origin_world, const Vector3& direction_world,
                                double max_range) const override;

  double resolution() const;               // m, voxel edge
  Eigen::AlignedBox3d bounds() const;      // of the known (free or occupied) space
  bool isOccupied(const Vector3& p) const;
  bool isKnownFree(const Vector3& p) const;
  // Centres (xy) of the resolution-sized columns holding an occupied voxel between z0 and z1:
  // a floor plan for drawing.
  std::vector<Eigen::Vector2d> occupiedFootprint(double z0, double z1) const;

 private:
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace sgraphs::sim
