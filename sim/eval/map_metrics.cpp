#include "sim/eval/map_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

namespace sgraphs::eval {
namespace {

Vector3 vec3(const nlohmann::json& j) {
  return Vector3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

bool ownBy(const std::string& source, const std::string& agent) {
  return source.empty() || source == agent;
}

}  // namespace

bool loadMapJson(const std::string& path, AgentMap& map, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot read " + path;
    return false;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    map.agent = j.value("agent", "");
    for (const auto& jr : j.at("rooms")) {
      MapRoom r;
      r.id = jr.at("id").get<int>();
      r.source_agent = jr.value("source_agent", "");
      r.kind = jr.value("kind", "four_wall");
      r.centre_map = vec3(jr.at("centre"));
      if (jr.contains("axis")) r.axis_map = vec3(jr.at("axis"));
      map.rooms.push_back(r);
    }
    for (const auto& jp : j.at("planes")) {
      MapPlane p;
      p.id = jp.at("id").get<int>();
      p.source_agent = jp.value("source_agent", "");
      p.vertical = jp.value("kind", "vertical") == "vertical";
      p.plane_map = Plane{vec3(jp.at("n")).normalized(), jp.at("d").get<double>()};
      if (jp.contains("segments"))
        for (const auto& s : jp.at("segments")) p.segments_map.emplace_back(vec3(s.at(0)), vec3(s.at(1)));
      map.planes.push_back(p);
    }
  } catch (const std::exception& e) {
    error = path + ": " + e.what();
    return false;
  }
  return true;
}

RoomMetrics evaluateRooms(const sim::GroundTruth& gt, const sim::GtRobot& robot,
                          const AgentMap& map) {
  RoomMetrics m;
  m.rooms_gt = static_cast<int>(gt.rooms.size());
  m.rooms_visited = static_cast<int>(robot.rooms_visited.size());
  auto inside = [](const sim::GtRoom& room, const Vector3& p) {
    return std::abs(p.x() - room.centre.x()) <= 0.5 * room.size.x() &&
           std::abs(p.y() - room.centre.y()) <= 0.5 * room.size.y();
  };
  auto centreError = [](const sim::GtRoom& room, const Vector3& p) {
    Eigen::Vector2d e = (p - room.centre).head<2>();
    if (room.kind == "corridor") {  // only across the corridor's long axis
      if (room.size.x() >= room.size.y()) e.x() = 0.0;
      else e.y() = 0.0;
    }
    return e.norm();
  };
  std::vector<char> gt_in_map(gt.rooms.size(), 0), gt_taken(gt.rooms.size(), 0);
  std::vector<double> closest(gt.rooms.size(), std::numeric_limits<double>::infinity());
  std::vector<std::pair<double, std::pair<int, size_t>>> candidates;  // (error, (room, gt))
  for (size_t r = 0; r < map.rooms.size(); ++r) {
    const MapRoom& room = map.rooms[r];
    const Vector3 centre_world = robot.T_world_odom * room.centre_map;
    const bool own = ownBy(room.source_agent, robot.name);
    if (own) ++m.own_detections;
    else ++m.rooms_imported;
    for (size_t g = 0; g < gt.rooms.size(); ++g) {
      if (!inside(gt.rooms[g], centre_world)) continue;
      gt_in_map[g] = 1;
      closest[g] = std::min(closest[g], centreError(gt.rooms[g], centre_world));
      const bool visited = std::find(robot.rooms_visited.begin(), robot.rooms_visited.end(),
                                     gt.rooms[g].name) != robot.rooms_visited.end();
      // Own detections may match any true room (a corridor walked along is not a phantom even
      // if the scenario does not list it as visited); recall counts the visited ones.
      if (own) {
        const double error = centreError(gt.rooms[g], centre_world);
        candidates.push_back({visited ? error : error + 1e3, {static_cast<int>(r), g}});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<char> room_taken(map.rooms.size(), 0);
  for (const auto& [error, pair] : candidates) {
    const auto [r, g] = pair;
    if (room_taken[r] || gt_taken[g]) continue;
    room_taken[r] = gt_taken[g] = 1;
    const double e = error >= 1e3 ? error - 1e3 : error;
    m.matches.push_back({map.rooms[r].id, gt.rooms[g].name, e});
    m.room_centre_error_m += e;
    m.room_centre_error_max_m = std::max(m.room_centre_error_max_m, e);
    if (error < 1e3) ++m.own_matched_visited;
  }
  m.own_matched = static_cast<int>(m.matches.size());
  m.rooms_in_map = static_cast<int>(std::count(gt_in_map.begin(), gt_in_map.end(), 1));
  for (size_t g = 0; g < gt.rooms.size(); ++g) {
    if (gt_in_map[g]) m.rooms_in_map_centre_error_max_m = std::max(m.rooms_in_map_centre_error_max_m, closest[g]);
  }
  if (!m.matches.empty()) m.room_centre_error_m /= static_cast<double>(m.matches.size());
  m.rooms_precision = m.own_detections > 0 ? double(m.own_matched) / m.own_detections : 0.0;
  m.rooms_recall = m.rooms_visited > 0 ? double(m.own_matched_visited) / m.rooms_visited : 0.0;
  return m;
}

WallMetrics evaluateWalls(const sim::GroundTruth& gt, const sim::GtRobot& robot,
                          const AgentMap& map) {
  WallMetrics m;
  double angle_sum = 0.0, offset_sum = 0.0;
  for (const MapPlane& p : map.planes) {
    if (!p.vertical || !ownBy(p.source_agent, robot.name) || p.segments_map.empty()) continue;
    ++m.planes;
    const Plane plane_world = transformPlane(robot.T_world_odom, p.plane_map);
    double best_angle = 0.0, best_offset = std::numeric_limits<double>::infinity();
    for (const sim::GtWall& w : gt.walls) {
      const double angle =
          std::acos(std::clamp(w.plane_world.n.dot(plane_world.n), -1.0, 1.0)) * 180.0 / M_PI;
      if (angle > 10.0) continue;
      // Offset of our segment midpoints from the true face, and they must lie on its extent.
      double offset = 0.0, outside = 0.0;
      for (const auto& [a, b] : p.segments_map) {
        const Vector3 mid = robot.T_world_odom * (0.5 * (a + b));
        offset = std::max(offset, std::abs(w.plane_world.signedDistance(mid)));
        double nearest = std::numeric_limits<double>::infinity();
        for (const sim::Segment2& s : w.segments) {
          const Eigen::Vector2d d = s.to - s.from;
          const double t = std::clamp((mid.head<2>() - s.from).dot(d) / d.squaredNorm(), 0.0, 1.0);
          nearest = std::min(nearest, (s.from + t * d - mid.head<2>()).norm());
        }
        outside = std::max(outside, nearest);
      }
      if (outside > 0.5) continue;
      if (offset < best_offset) best_offset = offset, best_angle = angle;
    }
    if (best_offset > 0.3) continue;
    ++m.matched;
    angle_sum += best_angle;
    offset_sum += best_offset;
    m.max_offset_error_m = std::max(m.max_offset_error_m, best_offset);
  }
  if (m.matched > 0) {
    m.mean_angle_error_deg = angle_sum / m.matched;
    m.mean_offset_error_m = offset_sum / m.matched;
  }
  return m;
}

}  // namespace sgraphs::eval
