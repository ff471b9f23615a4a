#include "agent/fusion/peer_import.hpp"

namespace sgraphs::fusion {

PeerRoomKey PeerImports::sameAs(const std::string& peer, const slam::Room& room) const {
  for (const auto& [key, other] : rooms_) {
    if (key.first == peer || !other.inMap()) continue;
    if (other.room.kind == room.kind &&
        (other.room.centre_map - room.centre_map).head<2>().norm() < config_.room_distance_m) {
      return key;
    }
  }
  return {};
}

std::vector<PeerRoomKey> PeerImports::update(const std::string& peer, const Isometry3& T_self_peer,
                                             const PeerMapLayer& layer, const std::vector<slam::Room>& own_rooms,
                                             const std::vector<slam::PlaneLandmark>& own_planes, double now_s) {
  PeerImport& import = peers_[peer];
  import.associations = associatePeer(T_self_peer, own_rooms, own_planes, layer, config_);
  import.planes.clear();
  std::map<int, int> room_of;
  std::map<int, bool> plane_is_ours;
  for (const auto& [local, theirs] : import.associations.rooms) room_of[theirs] = local;
  for (const auto& [local, theirs] : import.associations.planes) plane_is_ours[theirs] = true;

  std::vector<PeerRoomKey> first_imports;
  for (const slam::Room& raw : layer.rooms) {
    const slam::Room room = transformedRoom(T_self_peer, raw);  // eq. 4
    const PeerRoomKey key{peer, room.id};
    const auto own = room_of.find(room.id);
    const int local = own != room_of.end() ? own->second : -1;
    PeerRoomKey same_as = local < 0 ? sameAs(peer, room) : PeerRoomKey{};
    auto [it, added] = rooms_.try_emplace(key, ImportedRoom{room, local, same_as, now_s});
    // An earlier decision that the room is another peer's holds while that import stands.
    if (!added && !it->second.same_as.first.empty() && same_as.first.empty() && local < 0) {
      same_as = it->second.same_as;
    }
    it->second.room = room;
    it->second.local_room = local;
    it->second.same_as = same_as;
    if (added) first_imports.push_back(key);
  }
  for (const auto& plane : layer.planes) {
    if (plane_is_ours.count(plane.id)) continue;  // the same wall is already ours
    import.planes.push_back(transformedPlane(T_self_peer, plane));  // eq. 5
  }
  return first_imports;
}

void PeerImports::remove(const std::string& peer) {
  for (auto it = rooms_.begin(); it != rooms_.end();) {
    if (it->first.first == peer) {
      it = rooms_.erase(it);
      continue;
    }
    if (it->second.same_as.first == peer) it->second.same_as = {};
    ++it;
  }
  peers_.erase(peer);
}

slam::MapSnapshot PeerImports::withImports(slam::MapSnapshot map) const {
  for (const auto& [key, imported] : rooms_) {
    if (imported.inMap()) map.rooms.push_back(imported.room);
  }
  for (const auto& [peer, import] : peers_) {
    map.planes.insert(map.planes.end(), import.planes.begin(), import.planes.end());
  }
  return map;
}

const PeerAssociations& PeerImports::associations(const std::string& peer) const {
  static const PeerAssociations kNone;
  const auto it = peers_.find(peer);
  return it == peers_.end() ? kNone : it->second.associations;
}

}  // namespace sgraphs::fusion
