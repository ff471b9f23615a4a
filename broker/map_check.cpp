// Whole-map check of a hypothesis (GraphBroker::checkOnMap): under T_self_peer, the peer's
// rooms must not lie on floor we mapped as something else.
// - A peer room whose centre falls inside one of our four-wall rooms agrees when a validated
//   match of the two rooms gives the same transform, and conflicts when the two were judged and
//   are not the same room: another size, a descriptor or a validation (walls, containment,
//   content) that refused them. A pair never judged (its geometry not asked for, or our room
//   revised since) says nothing.
// - A peer room whose floor overlaps one of our rooms without being centred in it, or overlaps
//   one of our corridors, conflicts: floors of distinct spaces never overlap, so one of its
//   walls runs through space we saw open. A room's floor is taken as its inscribed disc (half
//   its smaller width), which lies inside it whatever its orientation (the descriptor carries
//   none); a corridor's as the band of its width around its axis, along its walls' span.
// The check decides a selection before it is accepted, and is run again on every published
// alignment each round: a room of another size or an overlap found later withdraws it.
#include <algorithm>

#include "broker/graph_broker.hpp"
#include "broker/room_checks.hpp"

namespace sgraphs::broker {
namespace {

double innerRadius(const Eigen::Vector2d& size_m) { return 0.5 * size_m.minCoeff(); }

// Distance from p to the segment of half-length `half` along `axis` through `centre` (x, y).
double distanceToAxis(const Eigen::Vector2d& p, const Eigen::Vector2d& centre,
                      const Eigen::Vector2d& axis, double half) {
  const double along = std::clamp((p - centre).dot(axis), -half, half);
  return (p - (centre + along * axis)).norm();
}

}  // namespace

GraphBroker::MapCheck GraphBroker::checkOnMap(const Peer& peer, const Isometry3& T_self_peer) const {
  MapCheck check;
  const double tolerance_m = config_.consistency.translation_m;
  const double tolerance_rad = config_.consistency.rotation_rad;
  for (const auto& [peer_id, room] : peer.rooms) {
    if (room.descriptor.kind != RoomKind::kFourWall) continue;
    const Vector3 centre = T_self_peer * room.descriptor.T_map_room.translation();
    const double peer_radius = innerRadius(room.descriptor.size_m);
    const auto overlapsBy = [&](double depth) {
      if (depth <= config_.map_overlap_m) return;
      ++check.conflicts;
      ++check.overlap_conflicts;
    };
    for (const auto& [own_id, own] : own_) {
      const Eigen::Vector2d own_centre = own.room.T_map_room.translation().head<2>();
      if (own.room.kind == RoomKind::kTwoWall) {
        const double half_length = 0.5 * own.room.size_m.maxCoeff();
        overlapsBy(peer_radius + innerRadius(own.room.size_m) -
                   distanceToAxis(centre.head<2>(), own_centre, own.axis, half_length));
        continue;
      }
      const double offset = (centre.head<2>() - own_centre).norm();
      const double own_radius = innerRadius(own.room.size_m);
      if (offset > own_radius) {  // not centred in our room: its floor must stay off ours
        overlapsBy(peer_radius + own_radius - offset);
        continue;
      }
      const RoomPair pair{own_id, peer_id};
      const bool agrees = std::any_of(peer.hypotheses.begin(), peer.hypotheses.end(), [&](const auto& h) {
        return h.rooms == pair && transformsAgree(h.T_self_peer, T_self_peer, tolerance_m, tolerance_rad);
      });
      if (agrees) {
        ++check.agreements;
        continue;
      }
      const auto candidate = peer.candidates.find(pair);
      const bool judged = peer.examined.count(pair) != 0 &&
                          (candidate == peer.candidates.end() || candidate->second.validated);
      const bool other_size = !sizesCompatible(own.room.size_m, room.descriptor.size_m, config_.max_size_difference_m);
      if (other_size || judged) ++check.conflicts;
      if (other_size) ++check.size_conflicts;
    }
  }
  return check;
}

void GraphBroker::withdrawIfContradicted(Peer& peer, double now_s, BrokerOutput& out) {
  if (!peer.alignment || peer.alignment->withdrawn) return;
  const MapCheck check = checkOnMap(peer, peer.alignment->T_self_peer);
  if (check.size_conflicts == 0 && check.overlap_conflicts == 0) return;
  const Alignment withdrawal = withdrawalOf(*peer.alignment, now_s);
  for (const RoomPair& pair : withdrawal.rooms) {
    reject(out, {withdrawal.peer, pair.self_room, pair.peer_room, "withdrawn",
                 {{"map_conflicts", static_cast<double>(check.conflicts)},
                  {"map_agreements", static_cast<double>(check.agreements)},
                  {"map_overlaps", static_cast<double>(check.overlap_conflicts)}}});
  }
  out.alignments.push_back(withdrawal);
  peer.alignment = withdrawal;  // kept for its revision: a later acceptance counts on from it
  peer.hypotheses_changed = true;  // decided again this round, with the conflict in view
  ++stats_.alignments_withdrawn;
}

GraphBroker::MapCheck GraphBroker::checkOnMap(const Peer& peer, Selection& selection) const {
  if (!selection.accepted) return {};
  const auto four_wall = [](RoomKind kind) { return kind == RoomKind::kFourWall; };
  const auto own_rooms = std::count_if(own_.begin(), own_.end(),
                                       [&](const auto& e) { return four_wall(e.second.room.kind); });
  const auto peer_rooms = std::count_if(peer.rooms.begin(), peer.rooms.end(), [&](const auto& e) {
    return four_wall(e.second.descriptor.kind);
  });
  if (std::min(own_rooms, peer_rooms) < std::max(config_.min_rooms_each, 1)) {
    selection.accepted = false;
    selection.reason = "too_few_rooms";
    return {};
  }
  const MapCheck check = checkOnMap(peer, peer.hypotheses[selection.members.front()].T_self_peer);
  if (check.conflicts > 0) {
    selection.accepted = false;
    selection.reason = "map_conflict";
  }
  return check;
}

}  // namespace sgraphs::broker
