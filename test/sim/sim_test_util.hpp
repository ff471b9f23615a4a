// Helpers shared by the simulator tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "sim/box_world.hpp"
#include "sim/building.hpp"
#include "sim/scenario.hpp"

namespace sgraphs::sim::test {

// A fresh directory under the system temp dir, removed by the destructor.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag) {
    static std::mt19937_64 gen(std::hash<std::string>{}(tag) ^ static_cast<std::uint64_t>(::getpid()));
    path = std::filesystem::temp_directory_path() / ("sgraphs_sim_" + tag + "_" + std::to_string(gen()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string str() const { return path.string(); }
};

inline std::string readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Reference ray cast: every box and both planes, no acceleration structure.
inline double bruteForceRange(const std::vector<Box>& boxes, double floor_z, double ceiling_z,
                              const Vector3& o, const Vector3& d, double max_range) {
  double best = max_range + 1.0;
  if (d.z() < 0) best = std::min(best, (floor_z - o.z()) / d.z());
  if (d.z() > 0) best = std::min(best, (ceiling_z - o.z()) / d.z());
  for (const auto& b : boxes) {
    double tmin = -std::numeric_limits<double>::infinity(), tmax = std::numeric_limits<double>::infinity();
    bool miss = false;
    for (int a = 0; a < 3; ++a) {
      if (d[a] == 0.0) {
        if (o[a] < b.min[a] || o[a] > b.max[a]) miss = true;
        continue;
      }
      double t0 = (b.min[a] - o[a]) / d[a], t1 = (b.max[a] - o[a]) / d[a];
      if (t0 > t1) std::swap(t0, t1);
      tmin = std::max(tmin, t0);
      tmax = std::min(tmax, t1);
    }
    if (!miss && tmin <= tmax && tmin > 0.0) best = std::min(best, tmin);
  }
  return best;
}

// Distance from p to the surface of one box (m).
inline double distanceToBox(const Box& box, const Vector3& p) {
  const Vector3 below = (box.min - p).cwiseMax(0.0), above = (p - box.max).cwiseMax(0.0);
  const Vector3 outside = below + above;
  if (outside.squaredNorm() > 0) return outside.norm();
  return std::min((p - box.min).minCoeff(), (box.max - p).minCoeff());  // inside: the nearest face
}

// Distance from p to the nearest box surface or the floor/ceiling plane.
inline double distanceToSurfaces(const Building& b, const Vector3& p) {
  double best = std::min(std::abs(p.z() - b.floorZ()), std::abs(p.z() - b.ceilingZ()));
  for (const auto& box : b.boxes) best = std::min(best, distanceToBox(box, p));
  return best;
}

inline std::string scenarioPath(const std::string& name) {
  return std::string(SGRAPHS_SOURCE_DIR) + "/configs/scenarios/" + name + ".yaml";
}

}  // namespace sgraphs::sim::test
