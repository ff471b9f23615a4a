// A synthetic floor with ground truth for the fusion tests: four four-wall rooms and a corridor,
// expressed in any agent's map frame with small independent noise, each agent numbering the
// same walls and rooms differently (so associations can be checked against the truth).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "agent/fusion/peer_store.hpp"
#include "agent/slam/graph_types.hpp"
#include "common/geometry.hpp"
#include "test/slam/synthetic_world.hpp"

namespace sgraphs::fusion::testing {

using slam::testing::boxRoom;
using slam::testing::Wall;
using slam::PlaneKind;
using slam::PlaneLandmark;
using slam::Room;
using slam::RoomKind;

inline constexpr double kDeg = M_PI / 180.0;

struct WorldRoom {
  RoomKind kind;
  std::vector<int> walls;  // indices into the floor's walls
  Vector3 centre;
  Vector3 axis = Vector3::UnitX();  // corridors
};

// World frame, top-down (walls face the inside, as boxRoom lists them):
//   R3 [0,6]x[6.1,10]      R4 [6.1,10]x[6.1,10]
//   corridor y in [4.1, 6], x in [0, 10]
//   R0 [0,5]x[0,4]         R1 [5.1,10]x[0,4]
// R0/R1 share collinear south and north walls; R0's north wall (y = 4, facing -y) and the
// corridor's south wall (y = 4.1, facing +y) are the two faces of one 10 cm wall.
struct Floor {
  std::vector<Wall> walls;
  std::vector<WorldRoom> rooms;
};

inline void addBox(Floor& floor, double x0, double y0, double x1, double y1) {
  const int first = static_cast<int>(floor.walls.size());
  for (const Wall& w : boxRoom(x0, y0, x1, y1)) floor.walls.push_back(w);
  floor.rooms.push_back({RoomKind::kFourWall, {first, first + 1, first + 2, first + 3},
                         Vector3(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0)});
}

inline Floor makeFloor() {
  Floor floor;
  addBox(floor, 0.0, 0.0, 5.0, 4.0);
  addBox(floor, 5.1, 0.0, 10.0, 4.0);
  const int first = static_cast<int>(floor.walls.size());
  floor.walls.push_back({{0.0, 4.1}, {10.0, 4.1}});
  floor.walls.push_back({{10.0, 6.0}, {0.0, 6.0}});
  floor.rooms.push_back({RoomKind::kTwoWall, {first, first + 1}, Vector3(5.0, 5.05, 0.0)});
  addBox(floor, 0.0, 6.1, 6.0, 10.0);
  addBox(floor, 6.1, 6.1, 10.0, 10.0);
  return floor;
}

// Wall 0..3 of room r (S, E, N, W for four-wall rooms).
inline int wallOf(const Floor& floor, int room, int k) { return floor.rooms[room].walls[k]; }

inline constexpr int kR0 = 0, kR1 = 1, kCorridor = 2, kR3 = 3, kR4 = 4;
inline constexpr int kSouth = 0, kNorth = 2;

inline Plane worldPlane(const Wall& w) {
  const Eigen::Vector2d u = (w.b - w.a).normalized();
  Plane p;
  p.n = Vector3(-u.y(), u.x(), 0.0);  // the face to the left of a -> b
  p.d = -p.n.head<2>().dot(w.a);
  return p;
}

// The two agents number their vertices differently; these give each one's id of a world wall
// or room, so that associations are checked against the truth.
inline int localPlaneId(int wall) { return wall; }
inline int peerPlaneId(int wall) { return 100 + 3 * (20 - wall); }
inline int localRoomId(int room) { return room; }
inline int peerRoomId(int room) { return 50 + 2 * (5 - room); }

struct MapOptions {
  std::vector<int> rooms;            // world rooms this map holds (with their walls)
  std::set<int> missing_walls;       // walls of those rooms the map does not hold
  double noise_scale = 1.0;          // noise: 1 cm offsets, 0.05 deg normals, 2 cm centres
  unsigned seed = 1;
};

struct MapLayer {
  std::vector<Room> rooms;
  std::vector<PlaneLandmark> planes;
  PeerMapLayer peer() const { return {rooms, planes}; }
};

// The floor in map frame m (T_m_world), as the front end would hold it: walls with one
// segment at mid height, rooms ordered and sized as the room detector does (x-pair first).
inline MapLayer expressIn(const Floor& floor, const Isometry3& T_m_world, const MapOptions& options,
                   int (*plane_id)(int), int (*room_id)(int)) {
  std::mt19937 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  MapLayer layer;
  std::set<int> added;
  for (const int r : options.rooms) {
    for (const int w : floor.rooms[r].walls) {
      if (options.missing_walls.count(w) || !added.insert(w).second) continue;
      const Wall& wall = floor.walls[w];
      PlaneLandmark p;
      p.id = plane_id(w);
      p.kind = PlaneKind::kVertical;
      Plane plane = worldPlane(wall);
      plane.n = expSO3(Vector3(0.0, 0.0, 0.05 * kDeg * options.noise_scale * normal(rng))) * plane.n;
      plane.d += 0.01 * options.noise_scale * normal(rng);
      p.plane_map = transformPlane(T_m_world, plane);
      const double z = 0.5 * (wall.z0 + wall.z1);
      p.segments_map = {{T_m_world * Vector3(wall.a.x(), wall.a.y(), z), T_m_world * Vector3(wall.b.x(), wall.b.y(), z)}};
      p.min_map = p.segments_map[0].a.cwiseMin(p.segments_map[0].b);
      p.max_map = p.segments_map[0].a.cwiseMax(p.segments_map[0].b);
      p.observations = 10;
      layer.planes.push_back(p);
    }
    const WorldRoom& world = floor.rooms[r];
    Room room;
    room.id = room_id(r);
    room.kind = world.kind;
    Vector3 centre = world.centre;
    centre.head<2>() += 0.02 * options.noise_scale * Eigen::Vector2d(normal(rng), normal(rng));
    room.centre_map = T_m_world * centre;
    auto width = [&](int a, int b) { return std::abs(worldPlane(floor.walls[a]).signedDistance(
                                        Vector3(floor.walls[b].a.x(), floor.walls[b].a.y(), 0.0))); };
    if (world.kind == RoomKind::kTwoWall) {
      room.planes = {plane_id(world.walls[0]), plane_id(world.walls[1]), -1, -1};
      room.axis_map = T_m_world.linear() * world.axis;
      room.width_m = width(world.walls[0], world.walls[1]);
      room.length_m = (floor.walls[world.walls[0]].b - floor.walls[world.walls[0]].a).norm();
    } else {
      // Pairs (S, N) and (E, W); the x-pair is the one whose normals are nearer the map's x.
      const std::array<int, 2> sn{world.walls[0], world.walls[2]}, ew{world.walls[1], world.walls[3]};
      const bool sn_is_x = std::abs((T_m_world.linear() * worldPlane(floor.walls[sn[0]]).n).x()) >=
                           std::abs((T_m_world.linear() * worldPlane(floor.walls[ew[0]]).n).x());
      const auto& x = sn_is_x ? sn : ew;
      const auto& y = sn_is_x ? ew : sn;
      room.planes = {plane_id(x[0]), plane_id(x[1]), plane_id(y[0]), plane_id(y[1])};
      room.width_m = width(x[0], x[1]);
      room.length_m = width(y[0], y[1]);
    }
    layer.rooms.push_back(room);
  }
  return layer;
}

using Pairs = std::vector<std::pair<int, int>>;

inline Pairs sorted(Pairs pairs) {
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

inline Pairs truePlanePairs(const Floor& floor, const MapLayer& local, const MapLayer& peer) {
  Pairs out;
  for (int w = 0; w < static_cast<int>(floor.walls.size()); ++w) {
    const auto has = [](const MapLayer& m, int id) {
      return std::any_of(m.planes.begin(), m.planes.end(), [&](const PlaneLandmark& p) { return p.id == id; });
    };
    if (has(local, localPlaneId(w)) && has(peer, peerPlaneId(w))) out.emplace_back(localPlaneId(w), peerPlaneId(w));
  }
  return sorted(out);
}

inline bool associated(const Pairs& pairs, int local_id) {
  return std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) { return p.first == local_id; });
}

