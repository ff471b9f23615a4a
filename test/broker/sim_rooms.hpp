// Room keyframes of simulated robots, as an agent's front end would hand them to the broker:
// keyframes gated every 1 m / 15 degrees along the TRUE trajectory (T_odom_sensor_true, in the
// robot's own odometry frame A_i), grouped by the space they were taken in, each space's
// clouds merged into a room keyframe around the robot's own estimate of the centre (ground
// truth plus a few centimetres). Corridors become two-wall rooms.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "broker/types.hpp"
#include "common/descriptor/room_keyframe.hpp"
#include "common/registration/voxel_grid.hpp"
#include "sim/ground_truth.hpp"
#include "sim/simulation.hpp"

namespace sgraphs::test {

struct SimRoom {
  std::string name;  // ground-truth space
  broker::OwnRoom room;
};

struct SimAgent {
  std::string robot;
  Isometry3 T_world_odom = Isometry3::Identity();
  std::vector<SimRoom> rooms;  // in the order the robot first entered them
};

inline SimAgent simulateAgentRooms(const sim::Simulation& sim, const std::string& robot,
                                   std::uint64_t seed, double centre_sigma_m = 0.03,
                                   std::size_t max_keyframes = 0) {
  const sim::RobotRun& run = *sim.robot(robot);
  const sim::Building& building = sim.building();
  SimAgent agent;
  agent.robot = robot;
  agent.T_world_odom = run.T_world_odom;
  const Isometry3 T_odom_world = run.T_world_odom.inverse();

  // Keyframes per space, in order of first visit.
  std::vector<int> order;
  std::vector<std::vector<std::size_t>> frames(building.spaces.size());
  Isometry3 last = Isometry3::Identity();
  bool have_last = false;
  for (std::size_t i = 0; i < run.frames(); ++i) {
    const Isometry3& T_world_sensor = run.T_world_sensor[i];
    const Isometry3 delta = last.inverse() * T_world_sensor;
    if (have_last && delta.translation().norm() < 1.0 &&
        rotationAngle(delta.linear()) < 15.0 * M_PI / 180.0) {
      continue;
    }
    // Inside the space by a margin, so a keyframe in a doorway belongs to neither.
    const Eigen::Vector2d xy = T_world_sensor.translation().head<2>();
    int space = -1;
    for (std::size_t s = 0; s < building.spaces.size(); ++s) {
      if (building.spaces[s].contains(xy, -0.3)) space = static_cast<int>(s);
    }
    if (space < 0) continue;
    last = T_world_sensor;
    have_last = true;
    if (frames[space].empty()) order.push_back(space);
    if (max_keyframes == 0 || frames[space].size() < max_keyframes) frames[space].push_back(i);
  }

  std::mt19937 rng(static_cast<unsigned>(seed * 7919 + robot.size()));
  std::normal_distribution<double> noise(0.0, centre_sigma_m);
  broker::RoomId next_id = 1;
  const std::size_t min_frames = max_keyframes == 0 ? 3 : std::min<std::size_t>(3, max_keyframes);
  for (const int s : order) {
    if (frames[s].size() < min_frames) continue;
    const sim::Space& space = building.spaces[s];
    std::vector<PointCloud> clouds;
    clouds.reserve(frames[s].size());
    std::vector<KeyframeScan> keyframes;
    for (const std::size_t i : frames[s]) {
      clouds.push_back(voxelDownsample(sim.scan(run, i).points_sensor, 0.05));
    }
    for (std::size_t k = 0; k < frames[s].size(); ++k) {
      keyframes.push_back({run.T_odom_sensor_true(frames[s][k]), &clouds[k]});
    }
    const Vector3 centre_world(space.centre().x(), space.centre().y(), building.floorZ());
    broker::OwnRoom own;
    own.room_id = next_id++;
    own.revision = 1;
    own.T_map_room = Isometry3::Identity();
    own.T_map_room.translation() =
        T_odom_world * centre_world + Vector3(noise(rng), noise(rng), 0.0);
    own.points_room = buildRoomKeyframe(keyframes, own.T_map_room, {0.1, std::nullopt});
    own.kind = space.spec.kind == sim::SpaceKind::Corridor ? broker::RoomKind::kTwoWall
                                                            : broker::RoomKind::kFourWall;
    own.size_m = space.spec.max - space.spec.min + Eigen::Vector2d(noise(rng), noise(rng));
    agent.rooms.push_back({space.spec.name, std::move(own)});
  }
  return agent;
}

}  // namespace sgraphs::test
