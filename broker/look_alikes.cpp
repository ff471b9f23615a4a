#include "broker/look_alikes.hpp"

#include "broker/room_checks.hpp"

namespace sgraphs::broker {

std::set<RoomId> OwnLookAlikes::update(const std::vector<OwnRoomView>& rooms,
                                       const BrokerConfig& config, std::size_t& registrations) {
  std::set<RoomId> twins;
  std::map<std::pair<RoomId, RoomId>, Checked> still_there;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    for (std::size_t j = i + 1; j < rooms.size(); ++j) {
      const OwnRoom& a = *rooms[i].room;
      const OwnRoom& b = *rooms[j].room;
      if (a.kind != b.kind || !sizesCompatible(a.size_m, b.size_m, config.max_size_difference_m)) {
        continue;
      }
      const ScanContextMatch match = distance(*rooms[i].descriptor, *rooms[j].descriptor);
      if (match.distance > config.descriptor_threshold) continue;
      const std::pair<RoomId, RoomId> key{a.room_id, b.room_id};
      const auto held = checked_.find(key);
      Checked checked;
      if (held != checked_.end() && held->second.revision_a == a.revision &&
          held->second.revision_b == b.revision) {
        checked = held->second;
      } else {
        // b seen as if a peer had sent it: the validation a peer's room goes through.
        PeerRoomDescriptor as_peer;
        as_peer.room_id = b.room_id;
        as_peer.revision = b.revision;
        as_peer.T_map_room = b.T_map_room;
        as_peer.kind = b.kind;
        as_peer.size_m = b.size_m;
        const PairValidation validation =
            validateRoomPair(a, *rooms[i].prepared, as_peer, *rooms[j].prepared, match, config);
        registrations += validation.registrations;
        checked = Checked{a.revision, b.revision, !validation.hypotheses.empty()};
      }
      still_there[key] = checked;
      if (checked.twins) {
        twins.insert(a.room_id);
        twins.insert(b.room_id);
      }
    }
  }
  checked_ = std::move(still_there);
  return twins;
}

std::set<RoomId> sizesRepeated(const std::vector<RoomSize>& rooms, const BrokerConfig& config) {
  std::set<RoomId> repeated;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    for (std::size_t j = i + 1; j < rooms.size(); ++j) {
      if (rooms[i].kind == rooms[j].kind &&
          sizesCompatible(rooms[i].size_m, rooms[j].size_m, config.max_size_difference_m)) {
        repeated.insert(rooms[i].id);
        repeated.insert(rooms[j].id);
      }
    }
  }
  return repeated;
}

void markTwins(std::vector<MatchHypothesis>& hypotheses, const std::set<RoomId>& own_twins,
               const std::set<RoomId>& own_repeated, const std::set<RoomId>& peer_repeated) {
  for (MatchHypothesis& h : hypotheses) {
    h.has_twin = own_twins.count(h.rooms.self_room) != 0;
    const bool size_repeats =
        own_repeated.count(h.rooms.self_room) != 0 || peer_repeated.count(h.rooms.peer_room) != 0;
    if (h.four_wall && h.content_overlap < 0.0 && size_repeats) h.has_twin = true;
    for (const MatchHypothesis& other : hypotheses) {
      const bool same_self = other.rooms.self_room == h.rooms.self_room;
      const bool same_peer = other.rooms.peer_room == h.rooms.peer_room;
      if (same_self != same_peer) h.has_twin = true;
    }
  }
}

}  // namespace sgraphs::broker
