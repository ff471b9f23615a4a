#include "agent/fusion/refinement.hpp"

#include <ceres/ceres.h>
#include <ceres/normal_prior.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "agent/slam/factors/peer_plane_factor.hpp"
#include "agent/slam/factors/peer_room_factor.hpp"

namespace sgraphs::fusion {

namespace {

constexpr double kDeg = M_PI / 180.0;

using slam::PlaneKind;
using slam::PlaneLandmark;
using slam::Room;
using slam::RoomKind;

const Room* findRoom(const std::vector<Room>& rooms, int id) {
  for (const auto& r : rooms)
    if (r.id == id) return &r;
  return nullptr;
}

const PlaneLandmark* findPlane(const std::vector<PlaneLandmark>& planes, int id) {
  for (const auto& p : planes)
    if (p.id == id) return &p;
  return nullptr;
}

// The factors of one round around the prior's linearisation point.
void addFactors(ceres::Problem& problem, double* xi, const Isometry3& T0,
                const PeerAssociations& associations, const std::vector<Room>& local_rooms,
                const std::vector<PlaneLandmark>& local_planes, const PeerMapLayer& peer,
                const FusionConfig& config) {
  for (const auto& [local_id, peer_id] : associations.rooms) {
    const Room* l = findRoom(local_rooms, local_id);
    const Room* p = findRoom(peer.rooms, peer_id);
    const Eigen::Vector2d across(-l->axis_map.y(), l->axis_map.x());
    problem.AddResidualBlock(
        slam::PeerRoomFactor::Create(T0, l->centre_map, p->centre_map, across.normalized(),
                                     l->kind == RoomKind::kTwoWall, config.room_sigma_m),
        new ceres::HuberLoss(config.huber), xi);
  }
  // Walls enter through the rooms both maps hold: the alignment stays local to the shared
  // rooms, where the two maps agree best (further walls carry each map's own drift).
  std::set<int> room_walls_local, room_walls_peer;
  for (const auto& [local_id, peer_id] : associations.rooms) {
    for (const int w : findRoom(local_rooms, local_id)->planes) room_walls_local.insert(w);
    for (const int w : findRoom(peer.rooms, peer_id)->planes) room_walls_peer.insert(w);
  }
  for (const auto& [local_id, peer_id] : associations.planes) {
    if (config.room_walls_only &&
        (!room_walls_local.count(local_id) || !room_walls_peer.count(peer_id)))
      continue;
    const PlaneLandmark* l = findPlane(local_planes, local_id);
    const PlaneLandmark* p = findPlane(peer.planes, peer_id);
    // Floor and ceiling are unbounded planes whose offsets both maps fit loosely; the height
    // between the maps is the room registration's (prior), walls give x, y and yaw.
    if (config.gravity_aligned && l->kind == PlaneKind::kHorizontal) continue;
    problem.AddResidualBlock(
        slam::PeerPlaneFactor::Create(T0, l->plane_map, extentCentre(*l), p->plane_map,
                                      l->kind == PlaneKind::kVertical,
                                      config.plane_sigma_deg * kDeg, config.plane_sigma_m),
        new ceres::HuberLoss(config.huber), xi);
  }
}

}  // namespace

Matrix6 scaledPriorCovariance(const Matrix6& covariance, const Vector3& pivot_peer,
                              const FusionConfig& config) {
  // In the frame at the pivot (the peer's map frame moved to the shared rooms), the broker's
  // registration has its own shape: translation of the rooms and rotation about them. At the peer's
  // map origin the lever arm would turn every rotational uncertainty into a translational one.
  Isometry3 T_peer_pivot = Isometry3::Identity();
  T_peer_pivot.translation() = pivot_peer;
  const Matrix6 to_pivot = adjointSE3(T_peer_pivot.inverse());
  Matrix6 c = to_pivot * (0.5 * (covariance + covariance.transpose())) * to_pivot.transpose();
  const double largest = c.diagonal().head<3>().maxCoeff();
  if (!std::isfinite(largest) || largest <= 0.0 || !c.allFinite()) {
    c = Matrix6::Identity() * config.prior_sigma_m * config.prior_sigma_m;
    c.bottomRightCorner<3, 3>() = Matrix3::Identity() * std::pow(config.prior_sigma_deg * kDeg, 2);
  } else {
    c *= config.prior_sigma_m * config.prior_sigma_m / largest;
  }
  const double floor = std::pow(config.prior_sigma_deg * kDeg, 2);
  for (int i = 3; i < 6; ++i) c(i, i) = std::max(c(i, i), floor);
  const Matrix6 from_pivot = adjointSE3(T_peer_pivot);
  return from_pivot * c * from_pivot.transpose();
}

RefinedAlignment refineAlignment(const PoseWithCovariance& prior,
                                 const std::vector<Room>& local_rooms,
                                 const std::vector<PlaneLandmark>& local_planes,
                                 const PeerMapLayer& peer, const FusionConfig& config) {
  RefinedAlignment out;
  out.T_self_peer.T = prior.T;
  out.T_self_peer.covariance = 0.5 * (prior.covariance + prior.covariance.transpose());
  const Matrix6 information = out.T_self_peer.covariance.inverse();
  const Eigen::LLT<Matrix6> llt(information);
  if (llt.info() != Eigen::Success) return out;
  const ceres::Matrix sqrt_information = llt.matrixU();  // U^T U = information

  Isometry3 T = prior.T;
  for (int round = 0; round < std::max(1, config.rounds); ++round) {
    const PeerAssociations associations = associatePeer(T, local_rooms, local_planes, peer, config);
    out.associations = associations;
    // The walls enter through shared rooms: without one there is nothing to refine with.
    if (associations.rooms.empty() && (config.room_walls_only || associations.planes.empty()))
      break;

    // xi is the right perturbation of the PRIOR; the prior factor pulls it to zero.
    double xi[6] = {0, 0, 0, 0, 0, 0};
    const Isometry3 delta = prior.T.inverse() * T;  // = (R(phi), rho)
    const Vector3 phi = logSO3(delta.linear());
    for (int i = 0; i < 3; ++i) xi[i] = delta.translation()[i], xi[i + 3] = phi[i];
    ceres::Problem problem;
    problem.AddResidualBlock(new ceres::NormalPrior(sqrt_information, ceres::Vector::Zero(6)),
                             nullptr, xi);
    addFactors(problem, xi, prior.T, associations, local_rooms, local_planes, peer, config);
    if (config.gravity_aligned) problem.SetManifold(xi, new ceres::SubsetManifold(6, {3, 4}));
    ceres::Solver::Options options;
    options.max_num_iterations = config.iterations;
    options.linear_solver_type = ceres::DENSE_QR;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (!summary.IsSolutionUsable()) return out;
    T = slam::rightPerturbed(prior.T, xi);
    out.T_self_peer.T = T;
    out.refined = true;

    ceres::Covariance::Options covariance_options;
    ceres::Covariance covariance(covariance_options);
    const std::vector<std::pair<const double*, const double*>> blocks{{xi, xi}};
    if (covariance.Compute(blocks, &problem)) {
      Matrix6 c;
      covariance.GetCovarianceBlock(xi, xi, c.data());  // symmetric: storage order is moot
      if (config.gravity_aligned) {
        // Roll and pitch were held: they keep the prior's uncertainty (and stay invertible).
        for (int i : {3, 4}) {
          c.row(i).setZero();
          c.col(i).setZero();
          c(i, i) = out.T_self_peer.covariance(i, i);
        }
      }
      if (c.allFinite()) out.T_self_peer.covariance = c;
    }
  }
  return out;
}

}  // namespace sgraphs::fusion
