#include "sim/octree_world.hpp"

#include <octomap/OcTree.h>

#include <cmath>
#include <set>
#include <stdexcept>

namespace sgraphs::sim {

OctreeWorld::OctreeWorld(const std::string& bt_file) : tree_(std::make_unique<octomap::OcTree>(0.1)) {
  if (!tree_->readBinary(bt_file) || tree_->size() == 0)
    throw std::runtime_error(bt_file + ": cannot be read as an OctoMap binary tree (.bt)");
}

OctreeWorld::~OctreeWorld() = default;

double OctreeWorld::resolution() const { return tree_->getResolution(); }

Eigen::AlignedBox3d OctreeWorld::bounds() const {
  double x0, y0, z0, x1, y1, z1;
  tree_->getMetricMin(x0, y0, z0);
  tree_->getMetricMax(x1, y1, z1);
  return {Vector3(x0, y0, z0), Vector3(x1, y1, z1)};
}

bool OctreeWorld::isOccupied(const Vector3& p) const {
  const octomap::OcTreeNode* n = tree_->search(p.x(), p.y(), p.z());
  return n && tree_->isNodeOccupied(n);
}

bool OctreeWorld::isKnownFree(const Vector3& p) const {
  const octomap::OcTreeNode* n = tree_->search(p.x(), p.y(), p.z());
  return n && !tree_->isNodeOccupied(n);
}

std::vector<Eigen::Vector2d> OctreeWorld::occupiedFootprint(double z0, double z1) const {
  const double res = tree_->getResolution();
  std::set<std::pair<long, long>> cells;
  for (auto it = tree_->begin_leafs(); it != tree_->end_leafs(); ++it) {
    if (!tree_->isNodeOccupied(*it) || it.getZ() + 0.5 * it.getSize() < z0 || it.getZ() - 0.5 * it.getSize() > z1) continue;
    const double half = 0.5 * it.getSize();
    for (double x = it.getX() - half + 0.5 * res; x < it.getX() + half; x += res)
      for (double y = it.getY() - half + 0.5 * res; y < it.getY() + half; y += res)
        cells.insert({std::lround(std::floor(x / res)), std::lround(std::floor(y / res))});
  }
  std::vector<Eigen::Vector2d> out;
  out.reserve(cells.size());
  for (const auto& [i, j] : cells) out.emplace_back((i + 0.5) * res, (j + 0.5) * res);
  return out;
}

std::optional<RayHit> OctreeWorld::raycast(const Vector3& o, const Vector3& d, double max_range) const {
  const octomap::point3d origin(o.x(), o.y(), o.z()), dir(d.x(), d.y(), d.z());
  octomap::point3d centre;
  if (!tree_->castRay(origin, dir, centre, /*ignoreUnknownCells=*/true, max_range)) return std::nullopt;
  // castRay gives the voxel's centre; the return is where the ray enters the voxel (slab test).
  const double half = 0.5 * tree_->getResolution();
  double t_enter = 0.0, t_exit = max_range;
  int axis = 0;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) continue;
    const double t0 = (centre(a) - half - o[a]) / d[a], t1 = (centre(a) + half - o[a]) / d[a];
    t_exit = std::min(t_exit, std::max(t0, t1));
    if (std::min(t0, t1) > t_enter) {
      t_enter = std::min(t0, t1);
      axis = a;
    }
  }
  // OctoMap walks keys in float; a ray grazing a voxel corner may be credited to it without
  // crossing it. Then take the point of the ray nearest the voxel centre.
  if (t_enter > t_exit) t_enter = std::max(0.0, d.dot(Vector3(centre.x(), centre.y(), centre.z()) - o));
  if (t_enter > max_range) return std::nullopt;
  RayHit hit;
  hit.range = t_enter;
  hit.normal = Vector3::Zero();
  hit.normal[axis] = d[axis] > 0 ? -1.0 : 1.0;
  hit.intensity = 0.5f;
  return hit;
}

}  // namespace sgraphs::sim
