#include "tools/monitor/fleet_json.hpp"

#include <cmath>

namespace sgraphs::monitor {

namespace {

using Json = nlohmann::json;

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

double yawDeg(const Eigen::Isometry3d& T) {
  return std::atan2(T.rotation()(1, 0), T.rotation()(0, 0)) * 180.0 / M_PI;
}

}  // namespace

Json sceneJson(const viz::Scene& scene) {
  Json rooms = Json::array(), walls = Json::array(), trajectories = Json::array(), transforms = Json::array();
  for (const auto& r : scene.rooms) {
    rooms.push_back({{"agent", r.agent}, {"id", r.id}, {"kind", r.kind}, {"centre", vec(r.centre)},
                     {"size_x_m", r.size_x_m}, {"size_y_m", r.size_y_m}, {"yaw_rad", r.yaw_rad},
                     {"colour", viz::agentColourHex(r.agent)}});
  }
  for (const auto& w : scene.walls) {
    walls.push_back({{"agent", w.agent}, {"id", w.id}, {"a", vec(w.a)}, {"b", vec(w.b)},
                     {"z_min_m", w.z_min_m}, {"z_max_m", w.z_max_m},
                     {"colour", viz::agentColourHex(w.agent)}});
  }
  for (const auto& t : scene.trajectories) {
    Json points = Json::array();
    for (const auto& [stamp_s, T_frame_base] : t.poses) points.push_back(vec(T_frame_base.translation()));
    trajectories.push_back({{"agent", t.agent}, {"colour", viz::agentColourHex(t.agent)}, {"points", points}});
  }
  for (const auto& t : scene.transforms) {
    const Eigen::Quaterniond q(t.T_parent_child.rotation());
    transforms.push_back({{"parent", t.parent}, {"child", t.child},
                          {"translation", vec(t.T_parent_child.translation())},
                          {"rotation_xyzw", Json::array({q.x(), q.y(), q.z(), q.w()})}});
  }
  return {{"frame", scene.frame}, {"stamp_s", scene.stamp_s}, {"rooms", rooms}, {"walls", walls},
          {"trajectories", trajectories}, {"transforms", transforms}};
}

Json fleetJson(const FleetModel& model, const std::string& reference, double now_s) {
  Json agents = Json::array();
  for (const auto& [name, view] : model.agents()) {
    Json alignments = Json::array();
    for (const auto& [peer, a] : view.alignments) {
      const Eigen::Vector3d t = a.T_self_peer.translation();
      alignments.push_back({{"peer", peer}, {"revision", a.revision}, {"score", a.score},
                            {"rooms", a.rooms}, {"withdrawn", a.withdrawn},
                            {"T_self_peer", {{"x", t.x()}, {"y", t.y()}, {"z", t.z()},
                                             {"yaw_deg", yawDeg(a.T_self_peer)}}}});
    }
    Json topics = Json::object();
    for (const auto& [topic, meter] : view.traffic) {
      topics[topic] = {{"samples_per_s", meter.samplesPerS(now_s)}, {"bytes_per_s", meter.bytesPerS(now_s)},
                       {"samples", meter.samples()}, {"bytes", meter.bytes()}};
    }
    const auto& s = view.status;
    agents.push_back({{"name", name}, {"colour", viz::agentColourHex(name)},
                      {"alive", model.alive(name, now_s)}, {"state", view.has_status ? s.state : ""},
                      {"incarnation", s.incarnation}, {"age_s", now_s - view.last_seen_s},
                      {"keyframes", s.keyframes}, {"rooms", s.rooms}, {"planes", s.planes},
                      {"peers", s.peers}, {"samples_rejected", s.samples_rejected},
                      {"rooms_seen", view.rooms.size()}, {"planes_seen", view.planes.size()},
                      {"trajectory_poses", view.trajectory.size()},
                      {"linked", model.linkedPeers(name)}, {"alignments", alignments},
                      {"topics", topics}});
  }
  Json chains = Json::array();
  if (!reference.empty()) {
    for (const Chain& c : model.reachable(reference)) {
      if (c.path.size() < 2) continue;
      chains.push_back({{"from", reference}, {"to", c.path.back()},
                        {"via", std::vector<std::string>(c.path.begin() + 1, c.path.end() - 1)}});
    }
  }
  return {{"reference", reference}, {"alive", model.aliveCount(now_s)}, {"agents", agents},
          {"chains", chains}, {"rejected", model.rejected()}};
}

}  // namespace sgraphs::monitor
