// Robot paths: a route of waypoints through the assigned rooms (via doors, one loop inside
// each assigned room so that all four walls are seen), then timed at walking speed with turns
// in place, sampled at the frame rate.
#pragma once

#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "sim/building.hpp"
#include "sim/scenario.hpp"
#include "sim/world.hpp"

namespace sgraphs::sim {

struct Route {
  std::vector<Eigen::Vector2d> waypoints;   // world xy, the first is the start
  std::vector<std::string> rooms_visited;   // every room (not corridor) walked through, in order
};

constexpr double kRobotRadius = 0.3;  // m: paths keep this far from walls and clutter

// Throws ScenarioError: start outside every space or inside a wall/clutter, an assigned room
// that cannot be reached through doors, a path that would hit a wall or clutter.
Route planRoute(const Building& building, const RobotSpec& robot, const std::string& source);

// A robot with explicit waypoints: straight lines from the start through each waypoint. The
// clearance is checked against the world itself (short horizontal rays around each point of
// the path), so this works in any World, e.g. a real building's octree. Throws ScenarioError.
Route planWaypointRoute(const World& world, const Building& building, const RobotSpec& robot,
                        const std::string& source);

// Ground-truth sensor poses T_world_sensor at t = k / rate_hz, k = 0 .. until the route ends.
std::vector<Isometry3> sampleTrajectory(const Route& route, const RobotSpec& robot, double floor_z,
                                        double rate_hz);

}  // namespace sgraphs::sim
