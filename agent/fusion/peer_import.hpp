// Peers' vertices in our map (paper §III-D): every linked peer's rooms and walls re-expressed in
// our map frame through its T_self_peer (eqs. 4-5); those associated with ours are ours (not
// added twice), and a room new to us that an earlier import from another peer already holds is
// kept once (cross-peer de-duplication). Imported rooms stay once imported: a peer's map is
// still true after its robot left or its link moved. They leave only when no link to the peer
// remains (an alignment withdrawn).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "agent/fusion/fusion_config.hpp"
#include "agent/fusion/peer_association.hpp"
#include "agent/fusion/peer_store.hpp"
#include "agent/slam/sgraph.hpp"

namespace sgraphs::fusion {

using PeerRoomKey = std::pair<std::string, int>;  // (peer, its room id)

struct ImportedRoom {
  slam::Room room;          // in our map frame; source_agent = the peer
  int local_room = -1;      // our room it is associated with; -1 = new to us
  PeerRoomKey same_as;      // an earlier import of the same room from another peer; empty peer = none
  double imported_s = 0.0;  // robot time of the first import

  // Whether it adds a room to our map (neither ours nor another peer's import).
  bool inMap() const { return local_room < 0 && same_as.first.empty(); }
};

class PeerImports {
 public:
  explicit PeerImports(const FusionConfig& config) : config_(config) {}

  // Re-imports `peer`'s vertices through T_self_peer against our current rooms and active
  // planes; returns the keys of rooms imported for the first time.
  std::vector<PeerRoomKey> update(const std::string& peer, const Isometry3& T_self_peer,
                                  const PeerMapLayer& layer, const std::vector<slam::Room>& own_rooms,
                                  const std::vector<slam::PlaneLandmark>& own_planes, double now_s);

  // The peer's rooms and walls leave our map (its link was withdrawn); rooms of other peers
  // held back as the same room as one of its rooms are in the map again.
  void remove(const std::string& peer);

  // Our map with the imported rooms and walls new to us added.
  slam::MapSnapshot withImports(slam::MapSnapshot map) const;

  const std::map<PeerRoomKey, ImportedRoom>& rooms() const { return rooms_; }
  // The peer's vertices that are ours too, under its last import (empty if never imported).
  const PeerAssociations& associations(const std::string& peer) const;

  struct PeerImport {
    PeerAssociations associations;
    std::vector<slam::PlaneLandmark> planes;  // its walls new to us, in our frame
  };
  // Everything imported (an agent's saved state).
  struct State {
    std::map<PeerRoomKey, ImportedRoom> rooms;
    std::map<std::string, PeerImport> peers;
  };
  State state() const { return {rooms_, peers_}; }
  void restore(State state) {
    rooms_ = std::move(state.rooms);
    peers_ = std::move(state.peers);
  }

 private:
  // A room new to us that another peer's map also holds (the first such import), if any.
  PeerRoomKey sameAs(const std::string& peer, const slam::Room& room) const;

  FusionConfig config_;
  std::map<PeerRoomKey, ImportedRoom> rooms_;
  std::map<std::string, PeerImport> peers_;
};

}  // namespace sgraphs::fusion
