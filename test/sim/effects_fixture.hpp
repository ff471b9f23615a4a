// What the simulator-effect tests share (effects_test.cpp, effects_motion_test.cpp): the
// scenario, a noise-free LiDAR, a plane fit, distances to the building's boxes.
#pragma once


#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/dataset_io.hpp"
#include "sim/export.hpp"
#include "sim/sensor_sources.hpp"
#include "sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace sgraphs::sim::effects_test {

inline constexpr double kDeg = M_PI / 180.0;

inline Scenario constructionSite() { return loadScenario(test::scenarioPath("construction_site")); }

inline LidarModel noiseFree(LidarModel m) {
  m.range_sigma = 0.0;
  m.dropout = 0.0;
  return m;
}

struct PlaneFit {
  Vector3 normal = Vector3::UnitZ();
  Vector3 centroid = Vector3::Zero();
  double rms = 0.0, max_abs = 0.0;
};

inline PlaneFit fitPlane(const std::vector<Vector3>& points) {
  PlaneFit f;
  for (const auto& p : points) f.centroid += p;
  f.centroid /= static_cast<double>(points.size());
  Matrix3 cov = Matrix3::Zero();
  for (const auto& p : points) cov += (p - f.centroid) * (p - f.centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(cov);
  f.normal = eig.eigenvectors().col(0);
  double sum_sq = 0.0;
  for (const auto& p : points) {
    const double r = f.normal.dot(p - f.centroid);
    sum_sq += r * r;
    f.max_abs = std::max(f.max_abs, std::abs(r));
  }
  f.rms = std::sqrt(sum_sq / points.size());
  return f;
}

// Distance from p to the nearest box of `boxes` whose surface is not `except` (m).
inline double distanceToBoxes(const std::vector<Box>& boxes, const Vector3& p, Surface except) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& box : boxes)
    if (box.surface != except) best = std::min(best, test::distanceToBox(box, p));
  return best;
}

// Frames of a robot inside one space.
inline std::vector<std::size_t> framesIn(const Simulation& sim, const RobotRun& run, const std::string& space) {
  const int index = sim.building().findSpace(space);
  std::vector<std::size_t> frames;
  for (std::size_t k = 0; k < run.frames(); ++k)
    if (sim.building().spaceAt(run.T_world_sensor[k].translation().head<2>()) == index) frames.push_back(k);
  return frames;
}

// Points of one scan on the interior face of a space's wall, away from corners and clutter.
inline std::vector<Vector3> wallPoints(const Simulation& sim, const Scan& scan,
                                       const Isometry3& T_world_sensor, const std::string& space,
                                       Side side) {
  const Space& sp = sim.building().spaces[sim.building().findSpace(space)];
  const Plane& plane = sp.faces[static_cast<int>(side)].plane_world;
  std::vector<Vector3> points;
  for (const auto& p_sensor : scan.points_sensor) {
    const Vector3 p = T_world_sensor * p_sensor;
    if (std::abs(plane.signedDistance(p)) > 0.08 || p.z() < 0.1 || p.z() > 2.7) continue;
    if (!sp.contains(p.head<2>() + 0.3 * plane.n.head<2>())) continue;
    if (distanceToBoxes(sim.building().boxes, p, Surface::Wall) < 0.1) continue;  // clutter, pillars
    const Eigen::Vector2d along(-plane.n.y(), plane.n.x());
    const double u = along.dot(p.head<2>());
    const double lo = std::min(along.dot(sp.spec.min), along.dot(sp.spec.max)), hi = std::max(along.dot(sp.spec.min), along.dot(sp.spec.max));
    if (u < lo + 0.4 || u > hi - 0.4) continue;
    points.push_back(p);
  }
  return points;
}

}  // namespace sgraphs::sim::effects_test
