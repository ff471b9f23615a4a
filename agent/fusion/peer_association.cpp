#include "agent/fusion/peer_association.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "agent/slam/plane_mapper.hpp"

namespace sgraphs::fusion {

namespace {

constexpr double kDeg = M_PI / 180.0;

using slam::PlaneKind;
using slam::PlaneLandmark;
using slam::Room;
using slam::RoomKind;

// Greedy one-to-one matching of scored pairs (lowest score first).
std::vector<std::pair<int, int>> oneToOne(std::vector<std::tuple<double, int, int>> scored) {
  std::sort(scored.begin(), scored.end());
  std::map<int, bool> used_local, used_peer;
  std::vector<std::pair<int, int>> out;
  for (const auto& [score, local, peer] : scored) {
    if (used_local[local] || used_peer[peer]) continue;
    used_local[local] = used_peer[peer] = true;
    out.emplace_back(local, peer);
  }
  return out;
}

const PlaneLandmark* findPlane(const std::vector<PlaneLandmark>& planes, int id) {
  for (const auto& p : planes) if (p.id == id) return &p;
  return nullptr;
}

// Whether a peer four-wall room's first wall pair (through R) faces our room's second pair.
// Without the walls' normals, the map axes decide.
bool pairsSwapped(const Matrix3& R, const Room& local, const std::vector<PlaneLandmark>& local_planes,
                  const Room& peer, const std::vector<PlaneLandmark>& peer_planes) {
  const PlaneLandmark* local_first = findPlane(local_planes, local.planes[0]);
  const PlaneLandmark* peer_first = findPlane(peer_planes, peer.planes[0]);
  if (local_first && peer_first) {
    return std::abs(local_first->plane_map.n.dot(R * peer_first->plane_map.n)) < std::cos(M_PI / 4.0);
  }
  return std::abs(R(1, 0)) > std::abs(R(0, 0));
}

}  // namespace

Room transformedRoom(const Isometry3& T_self_peer, const Room& room) {
  Room out = room;
  out.centre_map = T_self_peer * room.centre_map;  // room axes stay the map's
  out.axis_map = T_self_peer.linear() * room.axis_map;
  return out;
}

PlaneLandmark transformedPlane(const Isometry3& T_self_peer, const PlaneLandmark& plane) {
  PlaneLandmark out = plane;
  out.plane_map = transformPlane(T_self_peer, plane.plane_map);
  for (auto& s : out.segments_map) s = slam::Segment{T_self_peer * s.a, T_self_peer * s.b};
  const Vector3 a = T_self_peer * plane.min_map, b = T_self_peer * plane.max_map;
  out.min_map = a.cwiseMin(b);
  out.max_map = a.cwiseMax(b);
  return out;
}

Vector3 extentCentre(const PlaneLandmark& plane) {
  if (plane.kind == PlaneKind::kVertical && !plane.segments_map.empty()) {
    Vector3 sum = Vector3::Zero();
    for (const auto& s : plane.segments_map) sum += s.a + s.b;
    return sum / (2.0 * plane.segments_map.size());
  }
  return 0.5 * (plane.min_map + plane.max_map);
}

PeerAssociations associatePeer(const Isometry3& T_self_peer, const std::vector<Room>& local_rooms,
                               const std::vector<PlaneLandmark>& local_planes,
                               const PeerMapLayer& peer, const FusionConfig& config) {
  PeerAssociations out;
  std::vector<std::tuple<double, int, int>> rooms;
  for (const auto& raw : peer.rooms) {
    const Room p = transformedRoom(T_self_peer, raw);
    const Vector3& centre = p.centre_map;
    for (const auto& l : local_rooms) {
      if (l.kind != p.kind) continue;
      const double distance = (l.centre_map - centre).head<2>().norm();
      if (distance >= config.room_distance_m) continue;
      if (l.kind == RoomKind::kFourWall) {
        // Each map orders a room's wall pairs by its own x axis: the pairs swap when the
        // peer's first pair faces our second one.
        const bool swapped = pairsSwapped(T_self_peer.linear(), l, local_planes, p, peer.planes);
        const double length = swapped ? p.width_m : p.length_m, width = swapped ? p.length_m : p.width_m;
        if (std::abs(length - l.length_m) > config.room_size_m || std::abs(width - l.width_m) > config.room_size_m)
          continue;
      } else if (std::abs(l.axis_map.dot(p.axis_map)) < std::cos(config.plane_angle_deg * kDeg)) {
        continue;
      }
      rooms.emplace_back(distance, l.id, p.id);
    }
  }
  out.rooms = oneToOne(std::move(rooms));

  std::vector<std::tuple<double, int, int>> planes;
  const double cos_gate = std::cos(config.plane_angle_deg * kDeg);
  for (const auto& raw : peer.planes) {
    if (!raw.active()) continue;
    const PlaneLandmark p = transformedPlane(T_self_peer, raw);
    const Vector3 centre = extentCentre(p);
    for (const auto& l : local_planes) {
      if (!l.active() || l.kind != p.kind || l.plane_map.n.dot(p.plane_map.n) < cos_gate) continue;
      const double distance = std::abs(l.plane_map.signedDistance(centre));
      if (distance >= config.plane_distance_m) continue;
      if (l.kind == PlaneKind::kVertical &&
          slam::wallOverlap(l.plane_map, l.segments_map, p.segments_map, 0.0) < config.plane_overlap_m)
        continue;
      planes.emplace_back(distance, l.id, p.id);
    }
  }
  out.planes = oneToOne(std::move(planes));
  return out;
}

}  // namespace sgraphs::fusion
