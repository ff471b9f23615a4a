#include "sim/eval/trajectory_error.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

namespace sgraphs::eval {

Isometry3 umeyamaRigid(const std::vector<Vector3>& src, const std::vector<Vector3>& dst) {
  Isometry3 T = Isometry3::Identity();
  if (src.empty() || src.size() != dst.size()) return T;
  const double n = static_cast<double>(src.size());
  Vector3 mu_s = Vector3::Zero(), mu_d = Vector3::Zero();
  for (size_t i = 0; i < src.size(); ++i) mu_s += src[i], mu_d += dst[i];
  mu_s /= n;
  mu_d /= n;
  Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();  // cross-covariance of dst and src
  for (size_t i = 0; i < src.size(); ++i) sigma += (dst[i] - mu_d) * (src[i] - mu_s).transpose();
  sigma /= n;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  T.linear() = svd.matrixU() * S * svd.matrixV().transpose();
  T.translation() = mu_d - T.linear() * mu_s;
  return T;
}

AteResult absoluteTrajectoryError(const std::vector<sim::TumPose>& estimate,
                                  const std::vector<sim::TumPose>& ground_truth, double max_dt_s) {
  AteResult result;
  std::vector<sim::TumPose> gt = ground_truth;
  std::sort(gt.begin(), gt.end(),
            [](const sim::TumPose& a, const sim::TumPose& b) { return a.stamp_s < b.stamp_s; });
  std::vector<Vector3> src, dst;
  for (const sim::TumPose& e : estimate) {
    auto it = std::lower_bound(gt.begin(), gt.end(), e.stamp_s,
                               [](const sim::TumPose& p, double t) { return p.stamp_s < t; });
    const sim::TumPose* best = nullptr;
    if (it != gt.end()) best = &*it;
    if (it != gt.begin() &&
        (!best || std::abs((it - 1)->stamp_s - e.stamp_s) < std::abs(best->stamp_s - e.stamp_s)))
      best = &*(it - 1);
    if (!best || std::abs(best->stamp_s - e.stamp_s) > max_dt_s) continue;
    src.push_back(e.pose.translation());
    dst.push_back(best->pose.translation());
  }
  result.associated = static_cast<int>(src.size());
  if (src.size() < 3) return result;
  result.T_gt_estimate = umeyamaRigid(src, dst);
  double sq = 0.0;
  for (size_t i = 0; i < src.size(); ++i) {
    const double e = (result.T_gt_estimate * src[i] - dst[i]).norm();
    sq += e * e;
    result.max_m = std::max(result.max_m, e);
  }
  result.rmse_m = std::sqrt(sq / static_cast<double>(src.size()));
  result.ok = true;
  return result;
}

}  // namespace sgraphs::eval
