#include "agent/slam/peer_alignment.hpp"

#include <ceres/ceres.h>
#include <ceres/normal_prior.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "agent/slam/plane_mapper.hpp"

namespace sgraphs::slam {

namespace {

constexpr double kDeg = M_PI / 180.0;

// T(xi) = T0 * (R(phi), rho): the right perturbation of DESIGN's covariances, xi = (rho, phi).
template <typename T>
void perturbed(const Isometry3& T0, const T* xi, Eigen::Matrix<T, 3, 3>& R, Eigen::Matrix<T, 3, 1>& t) {
  T r[9];
  ceres::AngleAxisToRotationMatrix(xi + 3, r);  // column-major, as Eigen's default
  const Eigen::Matrix<T, 3, 3> R0 = T0.linear().cast<T>();
  R = R0 * Eigen::Map<const Eigen::Matrix<T, 3, 3>>(r);
  t = T0.translation().cast<T>() + R0 * Eigen::Map<const Eigen::Matrix<T, 3, 1>>(xi);
}

Isometry3 applyPerturbation(const Isometry3& T0, const double* xi) {
  Eigen::Matrix3d R;
  Vector3 t;
  perturbed(T0, xi, R, t);
  Isometry3 T = Isometry3::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

// Same room in both maps: centres agree in XY (a corridor: only across its axis).
struct RoomFactor {
  RoomFactor(const Isometry3& T0, const Vector3& local_centre, const Vector3& peer_centre,
             const Eigen::Vector2d& across, bool corridor, double sigma)
      : T0(T0), local(local_centre), peer(peer_centre), across(across), corridor(corridor),
        sigma(sigma) {}
  template <typename T>
  bool operator()(const T* xi, T* residual) const {
    Eigen::Matrix<T, 3, 3> R;
    Eigen::Matrix<T, 3, 1> t;
    perturbed(T0, xi, R, t);
    const Eigen::Matrix<T, 3, 1> e = local.cast<T>() - (R * peer.cast<T>() + t);
    if (corridor) {
      residual[0] = (e.x() * across.x() + e.y() * across.y()) / sigma;
      residual[1] = T(0.0);
    } else {
      residual[0] = e.x() / sigma;
      residual[1] = e.y() / sigma;
    }
    return true;
  }
  Isometry3 T0;
  Vector3 local, peer;
  Eigen::Vector2d across;
  bool corridor;
  double sigma;
};

// Same wall in both maps: the peer's plane through T has our normal and passes through our
// wall's extent centre.
struct PlaneFactor {
  PlaneFactor(const Isometry3& T0, const Plane& local, const Vector3& local_point, const Plane& peer,
              bool vertical, double sigma_angle, double sigma_distance)
      : T0(T0), local(local), point(local_point), peer(peer), vertical(vertical), sigma_angle(sigma_angle),
        sigma_distance(sigma_distance) {}
  template <typename T>
  bool operator()(const T* xi, T* residual) const {
    Eigen::Matrix<T, 3, 3> R;
    Eigen::Matrix<T, 3, 1> t;
    perturbed(T0, xi, R, t);
    const Eigen::Matrix<T, 3, 1> n = R * peer.n.cast<T>();  // eq. 5: n_i = R n_j
    const T d = T(peer.d) - n.dot(t);                          //       d_i = d_j - n_i^T t
    const Eigen::Matrix<T, 3, 1> dn = n - local.n.cast<T>();
    for (int i = 0; i < 3; ++i) residual[i] = dn[i] / sigma_angle;
    if (vertical) residual[2] = T(0.0);  // a wall's tilt is the local map's, not the alignment's
    residual[3] = (n.dot(point.cast<T>()) + d) / sigma_distance;
    return true;
  }
  Isometry3 T0;
  Plane local;
  Vector3 point;
  Plane peer;
  bool vertical;
  double sigma_angle, sigma_distance;
};

Vector3 extentCentre(const PlaneLandmark& plane) {
  if (plane.kind == PlaneKind::kVertical && !plane.segments_map.empty()) {
    Vector3 sum = Vector3::Zero();
    for (const auto& s : plane.segments_map) sum += s.a + s.b;
    return sum / (2.0 * plane.segments_map.size());
  }
  return 0.5 * (plane.min_map + plane.max_map);
}

// Greedy one-to-one matching of scored pairs (lowest score first).
std::vector<std::pair<int, int>> oneToOne(std::vector<std::tuple<double, int, int>> scored) {
  std::sort(scored.begin(), scored.end());
  std::map<int, bool> used_local, used_peer;
  std::vector<std::pair<int, int>> out;
  for (const auto& [score, local, peer] : scored) {
    if (used_local[local] || used_peer[peer]) continue;
    used_local[local] = used_peer[peer] = true;
    out.emplace_back(local, peer);
  }
  return out;
}

const Room* findRoom(const std::vector<Room>& rooms, int id) {
  for (const auto& r : rooms) if (r.id == id) return &r;
  return nullptr;
}

const PlaneLandmark* findPlane(const std::vector<PlaneLandmark>& planes, int id) {
  for (const auto& p : planes) if (p.id == id) return &p;
  return nullptr;
}

// Whether a peer four-wall room's first wall pair (through R) faces our room's second pair.
// Without the walls' normals, the map axes decide.
bool pairsSwapped(const Matrix3& R, const Room& local, const std::vector<PlaneLandmark>& local_planes,
                  const Room& peer, const std::vector<PlaneLandmark>& peer_planes) {
  const PlaneLandmark* local_first = findPlane(local_planes, local.planes[0]);
  const PlaneLandmark* peer_first = findPlane(peer_planes, peer.planes[0]);
  if (local_first && peer_first) {
    return std::abs(local_first->plane_map.n.dot(R * peer_first->plane_map.n)) < std::cos(M_PI / 4.0);
  }
  return std::abs(R(1, 0)) > std::abs(R(0, 0));
}

}  // namespace

Room transformedRoom(const Isometry3& T_self_peer, const Room& room) {
  Room out = room;
  out.centre_map = T_self_peer * room.centre_map;  // room axes stay the map's
  out.axis_map = T_self_peer.linear() * room.axis_map;
  return out;
}

PlaneLandmark transformedPlane(const Isometry3& T_self_peer, const PlaneLandmark& plane) {
  PlaneLandmark out = plane;
  out.plane_map = transformPlane(T_self_peer, plane.plane_map);
  for (auto& s : out.segments_map) s = Segment{T_self_peer * s.a, T_self_peer * s.b};
  const Vector3 a = T_self_peer * plane.min_map, b = T_self_peer * plane.max_map;
  out.min_map = a.cwiseMin(b);
  out.max_map = a.cwiseMax(b);
  return out;
}

Matrix6 scaledPriorCovariance(const Matrix6& covariance, const PeerAlignmentConfig& config) {
  Matrix6 c = 0.5 * (covariance + covariance.transpose());
  const double largest = c.diagonal().head<3>().maxCoeff();
  if (!std::isfinite(largest) || largest <= 0.0 || !c.allFinite()) {
    c = Matrix6::Identity() * config.prior_sigma_m * config.prior_sigma_m;
    c.bottomRightCorner<3, 3>() = Matrix3::Identity() * std::pow(config.prior_sigma_deg * kDeg, 2);
  } else {
    c *= config.prior_sigma_m * config.prior_sigma_m / largest;
  }
  const double floor = std::pow(config.prior_sigma_deg * kDeg, 2);
  for (int i = 3; i < 6; ++i) c(i, i) = std::max(c(i, i), floor);
  return c;
}

PeerAssociations associatePeer(const Isometry3& T_self_peer, const std::vector<Room>& local_rooms,
                               const std::vector<PlaneLandmark>& local_planes,
                               const PeerMapLayer& peer, const PeerAlignmentConfig& config) {
  PeerAssociations out;
  std::vector<std::tuple<double, int, int>> rooms;
  for (const auto& raw : peer.rooms) {
    const Room p = transformedRoom(T_self_peer, raw);
    const Vector3& centre = p.centre_map;
    for (const auto& l : local_rooms) {
      if (l.kind != p.kind) continue;
      const double distance = (l.centre_map - centre).head<2>().norm();
      if (distance >= config.room_distance_m) continue;
      if (l.kind == RoomKind::kFourWall) {
        // Each map orders a room's wall pairs by its own x axis: the pairs swap when the
        // peer's first pair faces our second one.
        const bool swapped = pairsSwapped(T_self_peer.linear(), l, local_planes, p, peer.planes);
        const double length = swapped ? p.width_m : p.length_m, width = swapped ? p.length_m : p.width_m;
        if (std::abs(length - l.length_m) > config.room_size_m || std::abs(width - l.width_m) > config.room_size_m)
          continue;
      } else if (std::abs(l.axis_map.dot(p.axis_map)) < std::cos(config.plane_angle_deg * kDeg)) {
        continue;
      }
      rooms.emplace_back(distance, l.id, p.id);
    }
  }
  out.rooms = oneToOne(std::move(rooms));

  std::vector<std::tuple<double, int, int>> planes;
  const double cos_gate = std::cos(config.plane_angle_deg * kDeg);
  for (const auto& raw : peer.planes) {
    if (!raw.active()) continue;
    const PlaneLandmark p = transformedPlane(T_self_peer, raw);
    const Vector3 centre = extentCentre(p);
    for (const auto& l : local_planes) {
      if (!l.active() || l.kind != p.kind || l.plane_map.n.dot(p.plane_map.n) < cos_gate) continue;
      const double distance = std::abs(l.plane_map.signedDistance(centre));
      if (distance >= config.plane_distance_m) continue;
      if (l.kind == PlaneKind::kVertical &&
          wallOverlap(l.plane_map, l.segments_map, p.segments_map, 0.0) < config.plane_overlap_m)
        continue;
      planes.emplace_back(distance, l.id, p.id);
    }
  }
  out.planes = oneToOne(std::move(planes));
  return out;
}

RefinedAlignment refineAlignment(const Isometry3& prior_T_self_peer, const Matrix6& prior_covariance,
                                 const std::vector<Room>& local_rooms,
                                 const std::vector<PlaneLandmark>& local_planes,
                                 const PeerMapLayer& peer, const PeerAlignmentConfig& config) {
  RefinedAlignment out;
  out.T_self_peer = prior_T_self_peer;
  out.covariance = 0.5 * (prior_covariance + prior_covariance.transpose());
  const Matrix6 information = out.covariance.inverse();
  const Eigen::LLT<Matrix6> llt(information);
  if (llt.info() != Eigen::Success) return out;
  const ceres::Matrix sqrt_information = llt.matrixU();  // U^T U = information

  Isometry3 T = prior_T_self_peer;
  for (int round = 0; round < std::max(1, config.rounds); ++round) {
    const PeerAssociations associations = associatePeer(T, local_rooms, local_planes, peer, config);
    out.associations = associations;
    // The walls enter through shared rooms: without one there is nothing to refine with.
    if (associations.rooms.empty() && (config.room_walls_only || associations.planes.empty())) break;

    // xi is the right perturbation of the PRIOR; the prior factor pulls it to zero.
    double xi[6] = {0, 0, 0, 0, 0, 0};
    const Isometry3 delta = prior_T_self_peer.inverse() * T;  // = (R(phi), rho)
    const Vector3 phi = logSO3(delta.linear());
    for (int i = 0; i < 3; ++i) xi[i] = delta.translation()[i], xi[i + 3] = phi[i];
    ceres::Problem problem;
    problem.AddResidualBlock(new ceres::NormalPrior(sqrt_information, ceres::Vector::Zero(6)), nullptr, xi);
    for (const auto& [local_id, peer_id] : associations.rooms) {
      const Room* l = findRoom(local_rooms, local_id);
      const Room* p = findRoom(peer.rooms, peer_id);
      const Eigen::Vector2d across(-l->axis_map.y(), l->axis_map.x());
      auto* cost = new ceres::AutoDiffCostFunction<RoomFactor, 2, 6>(
          new RoomFactor(prior_T_self_peer, l->centre_map, p->centre_map, across.normalized(),
                         l->kind == RoomKind::kTwoWall, config.room_sigma_m));
      problem.AddResidualBlock(cost, new ceres::HuberLoss(config.huber), xi);
    }
    // Walls enter through the rooms both maps hold: the alignment stays local to the shared
    // rooms, where the two maps agree best (further walls carry each map's own drift).
    std::set<int> room_walls_local, room_walls_peer;
    for (const auto& [local_id, peer_id] : associations.rooms) {
      for (const int w : findRoom(local_rooms, local_id)->planes) room_walls_local.insert(w);
      for (const int w : findRoom(peer.rooms, peer_id)->planes) room_walls_peer.insert(w);
    }
    for (const auto& [local_id, peer_id] : associations.planes) {
      if (config.room_walls_only && (!room_walls_local.count(local_id) || !room_walls_peer.count(peer_id))) continue;
      const PlaneLandmark* l = findPlane(local_planes, local_id);
      const PlaneLandmark* p = findPlane(peer.planes, peer_id);
      // Floor and ceiling are unbounded planes whose offsets both maps fit loosely; the height
      // between the maps is the room registration's (prior), walls give x, y and yaw.
      if (config.gravity_aligned && l->kind == PlaneKind::kHorizontal) continue;
      auto* cost = new ceres::AutoDiffCostFunction<PlaneFactor, 4, 6>(
          new PlaneFactor(prior_T_self_peer, l->plane_map, extentCentre(*l), p->plane_map,
                          l->kind == PlaneKind::kVertical, config.plane_sigma_deg * kDeg, config.plane_sigma_m));
      problem.AddResidualBlock(cost, new ceres::HuberLoss(config.huber), xi);
    }
    if (config.gravity_aligned) problem.SetManifold(xi, new ceres::SubsetManifold(6, {3, 4}));
    ceres::Solver::Options options;
    options.max_num_iterations = 20;
    options.linear_solver_type = ceres::DENSE_QR;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (!summary.IsSolutionUsable()) return out;
    T = applyPerturbation(prior_T_self_peer, xi);
    out.T_self_peer = T;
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
          c(i, i) = out.covariance(i, i);
        }
      }
      if (c.allFinite()) out.covariance = c;
    }
  }
  return out;
}

}  // namespace sgraphs::slam
