#include "common/pose_with_covariance.hpp"

#include <Eigen/LU>

#include <algorithm>

namespace sgraphs {

namespace {
Matrix6 symmetric(const Matrix6& m) { return 0.5 * (m + m.transpose()); }
}  // namespace

PoseWithCovariance inverted(const PoseWithCovariance& e) {
  const Matrix6 ad = adjointSE3(e.T);
  return {e.T.inverse(), symmetric(ad * e.covariance * ad.transpose())};
}

PoseWithCovariance composed(const PoseWithCovariance& a, const PoseWithCovariance& b) {
  const Matrix6 ad = adjointSE3(b.T.inverse());
  return {a.T * b.T, symmetric(ad * a.covariance * ad.transpose() + b.covariance)};
}

PoseWithCovariance fusePoses(const Isometry3& T_reference, const std::vector<WeightedPose>& estimates,
                             double ridge) {
  Matrix6 information = Matrix6::Zero();
  Vector6 weighted = Vector6::Zero();
  const Isometry3 reference_inverse = T_reference.inverse();
  for (const auto& e : estimates) {
    const Matrix6 info = symmetric(e.information);
    information += info;
    weighted += info * logSE3(reference_inverse * e.T);
  }
  information += ridge * std::max(1.0, information.diagonal().maxCoeff()) * Matrix6::Identity();
  const Eigen::FullPivLU<Matrix6> lu(information);
  return {T_reference * expSE3(lu.solve(weighted)), symmetric(lu.inverse())};
}

PoseWithCovariance fused(const PoseWithCovariance& a, const PoseWithCovariance& b) {
  const Matrix6 info_a = a.covariance.inverse(), info_b = b.covariance.inverse();
  if (!info_a.allFinite() || !info_b.allFinite()) return a;
  return fusePoses(a.T, {{a.T, info_a}, {b.T, info_b}});
}

}  // namespace sgraphs
