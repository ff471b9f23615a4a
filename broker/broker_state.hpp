// What the Graph Broker knows, as plain data: saved with the agent's state and restored on
// restart (GraphBroker::state / restore). Derived data (ring-key index, twins, prepared clouds,
// voxel maps) is not kept: it is rebuilt from this by the same code that built it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "broker/hypothesis_selection.hpp"
#include "broker/types.hpp"
#include "common/descriptor/scan_context.hpp"

namespace sgraphs::broker {

struct BrokerStats {
  std::uint64_t descriptors_received = 0;
  std::uint64_t candidates = 0;  // room pairs that passed the descriptor stage
  std::uint64_t geometry_requests_sent = 0;
  std::uint64_t geometry_received = 0;
  std::uint64_t geometry_served = 0;
  std::uint64_t geometry_reused = 0;     // new revisions served by geometry we held
  std::uint64_t geometry_overheard = 0;  // answers to another agent's request, kept
  std::uint64_t geometry_shared = 0;     // requests served by an answer already sent
  std::uint64_t room_registrations = 0;  // VGICP runs (one per yaw hypothesis)
  std::uint64_t hypotheses = 0;          // room matches that passed validation
  std::uint64_t alignments_published = 0;
  std::uint64_t alignment_conflicts = 0;  // later evidence disagreeing with a published one
  std::uint64_t alignments_withdrawn = 0;  // published ones the whole-map check later refuted
};

struct BrokerState {
  struct Own {
    OwnRoom room;                      // points_room downsampled as registered
    Eigen::MatrixXd descriptor_cells;  // its Scan Context (built from the full room keyframe)
    double descriptor_radius_m = 0.0;
  };
  struct PeerRoom {
    PeerRoomDescriptor descriptor;
    bool needs_search = true;
    int requests_sent = 0;
    double last_request_s = 0.0;
    std::optional<CompactRoomCloud> geometry;  // once received (or reused)
    bool renewed = false;
  };
  struct HeldGeometry {
    double descriptor_stamp_s = 0.0;
    CompactRoomCloud geometry;
  };
  struct Candidate {
    ScanContextMatch match;
    bool validated = false;
  };
  struct Peer {
    std::map<RoomId, PeerRoom> rooms;
    std::map<RoomPair, Candidate> candidates;
    std::vector<RoomPair> examined;
    std::vector<MatchHypothesis> hypotheses;
    bool hypotheses_changed = false;
    std::optional<Alignment> alignment;
    std::map<RoomId, HeldGeometry> geometry;
  };
  std::map<RoomId, Own> own;
  std::map<std::string, Peer> peers;
  std::vector<RejectedCandidate> rejected;
  std::map<std::string, std::uint64_t> counters;
  BrokerStats stats;
};

}  // namespace sgraphs::broker
