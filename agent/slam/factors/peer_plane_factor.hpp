// Peer-plane factor: one wall held by both our map and a peer's, constraining T_self_peer.
//
// The variable is the right perturbation xi of T_self_peer around T0 (right_perturbation.hpp).
// The peer's plane (n_p, d_p) goes through T(xi) = (R, t) into our frame (paper eq. 5):
//   n = R n_p,   d = d_p - n^T t.
// It must have our normal n_l and pass through p_l, the centre of our wall's extent:
//   r = ( (n - n_l) / sigma_angle ;  (n . p_l + d) / sigma_distance )         (4 residuals).
// For a vertical wall the z component of the normal error is zeroed: a wall's tilt is each
// map's own estimate, not the alignment's.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>

#include "agent/slam/factors/right_perturbation.hpp"

namespace sgraphs::slam {

class PeerPlaneFactor {
 public:
  PeerPlaneFactor(const Isometry3& T0, const Plane& local, const Vector3& local_point, const Plane& peer,
                  bool vertical, double sigma_angle_rad, double sigma_distance_m)
      : T0_(T0), local_(local), point_(local_point), peer_(peer), vertical_(vertical),
        inv_sigma_angle_(1.0 / sigma_angle_rad), inv_sigma_distance_(1.0 / sigma_distance_m) {}

  template <typename T>
  bool operator()(const T* xi, T* residual) const {
    Eigen::Matrix<T, 3, 3> R;
    Eigen::Matrix<T, 3, 1> t;
    rightPerturbed(T0_, xi, R, t);
    const Eigen::Matrix<T, 3, 1> n = R * peer_.n.cast<T>();
    const T d = T(peer_.d) - n.dot(t);
    const Eigen::Matrix<T, 3, 1> dn = n - local_.n.cast<T>();
    for (int i = 0; i < 3; ++i) residual[i] = dn[i] * inv_sigma_angle_;
    if (vertical_) residual[2] = T(0.0);
    residual[3] = (n.dot(point_.cast<T>()) + d) * inv_sigma_distance_;
    return true;
  }

  static ceres::CostFunction* Create(const Isometry3& T0, const Plane& local, const Vector3& local_point,
                                     const Plane& peer, bool vertical, double sigma_angle_rad,
                                     double sigma_distance_m) {
    return new ceres::AutoDiffCostFunction<PeerPlaneFactor, 4, 6>(new PeerPlaneFactor(
        T0, local, local_point, peer, vertical, sigma_angle_rad, sigma_distance_m));
  }

 private:
  Isometry3 T0_;
  Plane local_;
  Vector3 point_;
  Plane peer_;
  bool vertical_;
  double inv_sigma_angle_, inv_sigma_distance_;
};

}  // namespace sgraphs::slam
