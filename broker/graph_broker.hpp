// The Graph Broker (paper §III-C): finds which rooms this agent shares with each peer from
// their room descriptors, validates candidates with VGICP on geometry requested only for
// them, and estimates T_self_peer from consistent room matches.
//
// Event driven and single threaded: the daemon's owner thread feeds samples in (on*),
// calls step() and sends what it returns. Every input is validated; bad samples are dropped
// and counted by reason, never thrown.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "broker/broker_config.hpp"
#include "broker/broker_state.hpp"
#include "broker/hypothesis_selection.hpp"
#include "broker/look_alikes.hpp"
#include "broker/ring_key_index.hpp"
#include "broker/room_match.hpp"
#include "broker/types.hpp"
#include "common/descriptor/scan_context.hpp"

namespace sgraphs::broker {

struct BrokerOutput {
  std::vector<GeometryRequest> geometry_requests;  // to send (sgraphs/geometry_requests)
  std::vector<Alignment> alignments;               // new or refined (sgraphs/alignments)
  std::vector<RejectedCandidate> rejected;         // candidates rejected during this step
};

class GraphBroker {
 public:
  explicit GraphBroker(BrokerConfig config);

  // Our rooms. Computes and stores the descriptor and the geometry; a new revision replaces
  // the old one and re-examines it against every peer. False if the room keyframe is empty.
  bool setOwnRoom(const OwnRoom& room);
  std::optional<PeerRoomDescriptor> ownDescriptor(RoomId room_id) const;  // to publish
  std::optional<RoomGeometry> geometryFor(RoomId room_id) const;

  // Peers' samples. False when the sample was rejected (see counters()).
  bool onPeerDescriptor(const PeerRoomDescriptor& descriptor);
  bool onPeerGeometry(const RoomGeometry& geometry);
  // A peer asks for one of our rooms at now_s (a clock that runs, seconds): the answer to
  // send, if the request is for us and no answer for that revision went out within
  // geometry_share_s (that one serves it).
  std::optional<RoomGeometry> onGeometryRequest(const GeometryRequest& request, double now_s);

  // One matching round at robot time now_s.
  BrokerOutput step(double now_s);

  std::optional<Alignment> alignment(const std::string& peer) const;  // none once withdrawn
  // Validated room matches with a peer (accepted into an alignment or not).
  std::vector<MatchHypothesis> hypotheses(const std::string& peer) const;
  const std::vector<RejectedCandidate>& rejected() const { return rejected_; }  // recent ones
  // Rejected input samples per reason (descriptor_size, descriptor_non_finite,
  // geometry_too_large, ...).
  const std::map<std::string, std::uint64_t>& counters() const { return counters_; }
  const BrokerStats& stats() const { return stats_; }
  const BrokerConfig& config() const { return config_; }

  // The peer started over without its state: its room ids and revisions begin again, so its
  // next descriptor of each room replaces the held one whatever its revision.
  void peerRestarted(const std::string& peer);

  // Everything it knows, to save and restore an agent's state (broker_state.cpp); restored,
  // it goes on exactly where it was (no candidate examined or validated twice).
  BrokerState state() const;
  // Into a broker that holds nothing yet; false (and nothing restored) if a saved sample no
  // longer decodes under this configuration.
  bool restore(const BrokerState& state);

 private:
  struct OwnEntry {
    OwnRoom room;
    ScanContext descriptor;
    CompactScanContext compact;
    CompactRoomCloud geometry;
    PreparedRoom prepared;
    Eigen::Vector2d axis = Eigen::Vector2d::UnitX();  // longAxis: a corridor's direction
  };
  struct PeerRoom {
    PeerRoomDescriptor descriptor;
    ScanContext sc;
    bool needs_search = true;  // not yet examined against our rooms
    int requests_sent = 0;
    double last_request_s = 0.0;
    bool has_geometry = false;
    CompactRoomCloud geometry;  // as received (saved with the agent's state)
    PreparedRoom prepared;
    bool renewed = false;  // its owner started over: the next revision replaces any
  };
  struct HeldGeometry {
    double descriptor_stamp_s = 0.0;  // robot time of the revision it was asked for
    CompactRoomCloud geometry;
    PreparedRoom prepared;
  };
  struct Candidate {
    ScanContextMatch match;
    bool validated = false;
  };
  struct Peer {
    std::map<RoomId, PeerRoom> rooms;
    std::map<RoomPair, Candidate> candidates;  // passed the descriptor stage
    std::map<RoomPair, bool> examined;         // pairs already looked at
    std::vector<MatchHypothesis> hypotheses;   // validated room matches
    bool hypotheses_changed = false;
    std::optional<Alignment> alignment;
    std::map<RoomId, HeldGeometry> geometry;  // latest geometry per room, across revisions
  };

  // The steps of one round, in the paper's order.
  void findCandidates(BrokerOutput& out);                  // ring-key kd-tree + SC distance
  void requestGeometry(double now_s, BrokerOutput& out);   // only for candidates
  void validateCandidates(BrokerOutput& out);              // VGICP per yaw hypothesis
  void updateAlignments(double now_s, BrokerOutput& out);  // consistency, fusion

  void examinePair(const std::string& peer_name, Peer& peer, const PeerRoom& peer_room,
                   const OwnEntry& own, BrokerOutput& out);
  void validatePair(const std::string& peer_name, Peer& peer, const RoomPair& pair,
                    Candidate& candidate, BrokerOutput& out);
  void forgetPeerRoom(Peer& peer, RoomId peer_room);
  // Peer rooms landing on ours under T_self_peer: the same room, one judged another, or floor
  // we mapped as something else (map_check.cpp).
  struct MapCheck {
    int agreements = 0;
    int conflicts = 0;
    int size_conflicts = 0;     // of those: a peer room of another size where we mapped a room
    int overlap_conflicts = 0;  // ... a peer room over part of one of ours, or over our corridor
  };
  MapCheck checkOnMap(const Peer& peer, const Isometry3& T_self_peer) const;
  // What the map says of an accepted selection: refused (too_few_rooms, map_conflict) when
  // either agent has too few four-wall rooms or a peer room conflicts with ours.
  MapCheck checkOnMap(const Peer& peer, Selection& selection) const;
  // A published alignment that the map now contradicts is taken back: a withdrawn revision goes
  // out, and the peer is judged afresh (its selection refused while the conflict stands). Only
  // geometry withdraws (a room of another size, floors that overlap): a pair of one size that
  // validation refused may be the same room seen in part (containment, content), which bars a
  // new acceptance but is not evidence enough to undo one.
  void withdrawIfContradicted(Peer& peer, double now_s, BrokerOutput& out);
  void reject(BrokerOutput& out, RejectedCandidate candidate);
  bool dropSample(const std::string& reason);
  void rebuildIndex();

  BrokerConfig config_;
  std::map<RoomId, OwnEntry> own_;
  std::map<RoomId, std::pair<std::uint32_t, double>> served_;  // our room -> (revision, when)
  RingKeyIndex own_index_;
  std::vector<RoomId> own_index_ids_;
  bool own_index_dirty_ = false;
  OwnLookAlikes own_look_alikes_;
  std::set<RoomId> own_twins_;  // our rooms with a look-alike among ours
  std::map<std::string, Peer> peers_;
  std::vector<RejectedCandidate> rejected_;
  std::map<std::string, std::uint64_t> counters_;
  BrokerStats stats_;
};

}  // namespace sgraphs::broker
