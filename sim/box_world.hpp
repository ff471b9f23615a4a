// Ray casting against axis-aligned boxes and round objects (vertical cylinders, spheres)
// between two horizontal planes (floor and ceiling).
// Acceleration: a uniform 2-D grid over xy; each cell lists the boxes (and, separately, the
// round objects) overlapping it, stored flat (CSR). A ray walks the cells it crosses
// (Amanatides & Woo, 1987) and stops as soon as the nearest hit lies before the exit of the
// current cell.
// Wall relief (optional): a hit on a vertical wall face is moved along the ray so that the
// point lies delta(u, z) off the face, towards the ray's side (WallReliefSpec); delta is
// evaluated at the face hit, exact to first order in the relief's slope.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/building.hpp"
#include "sim/world.hpp"

namespace sgraphs::sim {

class BoxWorld final : public World {
 public:
  // cell_size in m; 0.5-1 m measured fastest on construction_site (bench/sim BM_ScanVlp16CellSize).
  BoxWorld(std::vector<Box> boxes, double floor_z, double ceiling_z, double cell_size = 1.0,
           std::vector<RoundObject> round = {}, WallReliefSpec relief = {});
  // The building's boxes and round objects (its glass panes are left out: rays pass through).
  explicit BoxWorld(const Building& building, double cell_size = 1.0, WallReliefSpec relief = {})
      : BoxWorld(building.boxes, building.floorZ(), building.ceilingZ(), cell_size, building.round, relief) {}

  std::optional<RayHit> raycast(const Vector3& origin_world, const Vector3& direction_world,
                                double max_range) const override;

  const std::vector<Box>& boxes() const { return boxes_; }

 private:
  std::vector<Box> boxes_;
  double floor_z_, ceiling_z_;
  double cell_;
  Eigen::Vector2d grid_min_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // nx*ny + 1 offsets into cell_boxes_
  std::vector<std::uint32_t> cell_boxes_;
  std::vector<RoundObject> round_;
  std::vector<std::uint32_t> round_start_;  // empty without round objects, else like cell_start_
  std::vector<std::uint32_t> cell_round_;
  WallReliefSpec relief_;
};

// Range along the unit ray (o, d) to the outside of a round object, or a negative value for no
// hit (also when o is inside it); *normal gets the surface normal there.
double raycastRound(const RoundObject& object, const Vector3& o, const Vector3& d, Vector3* normal);

// The relief's offset (m, towards the viewer) of a wall face whose normal is along `axis`
// (0: x, 1: y) at the face coordinate `face`, for a point at `along` (the other horizontal
// coordinate) and height z.
double wallRelief(const WallReliefSpec& relief, int axis, double face, double along, double z);

float surfaceIntensity(Surface surface);

}  // namespace sgraphs::sim
