#include "agent/daemon/session.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agent/daemon/wire.hpp"
#include "agent/slam/outputs.hpp"
#include "common/descriptor/room_keyframe.hpp"

namespace sgraphs::agent {

namespace {

std::unique_ptr<sim::SensorSource> makeSource(const InputSection& input) {
  if (input.type == "sim") return sim::makeSimSource(input.scenario, input.seed, input.robot);
  return sim::makeDatasetSource(input.path);
}

broker::BrokerConfig brokerConfig(const AgentConfig& config) {
  broker::BrokerConfig c = config.broker;
  c.self_agent = config.agent.name;
  return c;
}

bool planeChanged(const slam::PlaneLandmark& now, const slam::PlaneLandmark& sent,
                  const PublishSection& tol) {
  const double angle = std::acos(std::clamp(now.plane_map.n.dot(sent.plane_map.n), -1.0, 1.0));
  const auto [lo_now, hi_now] = wire::extentOf(now);
  const auto [lo_sent, hi_sent] = wire::extentOf(sent);
  const double extent = std::max((lo_now - lo_sent).cwiseAbs().maxCoeff(),
                                 (hi_now - hi_sent).cwiseAbs().maxCoeff());
  return angle > tol.angle_deg * M_PI / 180.0 || std::abs(now.plane_map.d - sent.plane_map.d) > tol.distance_m ||
         extent > tol.extent_m;
}

bool roomChanged(const slam::Room& now, const slam::Room& sent, const PublishSection& tol) {
  return (now.centre_map - sent.centre_map).norm() > tol.distance_m || now.planes != sent.planes ||
         now.kind != sent.kind || std::abs(now.width_m - sent.width_m) > tol.extent_m ||
         std::abs(now.length_m - sent.length_m) > tol.extent_m;
}

}  // namespace

Session::Session(const AgentConfig& config, Transport& transport)
    : config_(config),
      transport_(transport),
      source_(makeSource(config.input)),
      sgraph_(std::make_unique<slam::SGraph>(config.slam, config.agent.name)),
      broker_(brokerConfig(config)) {
  pending_ = source_->next();
  spdlog::info("input: {} '{}' robot {} ({:.0f} s of motion)", config.input.type,
               config.input.type == "sim" ? config.input.scenario : config.input.path,
               source_->robot(), source_->duration_s());
}

Session::~Session() = default;

double Session::nextStamp() const {
  return pending_ ? pending_->stamp_s : std::numeric_limits<double>::infinity();
}

void Session::step() {
  if (!pending_) return;
  const sim::SensorFrame frame = *pending_;
  robot_time_s_ = frame.stamp_s;
  if (sgraph_->addOdometry(frame)) {
    // The per-keyframe step (paper §III-A): the S-Graph takes the scan; what changed in it is
    // published (§III-D) and rooms that changed enough get a new descriptor (§III-B).
    sgraph_->addKeyframe(frame, source_->scan(frame));
    updateRoomDescriptors();
    publishMap();
  }
  pending_ = source_->next();
}

void Session::updateRoomDescriptors() {
  const auto& keyframes = sgraph_->keyframes();
  for (const auto& room : sgraph_->rooms()) {
    if (room.source_agent != "" && room.source_agent != config_.agent.name) continue;
    auto& state = descriptors_[room.id];
    // Rebuilt as the room grows: after N more keyframes and at least a quarter more.
    const std::size_t needed = std::max<std::size_t>(state.keyframes + config_.publish.descriptor_keyframes,
                                                     state.keyframes + state.keyframes / 4);
    const bool grown = room.keyframes.size() >= needed;
    const bool moved = (room.centre_map - state.centre_map).norm() > config_.publish.descriptor_shift_m;
    if (state.revision > 0 && !grown && !moved) continue;
    // The room keyframe (§III-B): the union of the room's keyframe clouds in the room frame.
    std::vector<KeyframeScan> scans;
    for (const int k : room.keyframes) {
      if (k < 0 || k >= static_cast<int>(keyframes.size())) continue;
      scans.push_back(KeyframeScan{keyframes[k].T_map_keyframe, keyframes[k].points_keyframe.get()});
    }
    broker::OwnRoom own;
    own.room_id = room.id;
    own.revision = state.revision + 1;
    own.T_map_room = room.T_map_room();
    own.points_room = buildRoomKeyframe(scans, own.T_map_room, {config_.publish.room_keyframe_voxel_m, std::nullopt});
    own.kind = room.kind == slam::RoomKind::kFourWall ? broker::RoomKind::kFourWall
                                                       : broker::RoomKind::kTwoWall;
    own.size_m = Eigen::Vector2d(room.length_m, room.width_m);
    if (!broker_.setOwnRoom(own)) continue;
    state = DescriptorState{own.revision, room.keyframes.size(), room.centre_map};
    if (const auto descriptor = broker_.ownDescriptor(room.id)) {
      transport_.publish(wire::toMsg(*descriptor, robot_time_s_));
      spdlog::info("room {} descriptor revision {} ({} points, {} keyframes)", room.id,
                   own.revision, own.points_room.size(), scans.size());
    }
  }
}

void Session::publishMap() {
  const auto& tol = config_.publish;
  for (const auto& plane : sgraph_->planes()) {
    if (!plane.active() || (!plane.source_agent.empty() && plane.source_agent != config_.agent.name)) continue;
    const auto sent = published_planes_.find(plane.id);
    if (sent != published_planes_.end() && !planeChanged(plane, sent->second, tol)) continue;
    if (transport_.publish(wire::toMsg(plane, config_.agent.name, robot_time_s_))) {
      published_planes_[plane.id] = plane;
    }
  }
  for (const auto& room : sgraph_->rooms()) {
    if (!room.source_agent.empty() && room.source_agent != config_.agent.name) continue;
    const auto sent = published_rooms_.find(room.id);
    if (sent != published_rooms_.end() && !roomChanged(room, sent->second, tol)) continue;
    if (transport_.publish(wire::toMsg(room, config_.agent.name, robot_time_s_))) {
      published_rooms_[room.id] = room;
      room_first_seen_s_.try_emplace(room.id, robot_time_s_);
    }
  }
}

void Session::brokerRound(double now_s) {
  const auto out = broker_.step(now_s);
  for (const auto& request : out.geometry_requests) {
    transport_.publish(wire::toMsg(request, now_s));
    spdlog::info("candidate match: asked {} for the geometry of room {}", request.owner, request.room_id);
  }
  for (const auto& alignment : out.alignments) {
    auto [it, first] = alignments_.try_emplace(alignment.peer, FoundAlignment{alignment, now_s});
    it->second.alignment = alignment;
    transport_.publish(wire::toMsg(alignment));
    const Vector3 t = alignment.T_self_peer.translation();
    spdlog::info("alignment with {} {} (revision {}, {} room matches): t = ({:.2f}, {:.2f}, {:.2f}) m, "
                 "yaw {:.1f} deg", alignment.peer, first ? "found" : "refined", alignment.revision,
                 alignment.rooms.size(), t.x(), t.y(), t.z(), yawOf(alignment.T_self_peer) * 180.0 / M_PI);
  }
  if (!out.alignments.empty() || !alignments_.empty()) importPeerVertices();
  for (const auto& rejected : out.rejected) {
    spdlog::debug("candidate {}:{} ~ {}:{} rejected: {}", config_.agent.name, rejected.self_room,
                  rejected.peer, rejected.peer_room, rejected.reason);
  }
}

void Session::finish() {
  sgraph_->finish();
  updateRoomDescriptors();
  publishMap();
  writeOutputs();
}

void Session::importPeerVertices() {
  imported_planes_.clear();
  for (const auto& [peer, found] : alignments_) {
    const Isometry3& T_self_peer = found.alignment.T_self_peer;
    for (const auto& [id, vertex] : peer_rooms_[peer]) {
      slam::Room room = wire::fromMsg(vertex);
      room.centre_map = T_self_peer * room.centre_map;  // eq. 4 (room axes stay the map's)
      // The same room mapped by both of us stays one room: ours (DESIGN §6 room association).
      int local = -1;
      double best = config_.slam.room_mapper.max_centre_distance_m;
      for (const auto& own : sgraph_->rooms()) {
        const double distance = (own.centre_map - room.centre_map).head<2>().norm();
        if (distance < best) best = distance, local = own.id;
      }
      auto [it, added] = imported_rooms_.try_emplace({peer, id}, Imported{room, local, robot_time_s_});
      it->second.room = room;
      it->second.local_room = local;
      if (added) {
        spdlog::info("imported room {} of {} at ({:.2f}, {:.2f}){}", id, peer, room.centre_map.x(),
                     room.centre_map.y(), local >= 0 ? fmt::format(" = our room {}", local) : "");
      }
    }
    for (const auto& [id, vertex] : peer_planes_[peer]) {
      slam::PlaneLandmark plane = wire::fromMsg(vertex);
      plane.plane_map = transformPlane(T_self_peer, plane.plane_map);  // eq. 5
      const Vector3 a = T_self_peer * plane.min_map, b = T_self_peer * plane.max_map;
      plane.min_map = a.cwiseMin(b);
      plane.max_map = a.cwiseMax(b);
      if (plane.kind == slam::PlaneKind::kVertical) plane.segments_map = {slam::Segment{a, b}};
      imported_planes_.push_back(plane);
    }
  }
}

slam::MapSnapshot Session::mapWithImports() const {
  slam::MapSnapshot map = sgraph_->snapshot();
  for (const auto& [key, imported] : imported_rooms_) {
    if (imported.local_room < 0) map.rooms.push_back(imported.room);
  }
  map.planes.insert(map.planes.end(), imported_planes_.begin(), imported_planes_.end());
  return map;
}

void Session::writeOutputs() const {
  namespace fs = std::filesystem;
  const fs::path dir(config_.output.dir);
  if (!slam::writeOutputs(dir.string(), mapWithImports(), sgraph_->odometry())) {
    spdlog::warn("could not write the map outputs into {}", dir.string());
  }
  // When each room entered this agent's map (robot time): own rooms when first published,
  // a peer's when imported; time_to_complete_map_s follows from it and the ground truth.
  nlohmann::json timeline = nlohmann::json::array();
  for (const auto& room : sgraph_->rooms()) {
    const auto seen = room_first_seen_s_.find(room.id);
    timeline.push_back({{"source_agent", config_.agent.name}, {"room", room.id},
                        {"centre_map", {room.centre_map.x(), room.centre_map.y(), room.centre_map.z()}},
                        {"time_s", seen != room_first_seen_s_.end() ? seen->second : robot_time_s_}});
  }
  for (const auto& [key, imported] : imported_rooms_) {
    const auto& c = imported.room.centre_map;
    timeline.push_back({{"source_agent", key.first}, {"room", key.second},
                        {"centre_map", {c.x(), c.y(), c.z()}}, {"time_s", imported.imported_s},
                        {"same_as_own_room", imported.local_room}});
  }
  std::ofstream(dir / "rooms_timeline.json") << timeline.dump(1) << '\n';
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [peer, found] : alignments_) {
    const auto& a = found.alignment;
    const Eigen::Quaterniond q(a.T_self_peer.linear());
    const Vector3 t = a.T_self_peer.translation();
    nlohmann::json rooms = nlohmann::json::array();
    for (const auto& pair : a.rooms) rooms.push_back({{"self_room", pair.self_room}, {"peer_room", pair.peer_room}});
    out[peer] = {{"T_self_peer", {{"x", t.x()}, {"y", t.y()}, {"z", t.z()},
                                  {"qx", q.x()}, {"qy", q.y()}, {"qz", q.z()}, {"qw", q.w()}}},
                 {"yaw_deg", yawOf(a.T_self_peer) * 180.0 / M_PI},
                 {"score", a.score},
                 {"revision", a.revision},
                 {"rooms", rooms},
                 {"time_found_s", found.first_found_s},
                 {"time_refined_s", a.stamp_s}};
  }
  std::ofstream(dir / "alignments.json") << out.dump(1) << '\n';
}

