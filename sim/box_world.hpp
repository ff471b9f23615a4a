// Ray casting against axis-aligned boxes between two horizontal planes (floor and ceiling).
// Acceleration: a uniform 2-D grid over xy; each cell lists the boxes overlapping it, stored
// flat (CSR). A ray walks the cells it crosses (Amanatides & Woo, 1987) and stops as soon as
// the nearest hit lies before the exit of the current cell.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/building.hpp"
#include "sim/world.hpp"

namespace sgraphs::sim {

class BoxWorld final : public World {
 public:
  // cell_size in m; 0.5-1 m measured fastest on construction_site (bench/sim BM_ScanVlp16CellSize).
  BoxWorld(std::vector<Box> boxes, double floor_z, double ceiling_z, double cell_size = 1.0);
  explicit BoxWorld(const Building& building, double cell_size = 1.0)
      : BoxWorld(building.boxes, building.floorZ(), building.ceilingZ(), cell_size) {}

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
};

float surfaceIntensity(Surface surface);

}  // namespace sgraphs::sim
