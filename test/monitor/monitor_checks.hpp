// Pure helpers of the monitor's integration test (test/monitor/monitor_test.cpp): JSON and
// command output, the page's colours and pixels (png_pixels.py), poses from world.yaml, TUM files
// and Foxglove messages, and distances to a drawn path.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace sgraphs::test {

inline nlohmann::json readJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

inline std::string run(const std::string& command) {
  std::string output;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char buffer[4096];
    while (std::fgets(buffer, sizeof(buffer), pipe)) output += buffer;
    pclose(pipe);
  }
  return output;
}

struct Rgb {
  int r = 0, g = 0, b = 0;
};
inline Rgb hexColour(const std::string& hex) {
  return {std::stoi(hex.substr(1, 2), nullptr, 16), std::stoi(hex.substr(3, 2), nullptr, 16),
          std::stoi(hex.substr(5, 2), nullptr, 16)};
}
// A room's fill on the page: the colour halfway to white, rounded half up.
inline Rgb tint(const Rgb& c) { return {(c.r + 256) / 2, (c.g + 256) / 2, (c.b + 256) / 2}; }
inline bool same(const Rgb& a, const Rgb& b) {
  return std::abs(a.r - b.r) <= 3 && std::abs(a.g - b.g) <= 3 && std::abs(a.b - b.b) <= 3;
}
inline std::string text(const Rgb& c) {
  return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b);
}

// The pixels of `png` at `points` (test/monitor/png_pixels.py).
inline std::vector<Rgb> pixels(const std::filesystem::path& png, const std::vector<Eigen::Vector2i>& points) {
  std::string command = std::string("python3 ") + SGRAPHS_SOURCE_DIR + "/test/monitor/png_pixels.py " + png.string();
  for (const auto& p : points) command += " " + std::to_string(p.x()) + "," + std::to_string(p.y());
  std::istringstream out(run(command + " 2>&1"));
  std::string word;
  std::vector<Rgb> colours;
  out >> word;  // "size"
  int w = 0, h = 0;
  out >> w >> h;
  for (std::size_t i = 0; i < points.size(); ++i) {
    int x = 0, y = 0;
    Rgb c;
    if (!(out >> x >> y >> c.r >> c.g >> c.b)) break;
    colours.push_back(c);
  }
  return colours;
}

inline Eigen::Isometry3d isometry(const YAML::Node& v) {  // [x, y, z, qx, qy, qz, qw]
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(v[6].as<double>(), v[3].as<double>(), v[4].as<double>(), v[5].as<double>())
                   .normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(v[0].as<double>(), v[1].as<double>(), v[2].as<double>());
  return T;
}

// The poses of a TUM trajectory file ("t x y z qx qy qz qw" per line).
inline std::vector<Eigen::Isometry3d> tumPoses(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<Eigen::Isometry3d> poses;
  double t, x, y, z, qx, qy, qz, qw;
  while (in >> t >> x >> y >> z >> qx >> qy >> qz >> qw) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    poses.push_back(T);
  }
  return poses;
}

// The positions of a foxglove.PosesInFrame message.
inline std::vector<Eigen::Vector3d> positions(const nlohmann::json& poses_in_frame) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : poses_in_frame.value("poses", nlohmann::json::array()))
    out.emplace_back(p["position"]["x"].get<double>(), p["position"]["y"].get<double>(), p["position"]["z"].get<double>());
  return out;
}

// A foxglove.FrameTransform as T_parent_child.
inline Eigen::Isometry3d frameTransform(const nlohmann::json& t) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const nlohmann::json &p = t["translation"], &q = t["rotation"];
  T.linear() = Eigen::Quaterniond(q["w"].get<double>(), q["x"].get<double>(), q["y"].get<double>(), q["z"].get<double>())
                   .normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p["x"].get<double>(), p["y"].get<double>(), p["z"].get<double>());
  return T;
}

// Distance in the plane from p to the polyline through `points`.
inline double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector3d>& points) {
  double best = 1e9;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d a = points[i].head<2>(), b = points[i + 1 < points.size() ? i + 1 : i].head<2>();
    const double len2 = (b - a).squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

}  // namespace sgraphs::test
