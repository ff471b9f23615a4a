// Peer-room factor: one room held by both our map and a peer's, constraining T_self_peer.
//
// The variable is the right perturbation xi of T_self_peer around T0 (right_perturbation.hpp).
// The peer's room centre c_p (its map frame) goes through T(xi) = (R, t) into ours (paper
// eq. 4) and must land on our centre c_l in the horizontal plane (heights are the floor's):
//   e = c_l - (R c_p + t),   r = (e_x, e_y) / sigma                         (four-wall room);
// a corridor slides along its axis, so only the offset across it (unit horizontal u) counts:
//   r = (u . (e_x, e_y) / sigma, 0)                                         (two-wall room).
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>

#include "agent/slam/factors/right_perturbation.hpp"

namespace sgraphs::slam {

class PeerRoomFactor {
 public:
  PeerRoomFactor(const Isometry3& T0, const Vector3& local_centre, const Vector3& peer_centre,
                 const Eigen::Vector2d& across, bool corridor, double sigma_m)
      : T0_(T0), local_(local_centre), peer_(peer_centre), across_(across), corridor_(corridor),
        inv_sigma_(1.0 / sigma_m) {}

  template <typename T>
  bool operator()(const T* xi, T* residual) const {
    Eigen::Matrix<T, 3, 3> R;
    Eigen::Matrix<T, 3, 1> t;
    rightPerturbed(T0_, xi, R, t);
    const Eigen::Matrix<T, 3, 1> e = local_.cast<T>() - (R * peer_.cast<T>() + t);
    if (corridor_) {
      residual[0] = (e.x() * across_.x() + e.y() * across_.y()) * inv_sigma_;
      residual[1] = T(0.0);
    } else {
      residual[0] = e.x() * inv_sigma_;
      residual[1] = e.y() * inv_sigma_;
    }
    return true;
  }

  // `across`: unit horizontal direction across a corridor (ignored for four-wall rooms).
  static ceres::CostFunction* Create(const Isometry3& T0, const Vector3& local_centre,
                                     const Vector3& peer_centre, const Eigen::Vector2d& across,
                                     bool corridor, double sigma_m) {
    return new ceres::AutoDiffCostFunction<PeerRoomFactor, 2, 6>(
        new PeerRoomFactor(T0, local_centre, peer_centre, across, corridor, sigma_m));
  }

 private:
  Isometry3 T0_;
  Vector3 local_, peer_;
  Eigen::Vector2d across_;
  bool corridor_;
  double inv_sigma_;
};

}  // namespace sgraphs::slam
