// Peer map fusion (paper §III-D, DESIGN §3): a peer's room and plane vertices, expressed in the
// peer's map frame, are associated with this agent's vertices through T_self_peer, and
// T_self_peer is refined as a variable of a Ceres problem: its prior is the broker's (VGICP)
// estimate, and every associated room and wall adds a factor.
//
// The local vertices enter as constants, taken from the local graph's latest optimisation
// (the map layer of the S-Graph with its keyframes already optimised); their uncertainty is
// folded into each factor's weight. So the peer moves T_self_peer, not our keyframes.
#pragma once

#include <utility>
#include <vector>

#include "agent/slam/graph_types.hpp"
#include "common/geometry.hpp"

namespace sgraphs::slam {

struct PeerAlignmentConfig {
  // Scale of the prior: the broker's covariance keeps its shape (the directions the room's
  // geometry pins down) and is scaled so that its largest translational standard deviation
  // is this (VGICP Hessians are relative weights, not calibrated covariances).
  double prior_sigma_m = 0.05;
  double prior_sigma_deg = 1.0;        // floor on the rotational standard deviation
  // Association gates, as for local association (DESIGN §6).
  double room_distance_m = 1.0;        // room centres closer than this (XY)
  double room_size_m = 0.6;            // four-wall: widths agree within this
  double plane_angle_deg = 3.0;        // same-facing normals within this
  double plane_distance_m = 0.3;       // offsets within this
  double plane_overlap_m = 0.5;        // walls share this much extent
  // Factor weights (both maps' errors together) and robust loss.
  double room_sigma_m = 0.05;
  double plane_sigma_deg = 1.0;
  double plane_sigma_m = 0.03;
  double huber = 1.0;                  // on the whitened residual
  int rounds = 2;                      // associate, solve, re-associate, solve
  // Gravity-aligned odometry (DESIGN §4): roll and pitch between the maps stay the prior's,
  // so wall normals' small tilts do not turn the maps; x, y, z and yaw are refined.
  bool gravity_aligned = true;
  // Only the walls of associated rooms are factors (all associated walls still count as ours
  // when importing). Walls far from the shared rooms carry each map's own drift: on office_4
  // using every wall turned the alignments by 0.05-0.1 deg more than the room registration.
  bool room_walls_only = true;
};

// A peer's vertices in the peer's own map frame.
struct PeerMapLayer {
  std::vector<Room> rooms;
  std::vector<PlaneLandmark> planes;
};

struct PeerAssociations {
  std::vector<std::pair<int, int>> rooms;   // (local room id, peer room id)
  std::vector<std::pair<int, int>> planes;  // (local plane id, peer plane id)
};

struct RefinedAlignment {
  Isometry3 T_self_peer = Isometry3::Identity();
  Matrix6 covariance = Matrix6::Identity();  // right perturbation (rho, phi), like the prior
  PeerAssociations associations;
  bool refined = false;  // false: no association, T_self_peer is the prior
};

// A peer's vertex in our map frame (paper eqs. 4-5): a room's centre and axis; a plane with
// its extent (segments and box).
Room transformedRoom(const Isometry3& T_self_peer, const Room& room);
PlaneLandmark transformedPlane(const Isometry3& T_self_peer, const PlaneLandmark& plane);

// Associates a peer vertex set with ours under T_self_peer (no optimisation).
PeerAssociations associatePeer(const Isometry3& T_self_peer, const std::vector<Room>& local_rooms,
                               const std::vector<PlaneLandmark>& local_planes,
                               const PeerMapLayer& peer, const PeerAlignmentConfig& config);

// Refines T_self_peer from its prior and the associations it leads to. The prior covariance
// is used as given (see scaledPriorCovariance for the broker's).
RefinedAlignment refineAlignment(const Isometry3& prior_T_self_peer, const Matrix6& prior_covariance,
                                 const std::vector<Room>& local_rooms,
                                 const std::vector<PlaneLandmark>& local_planes,
                                 const PeerMapLayer& peer, const PeerAlignmentConfig& config);

// The prior's covariance, reshaped as PeerAlignmentConfig::prior_sigma_m describes.
Matrix6 scaledPriorCovariance(const Matrix6& covariance, const PeerAlignmentConfig& config);

}  // namespace sgraphs::slam
