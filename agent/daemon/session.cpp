#include "agent/daemon/session.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agent/daemon/wire.hpp"
#include "agent/slam/outputs.hpp"
#include "common/descriptor/room_keyframe.hpp"

namespace sgraphs::agent {

namespace {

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

nlohmann::json poseJson(const Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  const Vector3 t = T.translation();
  return {{"x", t.x()}, {"y", t.y()}, {"z", t.z()}, {"qx", q.x()}, {"qy", q.y()}, {"qz", q.z()}, {"qw", q.w()}};
}

}  // namespace

Session::Session(const AgentConfig& config, Transport& transport,
                 std::unique_ptr<input::SensorSource> source)
    : config_(config),
      transport_(transport),
      source_(std::move(source)),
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
  const input::SensorFrame frame = *pending_;
  robot_time_s_ = frame.stamp_s;
  if (sgraph_->addOdometry(frame)) {
    // The per-keyframe step (paper §III-A): the S-Graph takes the scan; what changed in it is
    // published (§III-D) and rooms that changed enough get a new descriptor (§III-B).
    sgraph_->addKeyframe(frame, source_->scan(frame));
    ++map_version_;
    updateRoomDescriptors();
    publishMap();
  }
  pending_ = source_->next();
}

void Session::updateRoomDescriptors() {
  const auto& keyframes = sgraph_->keyframes();
  for (const auto& room : sgraph_->rooms()) {
    if (!ours(room.source_agent)) continue;
    auto& state = descriptors_[room.id];
    // Rebuilt as the room grows: after N more keyframes and at least descriptor_growth more.
    const auto growth = static_cast<std::size_t>(config_.publish.descriptor_growth * static_cast<double>(state.keyframes));
    const std::size_t needed = state.keyframes + std::max<std::size_t>(config_.publish.descriptor_keyframes, growth);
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
    own.stamp_s = robot_time_s_;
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
    if (!plane.active() || !ours(plane.source_agent)) continue;
    const auto sent = published_planes_.find(plane.id);
    if (sent != published_planes_.end() && !planeChanged(plane, sent->second, tol)) continue;
    if (transport_.publish(wire::toMsg(plane, config_.agent.name, robot_time_s_))) {
      published_planes_[plane.id] = plane;
    }
  }
  for (const auto& room : sgraph_->rooms()) {
    if (!ours(room.source_agent)) continue;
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
    const Vector3 t = alignment.T_self_peer.translation();
    spdlog::info("broker: alignment with {} {} (revision {}, {} room matches): t = ({:.2f}, {:.2f}, {:.2f}) m, "
                 "yaw {:.1f} deg", alignment.peer, first ? "found" : "refined", alignment.revision,
                 alignment.rooms.size(), t.x(), t.y(), t.z(), yawOf(alignment.T_self_peer) * 180.0 / M_PI);
  }
  updateAlignments(now_s);
  if (!links_.empty()) importPeerVertices();
  for (const auto& rejected : out.rejected) {
    spdlog::debug("candidate {}:{} ~ {}:{} rejected: {}", config_.agent.name, rejected.self_room,
                  rejected.peer, rejected.peer_room, rejected.reason);
  }
}

void Session::finish() {
  sgraph_->finish();
  ++map_version_;
  updateRoomDescriptors();
  publishMap();
  updateAlignments(robot_time_s_);
  if (!links_.empty()) importPeerVertices();
  writeOutputs();
}

bool Session::ours(const std::string& source_agent) const {
  return source_agent.empty() || source_agent == config_.agent.name;
}

std::vector<slam::Room> Session::ownRooms() const {
  std::vector<slam::Room> rooms;
  for (const auto& room : sgraph_->rooms()) {
    if (ours(room.source_agent)) rooms.push_back(room);
  }
  return rooms;
}

std::vector<slam::PlaneLandmark> Session::ownPlanes() const {
  std::vector<slam::PlaneLandmark> planes;
  for (const auto& plane : sgraph_->planes()) {
    if (plane.active() && ours(plane.source_agent)) planes.push_back(plane);
  }
  return planes;
}

