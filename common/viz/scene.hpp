// What the live views and recordings draw (the monitor's Foxglove server and web page, the
// agent's MCAP recording and ROS 2 markers): rooms, walls, trajectories and the transforms
// between agents' map frames, each item with the agent it comes from. No DDS, no ROS, no JSON:
// each view converts a Scene into its own messages.
//
// Frames are named "<agent>/map" (mapFrame); every position of a Scene is in Scene::frame.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace sgraphs::viz {

// Colour channels in [0, 1].
struct Rgba {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

// The colour every view gives to items from `agent`: the same in every process, whatever
// order agents are seen in (a hash of the name into a palette of well-separated colours).
Rgba agentColour(const std::string& agent);
// "#rrggbb" of agentColour (SVG, HTML).
std::string agentColourHex(const std::string& agent);

// The map frame of one agent, as the views name it.
inline std::string mapFrame(const std::string& agent) { return agent + "/map"; }

struct SceneRoom {
  std::string agent;                            // the agent whose map holds it (its source)
  int id = -1;                                  // the room's id in that agent's map
  int kind = 4;                                 // 4 = four-wall room, 2 = two-wall (corridor)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double size_x_m = 0.0, size_y_m = 0.0;        // extents along the frame's x and y axes
  double yaw_rad = 0.0;                         // rotation of those extents about z
};

// A vertical wall as a segment on the floor with its height range.
struct SceneWall {
  std::string agent;
  int id = -1;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double z_min_m = 0.0, z_max_m = 2.5;
};

struct SceneTrajectory {
  std::string agent;
  std::vector<std::pair<double, Eigen::Isometry3d>> poses;  // robot time (s), T_frame_base
};

// T_parent_child maps points from the child frame into the parent frame.
struct SceneTransform {
  std::string parent, child;
  Eigen::Isometry3d T_parent_child = Eigen::Isometry3d::Identity();
};

struct Scene {
  std::string frame;                            // e.g. mapFrame("a")
  double stamp_s = 0.0;                         // robot time the scene holds at
  std::vector<SceneRoom> rooms;
  std::vector<SceneWall> walls;
  std::vector<SceneTrajectory> trajectories;
  std::vector<SceneTransform> transforms;
};

}  // namespace sgraphs::viz
