#include "agent/slam/outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>

#include <nlohmann/json.hpp>

namespace sgraphs::slam {
namespace {

nlohmann::json vec(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

const char* kindName(RoomKind kind) {
  return kind == RoomKind::kFourWall ? "four_wall" : "two_wall";
}

}  // namespace

bool writeTum(const std::string& path, const std::vector<StampedPose>& poses) {
  std::ofstream out(path);
  if (!out) return false;
  out << std::fixed << std::setprecision(6);
  for (const auto& [stamp, T] : poses) {
    const Eigen::Quaterniond q(T.linear());
    const Vector3& t = T.translation();
    out << stamp << ' ' << t.x() << ' ' << t.y() << ' ' << t.z() << ' ' << q.x() << ' ' << q.y()
        << ' ' << q.z() << ' ' << q.w() << '\n';
  }
  return static_cast<bool>(out);
}

std::vector<StampedPose> keyframeTrajectory(const MapSnapshot& map) {
  std::vector<StampedPose> poses;
  for (const Keyframe& k : map.keyframes) poses.emplace_back(k.stamp_s, k.T_map_keyframe);
  return poses;
}

std::vector<StampedPose> odometryTrajectory(const std::vector<OdometrySample>& odometry) {
  std::vector<StampedPose> poses;
  for (const OdometrySample& o : odometry) poses.emplace_back(o.stamp_s, o.T_odom_sensor);
  return poses;
}

bool writeMapJson(const std::string& path, const MapSnapshot& map) {
  nlohmann::json j;
  j["agent"] = map.agent;
  j["frame"] = "map";
  j["floor"] = {{"plane", map.floor.plane}, {"height_m", map.floor.height_m}};
  j["planes"] = nlohmann::json::array();
  for (const PlaneLandmark& p : map.planes) {
    if (!p.active()) continue;  // duplicates folded into another plane
    nlohmann::json jp = {{"id", p.id},
                         {"revision", p.revision},
                         {"source_agent", p.source_agent},
                         {"kind", p.kind == PlaneKind::kVertical ? "vertical" : "horizontal"},
                         {"n", vec(p.plane_map.n)},
                         {"d", p.plane_map.d},
                         {"observations", p.observations}};
    nlohmann::json segments = nlohmann::json::array();
    for (const Segment& s : p.segments_map) segments.push_back({vec(s.a), vec(s.b)});
    jp["segments"] = segments;
    if (p.kind == PlaneKind::kHorizontal) {
      jp["min"] = vec(p.min_map);
      jp["max"] = vec(p.max_map);
    }
    j["planes"].push_back(jp);
  }
  j["rooms"] = nlohmann::json::array();
  for (const Room& r : map.rooms) {
    nlohmann::json planes = nlohmann::json::array();
    for (int id : r.planes)
      if (id >= 0) planes.push_back(id);
    j["rooms"].push_back({{"id", r.id},
                          {"revision", r.revision},
                          {"source_agent", r.source_agent},
                          {"kind", kindName(r.kind)},
                          {"centre", vec(r.centre_map)},
                          {"axis", vec(r.axis_map)},
                          {"width_m", r.width_m},
                          {"length_m", r.length_m},
                          {"planes", planes},
                          {"keyframes", r.keyframes}});
  }
  std::ofstream out(path);
  if (!out) return false;
  out << j.dump(2) << '\n';
  return static_cast<bool>(out);
}

bool writeMapSvg(const std::string& path, const MapSnapshot& map) {
  // Bounds over everything drawn; y is flipped so that the map's +y points up.
  Eigen::Vector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  auto grow = [&](const Vector3& p) {
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
  };
  for (const Keyframe& k : map.keyframes) grow(k.T_map_keyframe.translation());
  for (const PlaneLandmark& p : map.planes)
    if (p.active())
      for (const Segment& s : p.segments_map) grow(s.a), grow(s.b);
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  const double margin = 1.0, scale = 40.0;  // metres, pixels per metre
  lo -= Eigen::Vector2d::Constant(margin);
  hi += Eigen::Vector2d::Constant(margin);
  auto X = [&](const Vector3& p) { return (p.x() - lo.x()) * scale; };
  auto Y = [&](const Vector3& p) { return (hi.y() - p.y()) * scale; };

  std::ofstream out(path);
  if (!out) return false;
  out << std::fixed << std::setprecision(1);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << (hi.x() - lo.x()) * scale
      << "\" height=\"" << (hi.y() - lo.y()) * scale << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (const Room& r : map.rooms) {
    const double w = (r.kind == RoomKind::kFourWall ? r.width_m : r.width_m) * scale;
    const double h = (r.kind == RoomKind::kFourWall ? r.length_m : r.width_m) * scale;
    if (r.kind == RoomKind::kFourWall)
      out << "<rect x=\"" << X(r.centre_map) - 0.5 * w << "\" y=\"" << Y(r.centre_map) - 0.5 * h
          << "\" width=\"" << w << "\" height=\"" << h
          << "\" fill=\"#cfe8ff\" stroke=\"#6fa8dc\"/>\n";
    out << "<circle cx=\"" << X(r.centre_map) << "\" cy=\"" << Y(r.centre_map)
        << "\" r=\"5\" fill=\"" << (r.kind == RoomKind::kFourWall ? "#1f77b4" : "#2ca02c")
        << "\"/>\n<text x=\"" << X(r.centre_map) + 6 << "\" y=\"" << Y(r.centre_map) - 6
        << "\" font-size=\"12\">room " << r.id << "</text>\n";
  }
  for (const PlaneLandmark& p : map.planes)
    if (p.active())
      for (const Segment& s : p.segments_map)
        out << "<line x1=\"" << X(s.a) << "\" y1=\"" << Y(s.a) << "\" x2=\"" << X(s.b)
          << "\" y2=\"" << Y(s.b) << "\" stroke=\"black\" stroke-width=\"3\"/>\n";
  out << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\" points=\"";
  for (const Keyframe& k : map.keyframes)
    out << X(k.T_map_keyframe.translation()) << ',' << Y(k.T_map_keyframe.translation()) << ' ';
  out << "\"/>\n</svg>\n";
  return static_cast<bool>(out);
}

bool writeOutputs(const std::string& out_dir, const MapSnapshot& map,
                  const std::vector<OdometrySample>& odometry) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  const std::filesystem::path dir(out_dir);
  return writeTum((dir / "trajectory.tum").string(), keyframeTrajectory(map)) &&
         writeTum((dir / "odometry.tum").string(), odometryTrajectory(odometry)) &&
         writeMapJson((dir / "map.json").string(), map) &&
         writeMapSvg((dir / "map.svg").string(), map);
}

}  // namespace sgraphs::slam
