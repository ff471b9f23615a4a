// Ground truth of a simulated run, as written to DIR/world.yaml by `sgraphs-sim export` and
// read back by the evaluator. All coordinates are in the world frame, metres and radians.
//
// world.yaml:
//   scenario, seed, floor_z, ceiling_z, wall_thickness
//   rooms:   [{name, kind: room|corridor, centre: [x, y, floor_z], size: [sx, sy],
//              walls: [{side, plane: [nx, ny, nz, d], segments: [[x0, y0, x1, y1], ...]}]}]
//            wall planes are the interior faces, normal pointing into the room (n.x + d = 0);
//            segments are the face's extent in xy without its doorways.
//   walls:   every interior wall face of every room and corridor: {space, side, plane, segments}
//   robots:  [{name, T_world_odom: [x, y, z, qx, qy, qz, qw], rooms_assigned, rooms_visited,
//              duration_s, frames, sensor_height, lidar}]
//
// Trajectories: DIR/<robot>/groundtruth.tum holds the TRUE sensor pose in the robot's own
// odometry frame, T_odom_sensor_true = T_world_odom^-1 * T_world_sensor, so it starts at the
// identity like odometry.tum and needs no alignment offset for ATE; T_world_sensor =
// T_world_odom * T_odom_sensor_true. One line per frame at 10 Hz: `t x y z qx qy qz qw`.
//
// Loaders throw std::runtime_error with the file and key at fault (they run at start-up).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "sim/building.hpp"

namespace sgraphs::sim {

class Simulation;

struct GtWall {
  std::string space;  // owning room or corridor
  std::string side;   // south | east | north | west
  Plane plane_world;  // normal into the space
  std::vector<Segment2> segments;
};

struct GtRoom {
  std::string name;
  std::string kind;                                 // room | corridor
  Vector3 centre = Vector3::Zero();                 // at floor height
  Eigen::Vector2d size = Eigen::Vector2d::Zero();   // m, interior
  std::vector<GtWall> walls;                        // its four interior faces
};

struct GtRobot {
  std::string name;
  Isometry3 T_world_odom = Isometry3::Identity();
  std::vector<std::string> rooms_assigned;
  std::vector<std::string> rooms_visited;
  double duration_s = 0.0;
  std::size_t frames = 0;
  double sensor_height = 0.0;
  std::string lidar;
};

struct GroundTruth {
  std::string scenario;
  std::uint64_t seed = 0;
  double floor_z = 0.0, ceiling_z = 0.0, wall_thickness = 0.0;
  std::vector<GtRoom> rooms;   // rooms and corridors
  std::vector<GtWall> walls;
  std::vector<GtRobot> robots;

  const GtRoom* findRoom(const std::string& name) const;
  const GtRobot* findRobot(const std::string& name) const;
};

struct TumPose {
  double stamp_s = 0.0;
  Isometry3 pose = Isometry3::Identity();
};

GroundTruth groundTruthOf(const Simulation& sim);
// Returns false (and the reason in *error) if the file cannot be written.
bool writeWorldYaml(const GroundTruth& gt, const std::string& path, std::string* error = nullptr);
GroundTruth loadWorldYaml(const std::string& path);

// TUM trajectories `t x y z qx qy qz qw`, written with %.9f. readTum skips '#' lines.
bool writeTum(const std::vector<TumPose>& poses, const std::string& path, std::string* error = nullptr);
std::vector<TumPose> readTum(const std::string& path);

// T_odom_sensor_true per frame (what groundtruth.tum holds) and the odometry per frame.
std::vector<TumPose> groundTruthTrajectory(const Simulation& sim, const std::string& robot);
std::vector<TumPose> odometryTrajectory(const Simulation& sim, const std::string& robot);

}  // namespace sgraphs::sim