slam::PeerMapLayer Session::peerLayer(const std::string& peer) const {
  slam::PeerMapLayer layer;
  if (const auto rooms = peer_rooms_.find(peer); rooms != peer_rooms_.end()) {
    for (const auto& [id, vertex] : rooms->second) layer.rooms.push_back(wire::fromMsg(vertex));
  }
  if (const auto planes = peer_planes_.find(peer); planes != peer_planes_.end()) {
    for (const auto& [id, vertex] : planes->second) layer.planes.push_back(wire::fromMsg(vertex));
  }
  return layer;
}

void Session::updateAlignments(double now_s) {
  const std::string& self = config_.agent.name;
  const auto& fusion = config_.fusion.refine;
  const auto rooms = ownRooms();
  const auto planes = ownPlanes();
  // Priors: the broker's VGICP estimate where it found one, else what the graph gives (a
  // peer's estimate of us, or a chain through others).
  std::map<std::string, std::pair<PoseEstimate, bool>> priors;  // peer -> (prior, from broker)
  for (const auto& [peer, found] : alignments_) {
    priors[peer] = {PoseEstimate{found.alignment.T_self_peer,
                                 slam::scaledPriorCovariance(found.alignment.covariance, fusion)}, true};
  }
  for (const auto& [peer, chain] : graph_.reachable(self)) priors.try_emplace(peer, chain.T_self_target, false);

  for (const auto& [peer, prior] : priors) {
    const auto& [estimate, from_broker] = prior;
    const FusionInputs inputs{peer_samples_[peer], map_version_, estimate.T};
    if (const auto last = refined_from_.find(peer); last != refined_from_.end() && last->second == inputs) continue;
    refined_from_[peer] = inputs;
    const auto refined = slam::refineAlignment(estimate.T, estimate.covariance, rooms, planes, peerLayer(peer), fusion);
    // A chain becomes our own estimate only once our maps overlap enough to check it.
    const bool checked = refined.refined && !refined.associations.rooms.empty() && refined.associations.planes.size() >= 3;
    if (from_broker || checked) publishOwnEstimate(peer, refined, now_s);
  }

  for (const auto& [peer, chain] : graph_.reachable(self)) {
    PeerLink fresh;
    fresh.chain = chain;
    fresh.first_linked_s = fresh.updated_s = now_s;
    auto [it, added] = links_.try_emplace(peer, std::move(fresh));
    const Isometry3 before = it->second.chain.T_self_target.T;
    it->second.chain = chain;
    const Isometry3 delta = before.inverse() * chain.T_self_target.T;
    if (delta.translation().norm() > config_.fusion.republish_m ||
        rotationAngle(delta.linear()) > config_.fusion.republish_deg * M_PI / 180.0) {
      it->second.updated_s = now_s;
    }
    if (added) {
      std::string via;
      for (std::size_t i = 1; i + 1 < chain.agents.size(); ++i) via += (via.empty() ? "" : ", ") + chain.agents[i];
      const Vector3 t = chain.T_self_target.T.translation();
      spdlog::info("linked with {} ({}): t = ({:.2f}, {:.2f}, {:.2f}) m, yaw {:.1f} deg", peer,
                   chain.direct() ? "direct" : "through " + via, t.x(), t.y(), t.z(),
                   yawOf(chain.T_self_target.T) * 180.0 / M_PI);
    }
  }
}

