#include "agent/slam/keyframe_matcher.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

namespace sgraphs::slam {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// A target voxel is a piece of surface when its smallest covariance eigenvalue is below this
// fraction of the middle one (the regularised point covariances are 1e-3 : 1 : 1 on a plane).
constexpr double kPlanarEigenvalueRatio = 0.1;

RegistrationSettings registrationSettings(const KeyframeMatchingConfig& c) {
  RegistrationSettings s;
  s.downsampling_resolution_m = c.downsampling_m;
  s.voxel_resolution_m = c.voxel_m;
  s.coarse_voxel_resolution_m = c.coarse_voxel_m;
  s.max_iterations = c.max_iterations;
  // Consecutive keyframes share the gravity direction through the odometry and the gravity
  // factor; a tilt fitted to one keyframe pair would be noise.
  s.gravity_aligned = true;
  return s;
}

}  // namespace

KeyframeMatcher::KeyframeMatcher(const KeyframeMatchingConfig& config)
    : config_(config), settings_(registrationSettings(config)) {}

const KeyframeMatcher::Prepared& KeyframeMatcher::prepared(const Keyframe& keyframe) {
  for (const Prepared& p : cache_)
    if (p.keyframe == keyframe.id) return p;
  Prepared p;
  p.keyframe = keyframe.id;
  if (keyframe.points_keyframe) p.cloud = prepareCloud(*keyframe.points_keyframe, settings_);
  p.maps = buildVoxelMaps(p.cloud, settings_);
  cache_.push_back(std::move(p));
  std::sort(cache_.begin(), cache_.end(),
            [](const Prepared& a, const Prepared& b) { return a.keyframe < b.keyframe; });
  while (static_cast<int>(cache_.size()) > config_.keyframes + 1) cache_.pop_front();
  for (const Prepared& q : cache_)
    if (q.keyframe == keyframe.id) return q;
  return cache_.back();  // unreachable: the keyframe is among the newest kept
}

std::vector<RegistrationEdge> KeyframeMatcher::match(const Keyframe& keyframe,
                                                     const std::vector<Keyframe>& keyframes) {
  std::vector<RegistrationEdge> edges;
  if (!config_.enabled || config_.keyframes <= 0 || keyframe.id <= 0) return edges;
  const int first = std::max(0, keyframe.id - config_.keyframes);
  // Targets first, so that the new keyframe is cached last and the oldest target leaves.
  for (int j = keyframe.id - 1; j >= first; --j) prepared(keyframes[j]);
  const Prepared& source = prepared(keyframe);
  if (source.cloud.points.empty()) return edges;

  for (int j = keyframe.id - 1; j >= first; --j) {
    const Prepared* target = nullptr;
    for (const Prepared& p : cache_)
      if (p.keyframe == j) target = &p;
    if (!target || target->cloud.points.empty()) continue;
    const Isometry3 guess = keyframes[j].T_odom_keyframe.inverse() * keyframe.T_odom_keyframe;
    const RegistrationResult r =
        alignVGICP(target->maps, source.cloud.points, source.cloud.covariances, guess, settings_);
    if (!r.converged || r.inlier_ratio < config_.min_inlier_ratio) continue;
    const Isometry3 correction = guess.inverse() * r.T_target_source;
    const double angle = Eigen::AngleAxisd(correction.linear()).angle();
    if (correction.translation().norm() > config_.max_correction_m ||
        angle > config_.max_correction_deg * kDegToRad)
      continue;
    RegistrationEdge edge;
    edge.from = j;
    edge.to = keyframe.id;
    edge.T_from_to = orthonormalised(r.T_target_source);
    edge.sqrt_information = sqrtInformation(
        surfaceInformation(target->maps.back(), source.cloud.points, edge.T_from_to),
        edge.T_from_to, config_);
    if (!edge.sqrt_information.allFinite()) continue;
    edges.push_back(edge);
  }
  return edges;
}

Matrix6 KeyframeMatcher::surfaceInformation(const GaussianVoxelMap& target,
                                            const PointCloud& source,
                                            const Isometry3& T_target_source) {
  Matrix6 H = Matrix6::Zero();
  const Matrix3& R = T_target_source.linear();
  // Each voxel's normal, solved once for all the points that fall in it (nullopt: not planar).
  std::unordered_map<const GaussianVoxel*, std::optional<Vector3>> normals;
  for (const Vector3& p : source) {
    const Vector3 q = T_target_source * p;
    const std::optional<VoxelKey> key = voxelKeyOf(q, target.inverseResolution());
    const GaussianVoxel* voxel = key ? target.find(*key) : nullptr;
    if (!voxel || voxel->count == 0) continue;
    auto [normal, added] = normals.try_emplace(voxel);
    if (added) {
      Eigen::SelfAdjointEigenSolver<Matrix3> solver;
      solver.computeDirect(voxel->covariance);
      const Vector3 values = solver.eigenvalues();  // increasing
      if (values(0) < kPlanarEigenvalueRatio * values(1))
        normal->second = solver.eigenvectors().col(0);
    }
    if (!normal->second) continue;
    const Vector3& n = *normal->second;
    // d/d(rho, phi) of n . (T exp(rho, phi) p): n^T R [I, -[p]x].
    Eigen::Matrix<double, 1, 6> J;
    J.head<3>() = n.transpose() * R;
    J.tail<3>() = -(n.transpose() * R) * skew(p);
    H.noalias() += J.transpose() * J;
  }
  return H;
}

Matrix6 KeyframeMatcher::sqrtInformation(const Matrix6& H, const Isometry3& T_from_to,
                                         const KeyframeMatchingConfig& config) {
  // H counts each point-to-surface residual with unit variance; a point's own variance along
  // its normal makes it metric.
  const double sigma = std::max(config.point_sigma_m, 1e-4);
  Matrix6 information = H / (sigma * sigma);
  for (int i : {3, 4}) {  // roll and pitch: not solved (gravity-aligned registration)
    information.row(i).setZero();
    information.col(i).setZero();
  }
  // Right perturbation T_hat = T exp(rho, phi): the factor's translation residual is
  // R rho (in the frame of `from`), its rotation residual phi.
  Matrix6 J_inv_T = Matrix6::Identity();
  J_inv_T.topLeftCorner<3, 3>() = T_from_to.linear();
  Matrix6 residual_information = J_inv_T * information * J_inv_T.transpose();
  // Degenerate directions (Zhang, Kaess and Singh, "On Degeneracy of Optimization-based State
  // Estimation Problems", ICRA 2016): a translation the clouds observe far less than their
  // best one is only the surface normals' noise (a bare corridor, along it). It is projected
  // out, and the odometry alone decides there.
  const Eigen::SelfAdjointEigenSolver<Matrix3> translation(
      residual_information.topLeftCorner<3, 3>());
  const double best = translation.eigenvalues().maxCoeff();
  Matrix6 keep = Matrix6::Identity();
  for (int i = 0; i < 3; ++i) {
    if (translation.eigenvalues()(i) < config.min_information_ratio * best) {
      const Vector3 v = translation.eigenvectors().col(i);
      keep.topLeftCorner<3, 3>() -= v * v.transpose();
    }
  }
  residual_information = keep * residual_information * keep;
  const Eigen::SelfAdjointEigenSolver<Matrix6> solver(
      0.5 * (residual_information + residual_information.transpose()));
  const Vector6 values = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return values.asDiagonal() * solver.eigenvectors().transpose();
}

}  // namespace sgraphs::slam
