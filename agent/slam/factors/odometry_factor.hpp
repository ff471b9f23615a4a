// Odometry factor between two keyframe poses (the keyframe layer of the S-Graph).
//
// Poses are T_map_k = (q_k, t_k): q as an Eigen quaternion [x y z w], t in metres. The
// measurement is the odometry's relative pose T_a_b = (q_ab, t_ab). The prediction is
//   q_ab^ = q_a^-1 q_b,   t_ab^ = q_a^-1 (t_b - t_a).
// The 6-D residual (translation first, like common/geometry's (rho, phi) order) is
//   r = S [ t_ab^ - t_ab ;  2 vec(q_ab^-1 q_ab^) ]
// where 2 vec(dq) is the small-angle rotation error and S the square-root information. At the
// measurement dq = identity and r = 0.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sgraphs::slam {

class OdometryFactor {
 public:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;

  OdometryFactor(const Eigen::Quaterniond& q_ab, const Eigen::Vector3d& t_ab,
                 const Matrix6& sqrt_information)
      : q_ab_(q_ab.normalized()), t_ab_(t_ab), sqrt_information_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* q_a_ptr, const T* t_a_ptr, const T* q_b_ptr, const T* t_b_ptr,
                  T* residual_ptr) const {
    Eigen::Map<const Eigen::Quaternion<T>> q_a(q_a_ptr), q_b(q_b_ptr);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_a(t_a_ptr), t_b(t_b_ptr);
    const Eigen::Quaternion<T> q_a_inv = q_a.conjugate();
    const Eigen::Quaternion<T> q_ab_hat = q_a_inv * q_b;
    const Eigen::Matrix<T, 3, 1> t_ab_hat = q_a_inv * (t_b - t_a);
    const Eigen::Quaternion<T> dq = q_ab_.template cast<T>().conjugate() * q_ab_hat;
    Eigen::Map<Eigen::Matrix<T, 6, 1>> r(residual_ptr);
    r.template head<3>() = t_ab_hat - t_ab_.template cast<T>();
    r.template tail<3>() = T(2.0) * dq.vec();
    r.applyOnTheLeft(sqrt_information_.template cast<T>());
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Quaterniond& q_ab, const Eigen::Vector3d& t_ab,
                                     const Matrix6& sqrt_information) {
    return new ceres::AutoDiffCostFunction<OdometryFactor, 6, 4, 3, 4, 3>(
        new OdometryFactor(q_ab, t_ab, sqrt_information));
  }

 private:
  Eigen::Quaterniond q_ab_;
  Eigen::Vector3d t_ab_;
  Matrix6 sqrt_information_;

 public:
  EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace sgraphs::slam
