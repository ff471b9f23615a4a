// Validation of one candidate room pair (paper §III-C): VGICP of the peer's room geometry
// (source) onto ours (target) from each yaw hypothesis, checked against the thresholds.
#pragma once

#include <string>
#include <vector>

#include "broker/broker_config.hpp"
#include "broker/hypothesis_selection.hpp"
#include "broker/room_content.hpp"
#include "broker/types.hpp"
#include "common/registration/gaussian_voxel_map.hpp"
#include "common/registration/vgicp.hpp"

namespace sgraphs::broker {

// A room keyframe prepared once per revision for registration either way: as a source (points
// and per-point covariances), as a target (Gaussian voxel maps of the coarse and fine passes),
// and its content (room_content.hpp).
struct PreparedRoom {
  PreparedCloud cloud;
  GaussianVoxelMap coarse;
  GaussianVoxelMap fine;
  PointCloud content;
};
PreparedRoom prepareRoom(const PointCloud& points_room, const Eigen::Vector2d& size_m,
                         const BrokerConfig& config);

// Yaw guesses for R_selfroom_peerroom: the descriptor's, its half turn (a rectangle looks the
// same both ways), and the quarter turns for a square-ish four-wall room.
std::vector<double> yawHypotheses(double descriptor_yaw_rad, RoomKind kind,
                                  const Eigen::Vector2d& size_self_m, const BrokerConfig& config);

struct RoomRegistration {
  double yaw_guess_rad = 0.0;
  RegistrationResult result;       // fine pass; result.T_target_source = T_selfroom_peerroom
  double translation_eigen_ratio = 0.0;  // min/max eigenvalue of H's translation block
  double tilt_deg = 0.0;                 // roll/pitch left in the estimate
  double content_overlap = -1.0;         // contentOverlapBothWays (four-wall rooms), or -1
  bool passed = false;
  std::string reason;  // first threshold that failed (empty when passed)
};

// The reverse check of a match: our room's points (source) on the peer's (target), one fine
// pass from T_selfroom_peerroom^-1. Returns its inlier ratio (0 if it failed).
double reverseInlierRatio(const PreparedRoom& peer_room, const PreparedRoom& self_room,
                          const Isometry3& T_selfroom_peerroom,
                          const RoomRegistrationConfig& config);

// Share of both rooms' content points (peer's onto ours and ours onto the peer's) that lie on
// the other room's surfaces under T_selfroom_peerroom; negative when both rooms are bare
// (fewer than content.min_points each).
double contentOverlapBothWays(const PreparedRoom& self_room, const PreparedRoom& peer_room,
                              const Isometry3& T_selfroom_peerroom, const BrokerConfig& config);

RoomRegistration registerRooms(const PreparedRoom& target, const PreparedRoom& source,
                               double yaw_guess_rad, const BrokerConfig& config);

// One candidate pair validated from every yaw hypothesis: each registration that passes (and,
// for four-wall rooms, in which one room keyframe is nearly contained in the other) is a room
// match; guesses that converged to one transform count once, and a clear winner among the
// yaws stands alone. The others compete in the consistency stage.
struct PairValidation {
  std::vector<MatchHypothesis> hypotheses;  // T_self_peer with its information, per match
  std::vector<RejectedCandidate> rejected;  // failed or outright-beaten yaws, with figures
  std::size_t registrations = 0;            // VGICP runs
};
PairValidation validateRoomPair(const OwnRoom& own, const PreparedRoom& own_prepared,
                                const PeerRoomDescriptor& peer, const PreparedRoom& peer_prepared,
                                const ScanContextMatch& match, const BrokerConfig& config);

}  // namespace sgraphs::broker
