#include "agent/fusion/peer_store.hpp"

namespace sgraphs::fusion {

namespace {

template <typename Vertex>
bool keepLatest(std::map<int, Vertex>& slots, const Vertex& vertex) {
  const auto [it, added] = slots.try_emplace(vertex.id, vertex);
  if (added) return true;
  if (vertex.revision < it->second.revision) return false;
  it->second = vertex;
  return true;
}

}  // namespace

bool PeerStore::add(const slam::Room& room) {
  auto& peer = peers_[room.source_agent];
  const bool kept = keepLatest(peer.rooms, room);
  peer.changes += kept;
  return kept;
}

bool PeerStore::add(const slam::PlaneLandmark& plane) {
  auto& peer = peers_[plane.source_agent];
  const bool kept = keepLatest(peer.planes, plane);
  peer.changes += kept;
  return kept;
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
