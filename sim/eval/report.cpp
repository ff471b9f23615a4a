#include "sim/eval/report.hpp"

#include <filesystem>

namespace sgraphs::eval {

bool evaluateAgent(const sim::GroundTruth& gt, const std::string& robot_name,
                   const std::string& ground_truth_tum, const std::string& run_dir,
                   AgentEvaluation& out, std::string& error) {
  const sim::GtRobot* robot = gt.findRobot(robot_name);
  if (!robot) {
    error = "robot '" + robot_name + "' is not in the world file";
    return false;
  }
  const std::filesystem::path dir(run_dir);
  try {
    const std::vector<sim::TumPose> truth = sim::readTum(ground_truth_tum);
    out.ate = absoluteTrajectoryError(sim::readTum((dir / "trajectory.tum").string()), truth);
    out.odometry_ate = absoluteTrajectoryError(sim::readTum((dir / "odometry.tum").string()), truth);
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  if (!out.ate.ok || !out.odometry_ate.ok) {
    error = "fewer than 3 poses of " + run_dir + " match ground-truth stamps";
    return false;
  }
  AgentMap map;
  if (!loadMapJson((dir / "map.json").string(), map, error)) return false;
  out.rooms = evaluateRooms(gt, *robot, map);
  out.walls = evaluateWalls(gt, *robot, map);
  return true;
}

nlohmann::json agentReport(const AgentEvaluation& e) {
  nlohmann::json matches = nlohmann::json::array();
  for (const RoomMatch& m : e.rooms.matches)
    matches.push_back({{"map_room", m.map_room}, {"gt_room", m.gt_room},
                       {"centre_error_m", m.centre_error_m}});
  return {{"ate_rmse_m", e.ate.rmse_m},
          {"ate_max_m", e.ate.max_m},
          {"odometry_ate_rmse_m", e.odometry_ate.rmse_m},
          {"poses_associated", e.ate.associated},
          {"rooms_gt", e.rooms.rooms_gt},
          {"rooms_visited", e.rooms.rooms_visited},
          {"rooms_in_map", e.rooms.rooms_in_map},
          {"rooms_imported", e.rooms.rooms_imported},
          {"rooms_detected", e.rooms.own_detections},
          {"rooms_precision", e.rooms.rooms_precision},
          {"rooms_recall", e.rooms.rooms_recall},
          {"room_centre_error_m", e.rooms.room_centre_error_m},
          {"room_centre_error_max_m", e.rooms.room_centre_error_max_m},
          {"rooms_in_map_centre_error_max_m", e.rooms.rooms_in_map_centre_error_max_m},
          {"room_matches", matches},
          {"wall_planes", e.walls.planes},
          {"wall_planes_matched", e.walls.matched},
          {"wall_angle_error_deg", e.walls.mean_angle_error_deg},
          {"wall_offset_error_m", e.walls.mean_offset_error_m},
          {"wall_offset_error_max_m", e.walls.max_offset_error_m},
          {"alignment_error_m", nlohmann::json::object()},
          {"alignment_error_deg", nlohmann::json::object()}};
}

}  // namespace sgraphs::eval
