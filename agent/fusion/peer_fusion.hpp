// Peers' maps in ours (paper §III-D and beyond): everything after the broker's Alignment.
//
// One update, in order:
//   1. refine T_self_peer for every peer we can reach (refinement.hpp): prior the broker's VGICP
//      estimate where it found one, else the alignment graph's chain; our refined estimate is
//      published when it moved (a chain's only once our maps overlap enough to check it);
//   2. link every peer the alignment graph reaches (alignment_graph.hpp: everyone's published
//      estimates, fused per pair, chained through others);
//   3. import every linked peer's vertices new to us (peer_import.hpp).
// Work is redone for a peer only when its vertices, our map or its transform changed.
//
// A peer that leaves (its liveliness lost) keeps its link and its imported rooms: what it mapped
// is still true. The link is marked not alive with the time it left, until a sample of it
// arrives again.
//
// A withdrawn alignment (our broker's, or one another agent published) takes its edge out of the
// alignment graph. When our broker withdraws, the peer's estimate of us goes too and stays out
// until our broker accepts the peer again, and ours is withdrawn to the others; a peer that no
// chain reaches any more loses its link, and its rooms and walls leave our map.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "agent/fusion/alignment_graph.hpp"
#include "agent/fusion/fusion_config.hpp"
#include "agent/fusion/peer_import.hpp"
#include "agent/fusion/peer_store.hpp"
#include "agent/fusion/refinement.hpp"
#include "broker/types.hpp"

namespace sgraphs::fusion {

// What we know of one peer's map relative to ours.
struct PeerLink {
  std::optional<broker::Alignment> broker;  // the broker's estimate (VGICP), latest revision
  double broker_found_s = 0.0;              // robot time of its first revision
  std::optional<broker::Alignment> own;     // our refined estimate, as published
  std::size_t own_rooms_associated = 0;     // ... and the associations it rests on
  std::size_t own_walls_associated = 0;
  std::optional<AlignmentChain> chain;      // self ... peer: how we hold its map (while linked)
  bool refused = false;                     // our broker withdrew it: no direct edge until it accepts again
  double linked_s = 0.0;                    // robot time it first became reachable
  double updated_s = 0.0;                   // robot time its transform last moved
  bool alive = true;                        // false once it left, until it is heard again
  double left_s = 0.0;                      // robot time it left (when not alive)
};

// What one update changed, for the caller to publish and report.
struct FusionUpdate {
  std::vector<broker::Alignment> publish;  // our refined estimates to send
  std::vector<std::string> linked;         // peers linked for the first time
  std::vector<std::string> unlinked;       // peers no chain reaches any more
  std::vector<PeerRoomKey> imported;       // peer rooms imported for the first time
};

class PeerFusion {
 public:
  PeerFusion(std::string self, const FusionConfig& config);

  // A peer's vertex (its source_agent names the peer), in the peer's map frame.
  void addPeerRoom(const slam::Room& room);
  void addPeerPlane(const slam::PlaneLandmark& plane);
  // The broker's alignment of ours with a.peer.
  void addBrokerAlignment(const broker::Alignment& a, double now_s);
  // Another agent's published estimate (an edge of the alignment graph). Ours are ignored; one
  // whose covariance is not positive definite is dropped and counted: returns false.
  bool addPublishedAlignment(const broker::Alignment& a);
  void peerLeft(const std::string& peer, double now_s);
  // Our map changed (a keyframe, an optimisation): refinements and imports are redone.
  void mapChanged() { ++map_version_; }

  FusionUpdate update(const std::vector<slam::Room>& own_rooms,
                      const std::vector<slam::PlaneLandmark>& own_planes, double now_s);

  // Our map with the peers' vertices new to us.
  slam::MapSnapshot withImports(slam::MapSnapshot map) const { return imports_.withImports(std::move(map)); }

  const std::map<std::string, PeerLink>& peers() const { return peers_; }
  std::vector<std::string> linkedPeers() const;
  const PeerImports& imports() const { return imports_; }
  const AlignmentGraph& graph() const { return graph_; }
  std::uint64_t droppedAlignments() const { return dropped_alignments_; }

  // The peer started over without its state: its vertex ids and revisions begin again. Its
  // link, its alignment and what we imported of it stay (its map frame is the same).
  void peerRestarted(const std::string& peer) { store_.peerRestarted(peer); }

  // Everything it holds, to save an agent's state. Restored, refinements and imports are
  // recomputed once from it (their results are deterministic).
  struct State {
    std::map<std::string, PeerStore::Vertices> store;
    AlignmentGraph::Estimates graph;
    PeerImports::State imports;
    std::map<std::string, PeerLink> peers;
    std::uint64_t map_version = 0;
    std::uint64_t dropped_alignments = 0;
  };
  State state() const;
  void restore(State state);
  // Peer vertices held (rooms, planes) over every peer.
  std::pair<std::size_t, std::size_t> peerVertices() const;

 private:
  // What a refinement or an import of one peer was computed from.
  struct Inputs {
    std::uint64_t peer_changes = 0;
    std::uint64_t map_version = 0;
    Isometry3 T_self_peer = Isometry3::Identity();
    bool operator==(const Inputs& o) const {
      return peer_changes == o.peer_changes && map_version == o.map_version &&
             T_self_peer.matrix() == o.T_self_peer.matrix();
    }
  };
  void refine(const std::vector<slam::Room>& own_rooms, const std::vector<slam::PlaneLandmark>& own_planes,
              double now_s, FusionUpdate& out);
  void link(double now_s, FusionUpdate& out);
  void import(const std::vector<slam::Room>& own_rooms, const std::vector<slam::PlaneLandmark>& own_planes,
              double now_s, FusionUpdate& out);
  // Our estimate of peer from a refinement, if it moved enough since the last one sent.
  std::optional<broker::Alignment> ownEstimate(const std::string& peer, const RefinedAlignment& refined,
                                               double now_s);
  bool moved(const Isometry3& before, const Isometry3& after) const;
  void heard(const std::string& peer);
  void withdraw(const std::string& peer);

  std::string self_;
  FusionConfig config_;
  PeerStore store_;
  AlignmentGraph graph_;
  PeerImports imports_;
  std::map<std::string, PeerLink> peers_;
  std::map<std::string, Inputs> refined_from_, imported_from_;
  std::uint64_t map_version_ = 0;
  std::uint64_t dropped_alignments_ = 0;
  std::vector<broker::Alignment> withdrawals_;  // of our own estimates, sent with the next update
};

}  // namespace sgraphs::fusion
