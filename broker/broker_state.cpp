// Saving and restoring the Graph Broker: its plain data out, and back in with the derived parts
// (decoded descriptors, prepared clouds, registration targets) rebuilt by the same functions
// that built them, so a restored broker decides exactly as the saved one would have.
#include "broker/graph_broker.hpp"
#include "broker/room_content.hpp"
#include "broker/room_geometry.hpp"
#include "common/descriptor/scan_context_codec.hpp"

namespace sgraphs::broker {

BrokerState GraphBroker::state() const {
  BrokerState s;
  for (const auto& [id, e] : own_) {
    s.own[id] = BrokerState::Own{e.room, e.descriptor.cells(), e.descriptor.maxRadius()};
  }
  for (const auto& [name, peer] : peers_) {
    BrokerState::Peer& p = s.peers[name];
    for (const auto& [id, room] : peer.rooms) {
      BrokerState::PeerRoom& r = p.rooms[id];
      r.descriptor = room.descriptor;
      r.needs_search = room.needs_search;
      r.requests_sent = room.requests_sent;
      r.last_request_s = room.last_request_s;
      if (room.has_geometry) r.geometry = room.geometry;
      r.renewed = room.renewed;
    }
    for (const auto& [pair, candidate] : peer.candidates) {
      p.candidates[pair] = BrokerState::Candidate{candidate.match, candidate.validated};
    }
    for (const auto& [pair, examined] : peer.examined) {
      if (examined) p.examined.push_back(pair);
    }
    p.hypotheses = peer.hypotheses;
    p.hypotheses_changed = peer.hypotheses_changed;
    p.alignment = peer.alignment;
    for (const auto& [id, held] : peer.geometry) {
      p.geometry[id] = BrokerState::HeldGeometry{held.descriptor_stamp_s, held.geometry};
    }
  }
  s.rejected = rejected_;
  s.counters = counters_;
  s.stats = stats_;
  return s;
}

bool GraphBroker::restore(const BrokerState& s) {
  const ScanContextLimits limits{config_.descriptor.rings, config_.descriptor.sectors,
                                 ScanContextLimits{}.max_cell_m};
  std::map<RoomId, OwnEntry> own;
  for (const auto& [id, saved] : s.own) {
    OwnEntry& e = own[id];
    e.room = saved.room;
    e.descriptor = ScanContext(saved.descriptor_cells, saved.descriptor_radius_m);
    e.compact = encodeScanContext(e.descriptor);
    e.geometry = encodeRoomCloud(e.room.points_room, config_.geometry_resolution_m);
    e.prepared = prepareRoom(e.room.points_room, e.room.size_m, config_);
    e.axis = longAxis(e.room.points_room);
  }
  std::map<std::string, Peer> peers;
  for (const auto& [name, saved] : s.peers) {
    Peer& peer = peers[name];
    for (const auto& [id, r] : saved.rooms) {
      PeerRoom& room = peer.rooms[id];
      room.descriptor = r.descriptor;
      ScanContextDecode decoded = decodeScanContext(r.descriptor.descriptor, limits);
      if (!decoded.ok) return false;
      room.sc = std::move(decoded.descriptor);
      room.needs_search = r.needs_search;
      room.requests_sent = r.requests_sent;
      room.last_request_s = r.last_request_s;
      room.renewed = r.renewed;
      if (r.geometry) {
        RoomCloudDecode cloud = decodeRoomCloud(*r.geometry, config_.max_geometry_bytes);
        if (!cloud.ok) return false;
        room.has_geometry = true;
        room.geometry = *r.geometry;
        room.prepared = prepareRoom(cloud.points_room, room.descriptor.size_m, config_);
      }
    }
    for (const auto& [pair, c] : saved.candidates)
      peer.candidates[pair] = Candidate{c.match, c.validated};
    for (const RoomPair& pair : saved.examined) peer.examined[pair] = true;
    peer.hypotheses = saved.hypotheses;
    peer.hypotheses_changed = saved.hypotheses_changed;
    peer.alignment = saved.alignment;
    for (const auto& [id, held] : saved.geometry) {
      RoomCloudDecode cloud = decodeRoomCloud(held.geometry, config_.max_geometry_bytes);
      if (!cloud.ok) return false;
      const auto described = peer.rooms.find(id);
      const Eigen::Vector2d size =
          described != peer.rooms.end() ? described->second.descriptor.size_m : Eigen::Vector2d::Zero();
      peer.geometry[id] = HeldGeometry{held.descriptor_stamp_s, held.geometry,
                                       prepareRoom(cloud.points_room, size, config_)};
    }
  }
  own_ = std::move(own);
  own_index_dirty_ = true;
  peers_ = std::move(peers);
  rejected_ = s.rejected;
  counters_ = s.counters;
  stats_ = s.stats;
  // Our twins are recomputed with the index on the next round.
  return true;
}

}  // namespace sgraphs::broker