void Session::onRoomDescriptor(const msg::RoomDescriptor& s) { broker_.onPeerDescriptor(wire::fromMsg(s)); }
void Session::onRoomGeometry(const msg::RoomGeometry& s) { broker_.onPeerGeometry(wire::fromMsg(s)); }
// Peers' vertices are kept (latest revision per key) and imported once aligned.
void Session::onRoomVertex(const msg::RoomVertex& s) {
  auto& slot = peer_rooms_[s.agent().to_string()][s.room_id()];
  if (s.revision() >= slot.revision()) slot = s;
}
void Session::onPlaneVertex(const msg::PlaneVertex& s) {
  auto& slot = peer_planes_[s.agent().to_string()][s.plane_id()];
  if (s.revision() >= slot.revision()) slot = s;
}
void Session::onAlignment(const msg::Alignment& s) {
  if (s.peer_agent() == config_.agent.name) peer_alignments_[s.self_agent().to_string()] = wire::fromMsg(s);
}

void Session::onGeometryRequest(const msg::GeometryRequest& s) {
  if (const auto answer = broker_.onGeometryRequest(wire::fromMsg(s))) {
    transport_.publish(wire::toMsg(*answer, s.requester().to_string(), robot_time_s_));
  }
}

}  // namespace sgraphs::agent
