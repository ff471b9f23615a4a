#include "sim/eval/fleet_report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "sim/eval/report.hpp"

namespace sgraphs::eval {
namespace {

using Json = nlohmann::json;

// A JSON file, or `fallback` when it is missing or malformed (an agent that never wrote it).
Json loadJson(const std::filesystem::path& file, Json fallback) {
  std::ifstream in(file);
  if (!in) return fallback;
  Json j = Json::parse(in, nullptr, false);
  return j.is_discarded() ? fallback : j;
}

double degrees(double radians) { return radians * 180.0 / M_PI; }

Json errorObject(const std::map<std::string, double>& values) {
  Json j = Json::object();
  for (const auto& [peer, v] : values) j[peer] = v;
  return j;
}

}  // namespace

PoseError poseError(const Isometry3& T_true, const Isometry3& T_estimate) {
  const Isometry3 d = T_true.inverse() * T_estimate;
  return {d.translation().norm(), degrees(rotationAngle(d.linear()))};
}

PoseError alignmentError(const Isometry3& T_world_self, const Isometry3& T_world_peer,
                         const Isometry3& T_self_peer) {
  return poseError(T_world_self.inverse() * T_world_peer, T_self_peer);
}

PoseError mutualConsistency(const Isometry3& T_a_b, const Isometry3& T_b_a) {
  return poseError(T_a_b.inverse(), T_b_a);
}

Isometry3 poseFromJson(const Json& p) {
  const Eigen::Quaterniond q(p.at("qw").get<double>(), p.at("qx").get<double>(),
                             p.at("qy").get<double>(), p.at("qz").get<double>());
  Isometry3 T = Isometry3::Identity();
  T.linear() = q.normalized().toRotationMatrix();
  T.translation() = Vector3(p.at("x").get<double>(), p.at("y").get<double>(), p.at("z").get<double>());
  return T;
}

std::map<std::string, PeerAlignment> loadAlignments(const std::filesystem::path& file,
                                                    const std::string& self) {
  std::map<std::string, PeerAlignment> out;
  const Json j = loadJson(file, Json::object());
  if (!j.is_object()) return out;
  for (const auto& [peer, a] : j.items()) {
    try {
      PeerAlignment alignment;
      alignment.T_self_peer = poseFromJson(a.at("T_self_peer"));
      alignment.time_found_s = a.at("time_found_s").get<double>();
      alignment.via = a.contains("via") ? a["via"].get<std::vector<std::string>>()
                                        : std::vector<std::string>{self, peer};
      out[peer] = alignment;
    } catch (const Json::exception&) {
      continue;  // an entry without a pose is no alignment
    }
  }
  return out;
}

std::vector<TimelineRoom> loadRoomsTimeline(const std::filesystem::path& file) {
  std::vector<TimelineRoom> out;
  const Json j = loadJson(file, Json::array());
  if (!j.is_array()) return out;
  for (const auto& e : j) {
    try {
      const auto& c = e.at("centre_map");
      out.push_back({e.at("time_s").get<double>(),
                     Vector3(c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>())});
    } catch (const Json::exception&) {
      continue;
    }
  }
  return out;
}

std::optional<double> timeToCompleteMap(const std::vector<TimelineRoom>& timeline,
                                        const std::vector<sim::GtRoom>& rooms,
                                        const Isometry3& T_world_map) {
  if (rooms.empty()) return std::nullopt;
  double complete = 0.0;
  for (const sim::GtRoom& room : rooms) {
    std::optional<double> first;
    for (const TimelineRoom& entry : timeline) {
      const Vector3 c = T_world_map * entry.centre_map;
      if (std::abs(c.x() - room.centre.x()) <= 0.5 * room.size.x() &&
          std::abs(c.y() - room.centre.y()) <= 0.5 * room.size.y())
        first = std::min(first.value_or(entry.time_s), entry.time_s);
    }
    if (!first) return std::nullopt;
    complete = std::max(complete, *first);
  }
  return complete;
}

Json fleetReport(const sim::GroundTruth& gt, const std::filesystem::path& world_dir,
                 const std::filesystem::path& run, std::vector<std::string>& warnings) {
  Json report{{"scenario", gt.scenario}, {"seed", gt.seed}, {"agents", Json::object()}};
  std::map<std::string, std::map<std::string, PeerAlignment>> alignments;
  for (const sim::GtRobot& robot : gt.robots)
    alignments[robot.name] = loadAlignments(run / robot.name / "alignments.json", robot.name);
  const Json baselines = loadJson(run / "baselines.json", Json::object());

  for (const sim::GtRobot& robot : gt.robots) {
    const std::filesystem::path dir = run / robot.name;
    Json entry = Json::object();
    AgentEvaluation evaluation;
    std::string error;
    if (evaluateAgent(gt, robot.name, (world_dir / robot.name / "groundtruth.tum").string(),
                      dir.string(), evaluation, error))
      entry = agentReport(evaluation);
    else
      warnings.push_back(robot.name + ": " + error);

    std::map<std::string, double> error_m, error_deg, consistency_m, consistency_deg;
    Json via = Json::object();
    std::optional<double> aligned_at;
    for (const auto& [peer, a] : alignments[robot.name]) {
      via[peer] = a.via;
      const sim::GtRobot* other = gt.findRobot(peer);
      if (!other) continue;
      const PoseError e = alignmentError(robot.T_world_odom, other->T_world_odom, a.T_self_peer);
      error_m[peer] = e.translation_m;
      error_deg[peer] = e.rotation_deg;
      aligned_at = std::min(aligned_at.value_or(a.time_found_s), a.time_found_s);
      const auto theirs = alignments[peer].find(robot.name);
      if (theirs == alignments[peer].end()) continue;
      const PoseError c = mutualConsistency(a.T_self_peer, theirs->second.T_self_peer);
      consistency_m[peer] = c.translation_m;
      consistency_deg[peer] = c.rotation_deg;
    }
    entry["alignment_error_m"] = errorObject(error_m);
    entry["alignment_error_deg"] = errorObject(error_deg);
    entry["alignment_via"] = via;
    entry["alignment_consistency_m"] = errorObject(consistency_m);
    entry["alignment_consistency_deg"] = errorObject(consistency_deg);
    entry["time_to_align_s"] = aligned_at ? Json(*aligned_at) : Json(nullptr);
    const auto complete = timeToCompleteMap(loadRoomsTimeline(dir / "rooms_timeline.json"),
                                            gt.rooms, robot.T_world_odom);
    entry["time_to_complete_map_s"] = complete ? Json(*complete) : Json(nullptr);
    const Json stats = loadJson(dir / "stats.json", Json::object());
    entry["bytes_sent"] = stats.value("bytes_sent", 0);
    entry["bytes_received"] = stats.value("bytes_received", 0);
    entry["rejected_samples"] = stats.value("rejected_total", 0);
    if (baselines.contains("agents") && baselines["agents"].contains(robot.name)) {
      const Json& b = baselines["agents"][robot.name];
      for (const char* key : {"baseline_raw_clouds_bytes", "baseline_keyframe_descriptors_bytes"})
        if (b.contains(key)) entry[key] = b[key];
    }
    report["agents"][robot.name] = entry;
  }
  return report;
}

}  // namespace sgraphs::eval
