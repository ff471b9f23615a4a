// Peers' room and plane vertices (paper §III-D), as plain S-Graph types in each peer's own map
// frame: the latest revision per key, and a change counter per peer so that work computed from
// a peer's vertices is redone only when they changed.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "agent/slam/graph_types.hpp"

namespace sgraphs::fusion {

// A peer's vertices in the peer's own map frame.
struct PeerMapLayer {
  std::vector<slam::Room> rooms;
  std::vector<slam::PlaneLandmark> planes;
};

class PeerStore {
 public:
  // Keeps the vertex (its source_agent names the peer) unless an older revision than the one
  // held; returns whether it was kept.
  bool add(const slam::Room& room);
  bool add(const slam::PlaneLandmark& plane);

  // The peer's latest vertices, by id.
  PeerMapLayer layer(const std::string& peer) const;
  // Vertices kept so far from this peer (0 for an unknown peer).
  std::uint64_t changes(const std::string& peer) const;

  // The peer started over without its saved state (a new incarnation): its ids and revisions
  // begin again, so the next vertex of each id replaces the held one whatever its revision.
  void peerRestarted(const std::string& peer);

  struct Vertices {
    std::map<int, slam::Room> rooms;
    std::map<int, slam::PlaneLandmark> planes;
    std::uint64_t changes = 0;
    std::set<int> renewed_rooms, renewed_planes;  // ids whose next revision replaces any
  };
  // Everything held, by peer (an agent's saved state).
  const std::map<std::string, Vertices>& state() const { return peers_; }
  void restore(std::map<std::string, Vertices> peers) { peers_ = std::move(peers); }

 private:
  std::map<std::string, Vertices> peers_;
};

}  // namespace sgraphs::fusion
