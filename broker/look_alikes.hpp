// Which rooms have a look-alike: twins, where swapping one room for the other gives
// hypotheses just as good, so that one match alone cannot tell where a peer is.
//
// Decided by content, not by size and descriptor alone: two rooms of one size whose furniture
// does not register onto each other are not twins (room_match's content check), two bare ones
// or two furnished alike are. Our own rooms are checked against each other with the same
// validation a peer's room goes through; a peer's rooms are twins when two of them matched one
// room of ours (and ours when two of ours matched one of the peer's).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "broker/broker_config.hpp"
#include "broker/hypothesis_selection.hpp"
#include "broker/room_match.hpp"
#include "broker/types.hpp"
#include "common/descriptor/scan_context.hpp"

namespace sgraphs::broker {

// One of our rooms as the twin check sees it.
struct OwnRoomView {
  const OwnRoom* room = nullptr;
  const ScanContext* descriptor = nullptr;
  const PreparedRoom* prepared = nullptr;
};

class OwnLookAlikes {
 public:
  // Our rooms that have a twin among our rooms. A pair is registered once per pair of
  // revisions (same kind, compatible size and descriptor distance within the threshold first);
  // registrations counts the VGICP runs it took.
  std::set<RoomId> update(const std::vector<OwnRoomView>& rooms, const BrokerConfig& config,
                          std::size_t& registrations);

 private:
  struct Checked {
    std::uint32_t revision_a = 0, revision_b = 0;
    bool twins = false;
  };
  std::map<std::pair<RoomId, RoomId>, Checked> checked_;
};

// A room's kind and wall-pair widths, as the twin check compares them.
struct RoomSize {
  RoomId id = 0;
  RoomKind kind = RoomKind::kFourWall;
  Eigen::Vector2d size_m = Eigen::Vector2d::Zero();
};

// The ids of `rooms` that share their kind and size with another of them.
std::set<RoomId> sizesRepeated(const std::vector<RoomSize>& rooms, const BrokerConfig& config);

// Sets has_twin on every hypothesis: its own room is in own_twins, or another hypothesis
// matches its peer room to another room of ours, or its room of ours to another peer room, or
// its four-wall rooms were too bare for their content to be compared (content_overlap < 0)
// while the size of either repeats on its map (own_repeated, peer_repeated: sizesRepeated).
// Two bare rooms of one size are the same room to every check, as any two identical rooms are.
void markTwins(std::vector<MatchHypothesis>& hypotheses, const std::set<RoomId>& own_twins,
               const std::set<RoomId>& own_repeated = {}, const std::set<RoomId>& peer_repeated = {});

}  // namespace sgraphs::broker