void Session::publishOwnEstimate(const std::string& peer, const slam::RefinedAlignment& refined, double now_s) {
  const std::string& self = config_.agent.name;
  auto [it, first] = own_estimates_.try_emplace(peer);
  OwnEstimate& own = it->second;
  if (!first) {
    const Isometry3 delta = own.alignment.T_self_peer.inverse() * refined.T_self_peer;
    if (delta.translation().norm() <= config_.fusion.republish_m &&
        rotationAngle(delta.linear()) <= config_.fusion.republish_deg * M_PI / 180.0)
      return;
  }
  broker::Alignment& a = own.alignment;
  a.self = self;
  a.peer = peer;
  a.T_self_peer = refined.T_self_peer;
  a.covariance = refined.covariance;
  a.stamp_s = now_s;
  a.revision += 1;
  const auto broker = alignments_.find(peer);
  a.score = broker != alignments_.end() ? broker->second.alignment.score : 0.0;
  a.rooms.clear();
  for (const auto& [local, theirs] : refined.associations.rooms) a.rooms.push_back({local, theirs});
  if (a.rooms.empty() && broker != alignments_.end()) a.rooms = broker->second.alignment.rooms;
  own.room_associations = refined.associations.rooms.size();
  own.plane_associations = refined.associations.planes.size();
  transport_.publish(wire::toMsg(a));
  graph_.set(self, peer, PoseEstimate{a.T_self_peer, a.covariance});
  const Vector3 t = a.T_self_peer.translation();
  spdlog::info("alignment with {} published (revision {}, {} rooms and {} walls associated): "
               "t = ({:.3f}, {:.3f}, {:.3f}) m, yaw {:.2f} deg", peer, a.revision, own.room_associations,
               own.plane_associations, t.x(), t.y(), t.z(), yawOf(a.T_self_peer) * 180.0 / M_PI);
}

void Session::importPeerVertices() {
  const auto rooms = ownRooms();
  const auto planes = ownPlanes();
  const double gate = config_.fusion.refine.room_distance_m;
  for (auto& [peer, link] : links_) {
    const Isometry3& T_self_peer = link.chain.T_self_target.T;
    const FusionInputs inputs{peer_samples_[peer], map_version_, T_self_peer};
    if (link.imported == inputs) continue;
    link.imported = inputs;
    link.planes.clear();
    const slam::PeerMapLayer layer = peerLayer(peer);
    link.associations = slam::associatePeer(T_self_peer, rooms, planes, layer, config_.fusion.refine);
    std::map<int, int> room_of, plane_of;
    for (const auto& [local, theirs] : link.associations.rooms) room_of[theirs] = local;
    for (const auto& [local, theirs] : link.associations.planes) plane_of[theirs] = local;
    for (slam::Room room : layer.rooms) {
      room = slam::transformedRoom(T_self_peer, room);  // eq. 4
      const std::pair<std::string, std::uint64_t> key{peer, static_cast<std::uint64_t>(room.id)};
      const auto own = room_of.find(room.id);
      const int local = own != room_of.end() ? own->second : -1;
      // A room new to us that another peer's map also holds stays one room: the first import.
      std::pair<std::string, std::uint64_t> same_as;
      if (local < 0) {
        for (const auto& [other_key, other] : imported_rooms_) {
          if (other_key.first == peer || other.local_room >= 0 || !other.same_as.first.empty()) continue;
          if (other.room.kind == room.kind && (other.room.centre_map - room.centre_map).head<2>().norm() < gate) {
            same_as = other_key;
            break;
          }
        }
      }
      auto [it, added] = imported_rooms_.try_emplace(key, Imported{room, local, same_as, robot_time_s_});
      if (!added && !it->second.same_as.first.empty() && same_as.first.empty() && local < 0) {
        same_as = it->second.same_as;  // keep the earlier decision while the first import stands
      }
      it->second.room = room;
      it->second.local_room = local;
      it->second.same_as = same_as;
      if (added) {
        spdlog::info("imported room {} of {} at ({:.2f}, {:.2f}){}", room.id, peer, room.centre_map.x(),
                     room.centre_map.y(),
                     local >= 0 ? fmt::format(" = our room {}", local)
                                : same_as.first.empty() ? "" : fmt::format(" = room {} of {}", same_as.second, same_as.first));
      }
    }
    for (const auto& plane : layer.planes) {
      if (plane_of.count(plane.id)) continue;  // the same wall is already ours
      link.planes.push_back(slam::transformedPlane(T_self_peer, plane));  // eq. 5
    }
  }
}

