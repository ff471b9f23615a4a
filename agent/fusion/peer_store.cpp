#include "agent/fusion/peer_store.hpp"

namespace sgraphs::fusion {

namespace {

template <typename Vertex>
bool keepLatest(std::map<int, Vertex>& slots, std::set<int>& renewed, const Vertex& vertex) {
  const auto [it, added] = slots.try_emplace(vertex.id, vertex);
  if (added) return true;
  if (vertex.revision < it->second.revision && renewed.count(vertex.id) == 0) return false;
  renewed.erase(vertex.id);
  it->second = vertex;
  return true;
}

}  // namespace

bool PeerStore::add(const slam::Room& room) {
  auto& peer = peers_[room.source_agent];
  const bool kept = keepLatest(peer.rooms, peer.renewed_rooms, room);
  peer.changes += kept;
  return kept;
}

bool PeerStore::add(const slam::PlaneLandmark& plane) {
  auto& peer = peers_[plane.source_agent];
  const bool kept = keepLatest(peer.planes, peer.renewed_planes, plane);
  peer.changes += kept;
  return kept;
}

void PeerStore::peerRestarted(const std::string& peer) {
  const auto it = peers_.find(peer);
  if (it == peers_.end()) return;
  for (const auto& [id, room] : it->second.rooms) it->second.renewed_rooms.insert(id);
  for (const auto& [id, plane] : it->second.planes) it->second.renewed_planes.insert(id);
}

PeerMapLayer PeerStore::layer(const std::string& peer) const {
  PeerMapLayer layer;
  const auto it = peers_.find(peer);
  if (it == peers_.end()) return layer;
  for (const auto& [id, room] : it->second.rooms) layer.rooms.push_back(room);
  for (const auto& [id, plane] : it->second.planes) layer.planes.push_back(plane);
  return layer;
}

std::uint64_t PeerStore::changes(const std::string& peer) const {
  const auto it = peers_.find(peer);
  return it == peers_.end() ? 0 : it->second.changes;
}

}  // namespace sgraphs::fusion