inline Matrix6 diagonalCovariance(double sigma_m, double sigma_deg) {
  Vector6 v;
  v << Vector3::Constant(sigma_m * sigma_m), Vector3::Constant(std::pow(sigma_deg * kDeg, 2));
  return v.asDiagonal();
}

// The floor as one agent holds it in its map frame, its vertices stamped with its name.
inline MapLayer agentLayer(const Floor& floor, const std::string& agent, const Isometry3& T_world_map,
                           const std::vector<int>& rooms, unsigned seed, int (*plane_id)(int), int (*room_id)(int)) {
  MapLayer layer = expressIn(floor, T_world_map.inverse(), {rooms, {}, 1.0, seed}, plane_id, room_id);
  for (auto& r : layer.rooms) r.source_agent = agent;
  for (auto& p : layer.planes) p.source_agent = agent;
  return layer;
}

// Three agents' map frames in the world, far apart and turned.
struct ThreeAgents {
  Isometry3 T_world_alpha = makePose(2.0, -1.0, 0.3, 10.0 * kDeg);
  Isometry3 T_world_bravo = makePose(7.0, 9.0, -0.2, 100.0 * kDeg);
  Isometry3 T_world_charlie = makePose(-3.0, 4.0, 0.1, -60.0 * kDeg);
};

// How many rooms of `rooms` (in the map frame T_world_map^-1) stand at each world room: same
// kind, centres within 0.15 m. The last entry counts rooms that stand at none.
inline std::vector<int> worldRoomCounts(const Floor& floor, const Isometry3& T_world_map,
                                        const std::vector<Room>& rooms) {
  std::vector<int> count(floor.rooms.size() + 1, 0);
  for (const auto& room : rooms) {
    int at = static_cast<int>(floor.rooms.size());
    for (int r = 0; r < static_cast<int>(floor.rooms.size()); ++r) {
      const Vector3 truth = T_world_map.inverse() * floor.rooms[r].centre;
      if (room.kind == floor.rooms[r].kind && (truth - room.centre_map).head<2>().norm() < 0.15) at = r;
    }
    ++count[at];
  }
  return count;
}

}  // namespace sgraphs::fusion::testing