slam::MapSnapshot Session::mapWithImports() const {
  slam::MapSnapshot map = sgraph_->snapshot();
  for (const auto& [key, imported] : imported_rooms_) {
    if (imported.local_room < 0 && imported.same_as.first.empty()) map.rooms.push_back(imported.room);
  }
  for (const auto& [peer, link] : links_) map.planes.insert(map.planes.end(), link.planes.begin(), link.planes.end());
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
  for (const auto& [peer, link] : links_) {
    const Isometry3& T = link.chain.T_self_target.T;
    nlohmann::json rooms = nlohmann::json::array();
    for (const auto& [local, theirs] : link.associations.rooms) rooms.push_back({{"self_room", local}, {"peer_room", theirs}});
    nlohmann::json entry = {{"T_self_peer", poseJson(T)},
                            {"yaw_deg", yawOf(T) * 180.0 / M_PI},
                            {"via", link.chain.agents},
                            {"direct", link.chain.direct()},
                            {"rooms", rooms},
                            {"walls_associated", link.associations.planes.size()},
                            {"time_found_s", link.first_linked_s},
                            {"time_refined_s", link.updated_s}};
    if (const auto broker = alignments_.find(peer); broker != alignments_.end()) {
      const auto& a = broker->second.alignment;
      entry["broker"] = {{"T_self_peer", poseJson(a.T_self_peer)}, {"score", a.score},
                         {"revision", a.revision}, {"time_found_s", broker->second.first_found_s}};
      entry["score"] = a.score;
    }
    if (const auto own = own_estimates_.find(peer); own != own_estimates_.end()) {
      entry["own_estimate"] = {{"T_self_peer", poseJson(own->second.alignment.T_self_peer)},
                               {"revision", own->second.alignment.revision},
                               {"rooms_associated", own->second.room_associations},
                               {"walls_associated", own->second.plane_associations}};
    }
    if (const auto theirs = graph_.estimate(peer, config_.agent.name)) {
      entry["peer_estimate"] = {{"T_peer_self", poseJson(theirs->T)}};
    }
    out[peer] = entry;
  }
  std::ofstream(dir / "alignments.json") << out.dump(1) << '\n';
}

void Session::onRoomDescriptor(const msg::RoomDescriptor& s) { broker_.onPeerDescriptor(wire::fromMsg(s)); }
void Session::onRoomGeometry(const msg::RoomGeometry& s) { broker_.onPeerGeometry(wire::fromMsg(s)); }
// Peers' vertices are kept (latest revision per key) and imported once aligned.
void Session::onRoomVertex(const msg::RoomVertex& s) {
  auto& slot = peer_rooms_[s.agent().to_string()][s.room_id()];
  if (s.revision() >= slot.revision()) slot = s, ++peer_samples_[s.agent().to_string()];
}
void Session::onPlaneVertex(const msg::PlaneVertex& s) {
  auto& slot = peer_planes_[s.agent().to_string()][s.plane_id()];
  if (s.revision() >= slot.revision()) slot = s, ++peer_samples_[s.agent().to_string()];
}
// Every agent's estimates, ours excluded (we know them): the alignment graph's edges.
void Session::onAlignment(const msg::Alignment& s) {
  const broker::Alignment a = wire::fromMsg(s);
  if (a.self == config_.agent.name) return;
  const Matrix6 covariance = 0.5 * (a.covariance + a.covariance.transpose());
  if (Eigen::LLT<Matrix6>(covariance).info() != Eigen::Success) {
    ++bad_alignments_;
    if (bad_alignments_ == 1 || bad_alignments_ % 100 == 0) {
      spdlog::warn("alignment {} -> {} dropped: covariance not positive definite ({} so far)", a.self, a.peer,
                   bad_alignments_);
    }
    return;
  }
  graph_.set(a.self, a.peer, PoseEstimate{a.T_self_peer, covariance});
}

void Session::onGeometryRequest(const msg::GeometryRequest& s) {
  const double now_s = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (const auto answer = broker_.onGeometryRequest(wire::fromMsg(s), now_s)) {
    transport_.publish(wire::toMsg(*answer, s.requester().to_string(), robot_time_s_));
  }
}

}  // namespace sgraphs::agent
