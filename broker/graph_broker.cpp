#include "broker/graph_broker.hpp"

#include <algorithm>
#include <cmath>

#include "broker/room_checks.hpp"
#include "broker/room_content.hpp"
#include "broker/room_geometry.hpp"
#include "common/descriptor/scan_context_codec.hpp"
#include "common/registration/voxel_grid.hpp"

namespace sgraphs::broker {
namespace {

ScanContextLimits limitsOf(const BrokerConfig& c) {
  ScanContextLimits limits;
  limits.rings = c.descriptor.rings;
  limits.sectors = c.descriptor.sectors;
  return limits;
}

// Two revisions of a peer's room that describe it identically.
bool sameRoomLook(const PeerRoomDescriptor& a, const PeerRoomDescriptor& b) {
  return a.kind == b.kind && a.size_m == b.size_m &&
         a.T_map_room.matrix() == b.T_map_room.matrix() &&
         a.descriptor.rings == b.descriptor.rings && a.descriptor.sectors == b.descriptor.sectors &&
         a.descriptor.max_radius_m == b.descriptor.max_radius_m &&
         a.descriptor.scale_m == b.descriptor.scale_m && a.descriptor.cells == b.descriptor.cells;
}

}  // namespace

GraphBroker::GraphBroker(BrokerConfig config) : config_(std::move(config)) {}

// --- own rooms -------------------------------------------------------------------------------

bool GraphBroker::setOwnRoom(const OwnRoom& room) {
  if (room.points_room.empty() || room.room_id < 0 || !isRigid(room.T_map_room)) return false;
  OwnEntry entry;
  entry.room = room;
  if (entry.room.size_m.isZero()) entry.room.size_m = extentOf(room.points_room);
  // The descriptor from the room keyframe as given (paper: 0.1 m voxels); what is sent and
  // registered is coarser, as small as validation allows.
  entry.descriptor = ScanContext::fromPoints(room.points_room, config_.descriptor);
  entry.room.points_room = voxelDownsample(room.points_room, config_.geometry_voxel_m);
  entry.compact = encodeScanContext(entry.descriptor);
  entry.geometry = encodeRoomCloud(entry.room.points_room, config_.geometry_resolution_m);
  entry.prepared = prepareRoom(entry.room.points_room, entry.room.size_m, config_);
  entry.axis = longAxis(entry.room.points_room);
  own_[room.room_id] = std::move(entry);
  own_index_dirty_ = true;

  // Everything that involved the old revision is re-examined.
  for (auto& [name, peer] : peers_) {
    for (auto it = peer.candidates.begin(); it != peer.candidates.end();) {
      it = it->first.self_room == room.room_id ? peer.candidates.erase(it) : std::next(it);
    }
    for (auto it = peer.examined.begin(); it != peer.examined.end();) {
      it = it->first.self_room == room.room_id ? peer.examined.erase(it) : std::next(it);
    }
    peer.hypotheses.erase(std::remove_if(peer.hypotheses.begin(), peer.hypotheses.end(),
                                         [&](const MatchHypothesis& h) {
                                           return h.rooms.self_room == room.room_id;
                                         }),
                          peer.hypotheses.end());
    // Any new room may be a twin of a matched one: selection is redone.
    peer.hypotheses_changed = true;
    for (auto& [id, peer_room] : peer.rooms) peer_room.needs_search = true;
  }
  return true;
}

std::optional<PeerRoomDescriptor> GraphBroker::ownDescriptor(RoomId room_id) const {
  const auto it = own_.find(room_id);
  if (it == own_.end()) return std::nullopt;
  const OwnEntry& e = it->second;
  PeerRoomDescriptor d;
  d.agent = config_.self_agent;
  d.room_id = room_id;
  d.revision = e.room.revision;
  d.stamp_s = e.room.stamp_s;
  d.T_map_room = e.room.T_map_room;
  d.descriptor = e.compact;
  d.kind = e.room.kind;
  d.size_m = e.room.size_m;
  return d;
}

std::optional<RoomGeometry> GraphBroker::geometryFor(RoomId room_id) const {
  const auto it = own_.find(room_id);
  if (it == own_.end()) return std::nullopt;
  return RoomGeometry{config_.self_agent, room_id, it->second.room.revision, it->second.geometry};
}

// --- peers' samples --------------------------------------------------------------------------

bool GraphBroker::dropSample(const std::string& reason) {
  ++counters_[reason];
  return false;
}

bool GraphBroker::onPeerDescriptor(const PeerRoomDescriptor& d) {
  const std::string reason = checkPeerDescriptor(d, config_.self_agent);
  if (!reason.empty()) return dropSample(reason);
  ScanContextDecode decoded = decodeScanContext(d.descriptor, limitsOf(config_));
  if (!decoded.ok) return dropSample(decoded.reason);

  Peer& peer = peers_[d.agent];
  const auto it = peer.rooms.find(d.room_id);
  if (it != peer.rooms.end()) {
    const bool renewed = it->second.renewed;
    if (d.revision < it->second.descriptor.revision && !renewed)
      return dropSample("descriptor_stale");
    if (d.revision == it->second.descriptor.revision && !renewed) return true;  // re-delivery
    if (sameRoomLook(d, it->second.descriptor)) {
      // A new revision of what we hold (a restarted peer publishing again): nothing to redo.
      it->second.descriptor.revision = d.revision;
      it->second.descriptor.stamp_s = d.stamp_s;
      it->second.renewed = false;
      return true;
    }
    forgetPeerRoom(peer, d.room_id);
  }
  ++stats_.descriptors_received;
  PeerRoom& room = peer.rooms[d.room_id];
  room.descriptor = d;
  room.sc = std::move(decoded.descriptor);
  if (const auto held = peer.geometry.find(d.room_id);
      held != peer.geometry.end() && d.stamp_s - held->second.descriptor_stamp_s < config_.geometry_refresh_s) {
    room.geometry = held->second.geometry;
    room.prepared = held->second.prepared;
    room.has_geometry = true;
    ++stats_.geometry_reused;
  }
  peer.hypotheses_changed = true;
  return true;
}

void GraphBroker::peerRestarted(const std::string& peer) {
  const auto it = peers_.find(peer);
  if (it == peers_.end()) return;
  for (auto& [id, room] : it->second.rooms) room.renewed = true;
}

void GraphBroker::forgetPeerRoom(Peer& peer, RoomId peer_room) {
  for (auto it = peer.candidates.begin(); it != peer.candidates.end();) {
    it = it->first.peer_room == peer_room ? peer.candidates.erase(it) : std::next(it);
  }
  for (auto it = peer.examined.begin(); it != peer.examined.end();) {
    it = it->first.peer_room == peer_room ? peer.examined.erase(it) : std::next(it);
  }
  const auto before = peer.hypotheses.size();
  peer.hypotheses.erase(
      std::remove_if(peer.hypotheses.begin(), peer.hypotheses.end(),
                     [&](const MatchHypothesis& h) { return h.rooms.peer_room == peer_room; }),
      peer.hypotheses.end());
  peer.hypotheses_changed |= before != peer.hypotheses.size();
  peer.rooms.erase(peer_room);
}

bool GraphBroker::onPeerGeometry(const RoomGeometry& g) {
  const auto peer_it = peers_.find(g.owner);
  if (peer_it == peers_.end()) return dropSample("geometry_unknown_room");
  const auto room_it = peer_it->second.rooms.find(g.room_id);
  if (room_it == peer_it->second.rooms.end()) return dropSample("geometry_unknown_room");
  PeerRoom& room = room_it->second;
  if (g.revision < room.descriptor.revision) return dropSample("geometry_stale");
  if (room.has_geometry) return true;  // answer to a retried request, or held already
  RoomCloudDecode decoded = decodeRoomCloud(g.geometry, config_.max_geometry_bytes);
  if (!decoded.ok) return dropSample(decoded.reason);
  room.geometry = g.geometry;
  room.prepared = prepareRoom(decoded.points_room, room.descriptor.size_m, config_);
  room.has_geometry = true;
  peer_it->second.geometry[g.room_id] =
      HeldGeometry{room.descriptor.stamp_s, room.geometry, room.prepared};
  ++(room.requests_sent > 0 ? stats_.geometry_received : stats_.geometry_overheard);
  return true;
}

std::optional<RoomGeometry> GraphBroker::onGeometryRequest(const GeometryRequest& request, double now_s) {
  if (request.owner != config_.self_agent) return std::nullopt;  // for another agent
  std::optional<RoomGeometry> answer = geometryFor(request.room_id);
  if (!answer) {
    dropSample("request_unknown_room");
    return std::nullopt;
  }
  const auto served = served_.find(request.room_id);
  if (served != served_.end() && served->second.first == answer->revision &&
      now_s - served->second.second < config_.geometry_share_s) {
    ++stats_.geometry_shared;
    return std::nullopt;
  }
  served_[request.room_id] = {answer->revision, now_s};
  ++stats_.geometry_served;
  return answer;
}

// --- one round -------------------------------------------------------------------------------

// Paper §III-B/C, one round: descriptors propose, geometry validates, consistency decides.
BrokerOutput GraphBroker::step(double now_s) {
  BrokerOutput out;
  findCandidates(out);           // ring-key neighbours, then SC distance below threshold
  requestGeometry(now_s, out);   // RoomGeometry only for those candidates
  validateCandidates(out);       // VGICP from the SC yaw (and its half/quarter turns)
  updateAlignments(now_s, out);  // agreeing matches, no comparable rival -> T_self_peer
  return out;
}

void GraphBroker::rebuildIndex() {
  std::vector<Eigen::VectorXd> keys;
  own_index_ids_.clear();
  for (const auto& [id, entry] : own_) {
    keys.push_back(entry.descriptor.ringKey());
    own_index_ids_.push_back(id);
  }
  own_index_.build(std::move(keys));
  own_index_dirty_ = false;

  std::vector<OwnRoomView> views;
  for (const auto& [id, e] : own_) views.push_back({&e.room, &e.descriptor, &e.prepared});
  own_twins_ = own_look_alikes_.update(views, config_, stats_.room_registrations);
}

void GraphBroker::findCandidates(BrokerOutput& out) {
  if (own_index_dirty_) rebuildIndex();
  if (own_index_.size() == 0) return;
  const auto k = static_cast<std::size_t>(std::max(config_.candidates_per_room, 1));
  for (auto& [name, peer] : peers_) {
    for (auto& [peer_room_id, peer_room] : peer.rooms) {
      if (!peer_room.needs_search) continue;
      peer_room.needs_search = false;
      for (const std::size_t index : own_index_.nearest(peer_room.sc.ringKey(), k)) {
        examinePair(name, peer, peer_room, own_.at(own_index_ids_[index]), out);
      }
    }
  }
}

void GraphBroker::examinePair(const std::string& peer_name, Peer& peer, const PeerRoom& peer_room,
                              const OwnEntry& own, BrokerOutput& out) {
  const RoomPair pair{own.room.room_id, peer_room.descriptor.room_id};
  if (peer.examined.count(pair) != 0) return;
  peer.examined[pair] = true;
  RejectedCandidate rejection{peer_name, pair.self_room, pair.peer_room, "", {}};
  if (own.room.kind != peer_room.descriptor.kind) {
    rejection.reason = "room_kind";
    reject(out, rejection);
    return;
  }
  if (!sizesCompatible(own.room.size_m, peer_room.descriptor.size_m,
                       config_.max_size_difference_m)) {
    rejection.reason = "room_size";
    rejection.values = {{"self_size_x_m", own.room.size_m.x()},
                        {"self_size_y_m", own.room.size_m.y()},
                        {"peer_size_x_m", peer_room.descriptor.size_m.x()},
                        {"peer_size_y_m", peer_room.descriptor.size_m.y()}};
    reject(out, rejection);
    return;
  }
  const ScanContextMatch match = distance(own.descriptor, peer_room.sc);
  if (match.distance > config_.descriptor_threshold) {
    rejection.reason = "descriptor_distance";
    rejection.values = {{"descriptor_distance", match.distance}};
    reject(out, rejection);
    return;
  }
  peer.candidates[pair] = Candidate{match, false};
  ++stats_.candidates;
}

void GraphBroker::requestGeometry(double now_s, BrokerOutput& out) {
  for (auto& [name, peer] : peers_) {
    for (const auto& [pair, candidate] : peer.candidates) {
      if (candidate.validated) continue;
      PeerRoom& room = peer.rooms.at(pair.peer_room);
      if (room.has_geometry || room.requests_sent >= config_.max_geometry_requests) continue;
      if (room.requests_sent > 0 && now_s - room.last_request_s < config_.geometry_retry_s) {
        continue;
      }
      out.geometry_requests.push_back(
          {config_.self_agent, name, pair.peer_room, room.descriptor.revision});
      ++room.requests_sent;
      room.last_request_s = now_s;
      ++stats_.geometry_requests_sent;
    }
  }
}

void GraphBroker::validateCandidates(BrokerOutput& out) {
  for (auto& [name, peer] : peers_) {
    for (auto& [pair, candidate] : peer.candidates) {
      if (candidate.validated || !peer.rooms.at(pair.peer_room).has_geometry) continue;
      validatePair(name, peer, pair, candidate, out);
    }
  }
}

void GraphBroker::validatePair(const std::string& peer_name, Peer& peer, const RoomPair& pair,
                               Candidate& candidate, BrokerOutput& out) {
  candidate.validated = true;
  const OwnEntry& own = own_.at(pair.self_room);
  const PeerRoom& room = peer.rooms.at(pair.peer_room);
  PairValidation validation = validateRoomPair(own.room, own.prepared, room.descriptor, room.prepared,
                                               candidate.match, config_);
  stats_.room_registrations += validation.registrations;
  for (RejectedCandidate& rejection : validation.rejected) {
    rejection.peer = peer_name;
    reject(out, std::move(rejection));
  }
  for (MatchHypothesis& h : validation.hypotheses) {
    peer.hypotheses.push_back(std::move(h));
    peer.hypotheses_changed = true;
    ++stats_.hypotheses;
  }
}

void GraphBroker::updateAlignments(double now_s, BrokerOutput& out) {
  std::vector<RoomSize> own_sizes;
  for (const auto& [id, own] : own_) own_sizes.push_back({id, own.room.kind, own.room.size_m});
  const std::set<RoomId> own_repeated = sizesRepeated(own_sizes, config_);
  for (auto& [name, peer] : peers_) {
    withdrawIfContradicted(peer, now_s, out);
    if (!peer.hypotheses_changed) continue;
    peer.hypotheses_changed = false;
    if (peer.hypotheses.empty()) continue;
    std::vector<RoomSize> peer_sizes;
    for (const auto& [id, room] : peer.rooms) {
      peer_sizes.push_back({id, room.descriptor.kind, room.descriptor.size_m});
    }
    markTwins(peer.hypotheses, own_twins_, own_repeated, sizesRepeated(peer_sizes, config_));
    Selection selection = selectConsistentSet(peer.hypotheses, config_.consistency);
    const MapCheck map_check = checkOnMap(peer, selection);
    if (!selection.accepted) {
      for (const std::size_t m : selection.members) {
        const MatchHypothesis& h = peer.hypotheses[m];
        reject(out, {name, h.rooms.self_room, h.rooms.peer_room, selection.reason,
                     {{"support", static_cast<double>(selection.support)},
                      {"runner_up_support", static_cast<double>(selection.runner_up_support)},
                      {"map_conflicts", static_cast<double>(map_check.conflicts)},
                      {"map_agreements", static_cast<double>(map_check.agreements)}}});
      }
      continue;
    }
    const FusedEstimate fused = fuseHypotheses(peer.hypotheses, selection.members);
    std::vector<RoomPair> rooms;
    for (const std::size_t m : selection.members) rooms.push_back(peer.hypotheses[m].rooms);
    std::sort(rooms.begin(), rooms.end());
    if (peer.alignment && !peer.alignment->withdrawn) {
      if (!transformsAgree(peer.alignment->T_self_peer, fused.T_self_peer,
                           config_.consistency.translation_m, config_.consistency.rotation_rad)) {
        ++stats_.alignment_conflicts;  // keep the published one; never jump to another
        continue;
      }
      if (peer.alignment->rooms == rooms) continue;  // nothing new to publish
    }
    Alignment alignment;
    alignment.self = config_.self_agent;
    alignment.peer = name;
    alignment.T_self_peer = fused.T_self_peer;
    alignment.covariance = fused.covariance;
    alignment.rooms = rooms;
    alignment.score = fused.score;
    alignment.stamp_s = now_s;
    alignment.revision = peer.alignment ? peer.alignment->revision + 1 : 1;
    alignment.evidence.support = static_cast<std::uint32_t>(selection.support);
    alignment.evidence.runner_up_support = static_cast<std::uint32_t>(selection.runner_up_support);
    alignment.evidence.rival_sets = static_cast<std::uint32_t>(selection.rival_sets);
    alignment.evidence.map_agreements = static_cast<std::uint32_t>(map_check.agreements);
    if (!selection.runner_up.empty()) {
      const Isometry3& T_rival = peer.hypotheses[selection.runner_up.front()].T_self_peer;
      alignment.evidence.runner_up_conflicts = static_cast<std::uint32_t>(checkOnMap(peer, T_rival).conflicts);
    }
    peer.alignment = alignment;
    out.alignments.push_back(alignment);
    ++stats_.alignments_published;
  }
}

void GraphBroker::reject(BrokerOutput& out, RejectedCandidate candidate) {
  out.rejected.push_back(candidate);
  rejected_.push_back(std::move(candidate));
  // A long run keeps re-deciding: keep the most recent records only.
  if (rejected_.size() > std::max<std::size_t>(config_.max_rejected_kept, 1)) {
    rejected_.erase(rejected_.begin(), rejected_.begin() + static_cast<std::ptrdiff_t>(rejected_.size() / 2));
  }
}

std::optional<Alignment> GraphBroker::alignment(const std::string& peer) const {
  const auto it = peers_.find(peer);
  if (it == peers_.end() || !it->second.alignment || it->second.alignment->withdrawn) return std::nullopt;
  return it->second.alignment;
}

std::vector<MatchHypothesis> GraphBroker::hypotheses(const std::string& peer) const {
  const auto it = peers_.find(peer);
  return it == peers_.end() ? std::vector<MatchHypothesis>{} : it->second.hypotheses;
}

}  // namespace sgraphs::broker
