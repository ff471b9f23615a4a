// VGICP: voxelized generalized ICP (Koide et al., "Voxelized GICP for Fast and Accurate 3D
// Point Cloud Registration", ICRA 2021), Levenberg-Marquardt on SE(3).
//
// Cost (paper eq. 7, one Gaussian per voxel):
//   E(T) = sum_i sum_{v in N(T p_i)} d_iv^T (C_v + R C_i R^T)^-1 d_iv,   d_iv = mu_v - T p_i
// where N(x) is the voxel holding x (and optionally its face or full neighbourhood), mu_v and
// C_v the voxel's mean point and mean covariance, p_i and C_i a source point and covariance.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"
#include "common/registration/gaussian_voxel_map.hpp"

namespace sgraphs {

// Which target voxels a source point is compared with. With the coarse-to-fine defaults the
// wider neighbourhoods are no more accurate on the LiDAR pair (forward: 0.73 cm / 0.25 deg
// for kDirect1, 0.87 / 0.29 for kDirect7, 0.91 / 0.30 for kDirect27) and cost 2-5x the time;
// they matter for a single coarse stage, where they widen the basin.
enum class VoxelSearch {
  kDirect1,   // its own voxel only (fastest; the VGICP default)
  kDirect7,   // plus the 6 face neighbours
  kDirect27,  // the full 3x3x3 block (widest basin, slowest)
};

struct RegistrationSettings {
  // Preprocessing, used by align() only (alignVGICP takes prepared inputs).
  double downsampling_resolution_m = 0.25;  // voxel for centroid downsampling; <= 0: none
  int num_neighbors = 20;                   // k for per-point covariances
  // Target Gaussians. The fine voxel sets the accuracy (near the downsampling resolution, a
  // voxel holds about one point and VGICP approaches GICP's accuracy); the coarse stage
  // widens the basin of convergence (±0.5 m, ±10° on the LiDAR pair) before it. Both are
  // read by buildVoxelMaps() and align(); alignVGICP() uses the resolution of the map given.
  double voxel_resolution_m = 0.25;        // fine (final) voxel size (m)
  double coarse_voxel_resolution_m = 1.0;  // first stage (m); <= voxel_resolution_m: none
  VoxelSearch voxel_search = VoxelSearch::kDirect1;
  // Optimiser.
  int max_iterations = 64;         // outer LM iterations (linearisations)
  int max_inner_iterations = 10;   // damping increases tried per outer iteration
  double lambda = 1e-4;            // initial LM damping (added to the Hessian's diagonal)
  double rotation_eps_rad = 2e-3;  // converged when the update's rotation is below this ...
  double translation_eps_m = 5e-4;  // ... and its translation below this
  // Correspondences farther than this (|mu_v - T p_i|, m) are dropped. The voxel lookup
  // already bounds them by about the voxel diagonal; this tightens it if wanted.
  double max_correspondence_distance_m = std::numeric_limits<double>::infinity();
  int num_threads = 1;  // OpenMP threads for the cost reduction and covariances
  // Solve x, y, z and yaw only: the guess's roll and pitch are kept. For frames that share the
  // gravity direction (gravity-aligned odometry), where a tilt fitted to a few metres of
  // geometry is noise that a lever arm turns into metres of error far away.
  bool gravity_aligned = false;
};

struct RegistrationResult {
  Isometry3 T_target_source = Isometry3::Identity();
  bool converged = false;  // the last update was below both epsilons
  int iterations = 0;      // outer LM iterations run
  // Source points with at least one voxel correspondence at the final pose.
  std::size_t num_inliers = 0;
  // Gauss-Newton Hessian J^T W J and gradient J^T W e at the final pose, in the tangent of
  // T_target_source (right perturbation, (rho, phi) order as expSE3): the information of the
  // estimate. The covariances are regularised to a fixed, unit-free shape, so H is relative
  // information: scale it (e.g. by the expected residual variance) before using H^-1 as a
  // metric covariance.
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Vector6 b = Vector6::Zero();
  double error = 0.0;  // E(T) at the final pose (sum of Mahalanobis terms)
  // Mean Mahalanobis term per correspondence at the final pose: E(T) / #correspondences.
  // Dimensionless. On the real LiDAR pair with the defaults: 0.25 at convergence, 0.4 at
  // 5 cm off, 0.8 at 10 cm, 1.6 at 20 cm. A voxel bounds each residual, so far-off poses
  // score low again on the few points that still land in a voxel: judge a match by fitness
  // (the broker's d_t) together with inlier_ratio, which falls monotonically (0.57 there,
  // 0.52 at 10 cm, 0.25 at 50 cm).
  double fitness = std::numeric_limits<double>::infinity();
  double inlier_ratio = 0.0;  // num_inliers / number of source points
};

// Registers source (points and their covariances, frame "source") onto the target Gaussians,
// from T_target_source_guess. Never throws: empty or mismatched inputs give a result with
// converged = false and num_inliers = 0. The map is only read: several alignments may use
// one map concurrently. max_iterations = 0 scores the guess without moving it.
RegistrationResult alignVGICP(const GaussianVoxelMap& target, const PointCloud& source,
                              const std::vector<Matrix3>& source_covariances,
                              const Isometry3& T_target_source_guess,
                              const RegistrationSettings& settings);

// Coarse to fine: target_levels ordered from coarse to fine, each stage starting from the
// previous estimate. The result is the last stage's (its H, fitness, inliers), with the
// iterations of all stages summed.
RegistrationResult alignVGICP(const std::vector<GaussianVoxelMap>& target_levels,
                              const PointCloud& source,
                              const std::vector<Matrix3>& source_covariances,
                              const Isometry3& T_target_source_guess,
                              const RegistrationSettings& settings);

// A cloud ready for registration: downsampled points and their covariances.
struct PreparedCloud {
  PointCloud points;
  std::vector<Matrix3> covariances;
};
PreparedCloud prepareCloud(const PointCloud& points, const RegistrationSettings& settings);

// The target Gaussians of every stage (coarse first, then voxel_resolution_m).
std::vector<GaussianVoxelMap> buildVoxelMaps(const PreparedCloud& target,
                                             const RegistrationSettings& settings);

// Convenience: downsampling, covariances and the target voxel maps, then coarse-to-fine
// alignVGICP.
RegistrationResult align(const PointCloud& target_points, const PointCloud& source_points,
                         const Isometry3& T_target_source_guess,
                         const RegistrationSettings& settings);

}  // namespace sgraphs
