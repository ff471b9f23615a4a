#include "common/registration/vgicp.hpp"

#include <algorithm>
#include <cstdint>

#include <Eigen/Cholesky>

#include "common/registration/covariance.hpp"
#include "common/registration/voxel_grid.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sgraphs {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

// The quadratic model of E around a pose, summed over correspondences.
struct Linearisation {
  Matrix6 H = Matrix6::Zero();
  Vector6 b = Vector6::Zero();
  double error = 0.0;
  std::size_t num_correspondences = 0;  // (point, voxel) pairs
  std::size_t num_inliers = 0;          // points with at least one pair

  void add(const Linearisation& other) {
    H += other.H;
    b += other.b;
    error += other.error;
    num_correspondences += other.num_correspondences;
    num_inliers += other.num_inliers;
  }
};

std::vector<Eigen::Vector3i> searchOffsets(VoxelSearch search) {
  std::vector<Eigen::Vector3i> offsets{Eigen::Vector3i::Zero()};
  if (search == VoxelSearch::kDirect7) {
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) offsets.push_back(sign * Eigen::Vector3i::Unit(axis));
    }
  } else if (search == VoxelSearch::kDirect27) {
    for (int x = -1; x <= 1; ++x) {
      for (int y = -1; y <= 1; ++y) {
        for (int z = -1; z <= 1; ++z) {
          if (x != 0 || y != 0 || z != 0) offsets.emplace_back(x, y, z);
        }
      }
    }
  }
  return offsets;
}

class VgicpCost {
 public:
  VgicpCost(const GaussianVoxelMap& target, const PointCloud& source,
            const std::vector<Matrix3>& source_covariances, const RegistrationSettings& settings)
      : target_(target),
        source_(source),
        source_covariances_(source_covariances),
        offsets_(searchOffsets(settings.voxel_search)),
        max_sq_distance_(settings.max_correspondence_distance_m *
                         settings.max_correspondence_distance_m),
        num_threads_(std::max(settings.num_threads, 1)) {}

  // Residual d = mu_v - T p with the right perturbation T exp(xi), xi = (rho, phi):
  //   T exp(xi) p ~ R p + t + R rho - R [p]x phi   =>   J = dd/dxi = [-R, R [p]x].
  // The dependence of the weight (C_v + R C_i R^T)^-1 on R is neglected, as in GICP.
  // Also records the correspondences, so that error() can score trial poses on the same set.
  Linearisation linearise(const Isometry3& T_target_source) {
    const Matrix3 R = T_target_source.linear();
    const std::size_t num_offsets = offsets_.size();
    const auto n = static_cast<std::int64_t>(source_.size());
    correspondences_.resize(source_.size() * num_offsets);
    std::vector<Linearisation> partial(static_cast<std::size_t>(num_threads_));

#pragma omp parallel num_threads(num_threads_)
    {
      Linearisation local;  // per thread, so that threads never share cache lines
#pragma omp for schedule(guided, 64) nowait
      for (std::int64_t i = 0; i < n; ++i) {
        const Vector3& p_source = source_[i];
        const Vector3 p_target = T_target_source * p_source;
        const Eigen::Vector3i cell = voxelCoordinates(p_target, target_.inverseResolution());
        const Matrix3 RCR = R * source_covariances_[i] * R.transpose();
        const Matrix3 S = skew(p_source);

        std::int32_t* slots = &correspondences_[static_cast<std::size_t>(i) * num_offsets];
        bool matched = false;
        for (std::size_t k = 0; k < num_offsets; ++k) {
          slots[k] = -1;
          const Eigen::Vector3i c = cell + offsets_[k];
          const auto key = packVoxelKey(c.x(), c.y(), c.z());
          if (!key) continue;
          const std::int64_t index = target_.findIndex(*key);
          if (index < 0) continue;
          const GaussianVoxel& voxel = target_.voxels()[static_cast<std::size_t>(index)];
          const Vector3 d = voxel.mean - p_target;
          if (d.squaredNorm() > max_sq_distance_) continue;
          slots[k] = static_cast<std::int32_t>(index);

          const Matrix3 W = (voxel.covariance + RCR).inverse();
          const Vector3 Wd = W * d;
          // J^T W J and J^T W d in blocks, with A = R^T W R, g = R^T W d, S = [p]x:
          //   H = [A, -A S; S A, -S A S],   b = [-g; -S g]   (S^T = -S).
          const Matrix3 A = R.transpose() * W * R;
          const Vector3 g = R.transpose() * Wd;
          const Matrix3 AS = A * S;
          local.H.topLeftCorner<3, 3>() += A;
          local.H.topRightCorner<3, 3>() -= AS;
          local.H.bottomRightCorner<3, 3>().noalias() -= S * AS;
          local.b.head<3>() -= g;
          local.b.tail<3>().noalias() -= S * g;
          local.error += d.dot(Wd);
          ++local.num_correspondences;
          matched = true;
        }
        if (matched) ++local.num_inliers;
      }
#ifdef _OPENMP
      partial[static_cast<std::size_t>(omp_get_thread_num())] = local;
#else
      partial[0] = local;
#endif
    }

    Linearisation total;
    for (const auto& p : partial) total.add(p);
    // Only the upper blocks were accumulated; H is symmetric.
    total.H.bottomLeftCorner<3, 3>() = total.H.topRightCorner<3, 3>().transpose();
    return total;
  }

  // E at a trial pose over the correspondences of the last linearise(). Fixing them keeps
  // the LM acceptance test smooth: re-associating would let points jumping between voxels
  // (far points under a few degrees of rotation) dominate the comparison and stall LM.
  double error(const Isometry3& T_target_source) const {
    const Matrix3 R = T_target_source.linear();
    const std::size_t num_offsets = offsets_.size();
    const auto n = static_cast<std::int64_t>(source_.size());
    double total = 0.0;
#pragma omp parallel for num_threads(num_threads_) schedule(guided, 64) reduction(+ : total)
    for (std::int64_t i = 0; i < n; ++i) {
      const std::int32_t* slots = &correspondences_[static_cast<std::size_t>(i) * num_offsets];
      const Vector3 p_target = T_target_source * source_[i];
      Matrix3 RCR;
      bool have_rcr = false;
      for (std::size_t k = 0; k < num_offsets; ++k) {
        if (slots[k] < 0) continue;
        if (!have_rcr) {
          RCR = R * source_covariances_[i] * R.transpose();
          have_rcr = true;
        }
        const GaussianVoxel& voxel = target_.voxels()[static_cast<std::size_t>(slots[k])];
        const Vector3 d = voxel.mean - p_target;
        total += d.dot((voxel.covariance + RCR).inverse() * d);
      }
    }
    return total;
  }

 private:
  const GaussianVoxelMap& target_;
  const PointCloud& source_;
  const std::vector<Matrix3>& source_covariances_;
  std::vector<Eigen::Vector3i> offsets_;
  // Voxel index (or -1) per (source point, offset) from the last linearise().
  std::vector<std::int32_t> correspondences_;
  double max_sq_distance_;
  int num_threads_;
};

void fillResult(const Linearisation& lin, std::size_t num_source, RegistrationResult& result) {
  result.H = lin.H;
  result.b = lin.b;
  result.error = lin.error;
  result.num_inliers = lin.num_inliers;
  result.fitness = lin.num_correspondences > 0
                       ? lin.error / static_cast<double>(lin.num_correspondences)
                       : std::numeric_limits<double>::infinity();
  result.inlier_ratio =
      num_source > 0 ? static_cast<double>(lin.num_inliers) / static_cast<double>(num_source)
                     : 0.0;
}

}  // namespace

RegistrationResult alignVGICP(const GaussianVoxelMap& target, const PointCloud& source,
                              const std::vector<Matrix3>& source_covariances,
                              const Isometry3& T_target_source_guess,
                              const RegistrationSettings& settings) {
  RegistrationResult result;
  result.T_target_source = T_target_source_guess;
  if (target.empty() || source.empty() || source.size() != source_covariances.size()) {
    return result;
  }

  VgicpCost cost(target, source, source_covariances, settings);
  Isometry3 T = T_target_source_guess;
  Linearisation lin = cost.linearise(T);
  double lambda = settings.lambda;

  for (int iteration = 0; iteration < settings.max_iterations && lin.num_correspondences > 0;
       ++iteration) {
    result.iterations = iteration + 1;
    bool small_step = false;
    bool accepted = false;
    Matrix6 H = lin.H;
    Vector6 b = lin.b;
    if (settings.gravity_aligned) {
      // Right perturbation: a rotation about the body z stays a rotation about gravity when
      // the pose's own tilt is the guess's. Roll and pitch leave the system.
      for (int i : {3, 4}) {
        H.row(i).setZero();
        H.col(i).setZero();
        H(i, i) = 1.0;
        b(i) = 0.0;
      }
    }
    for (int inner = 0; inner < std::max(settings.max_inner_iterations, 1); ++inner) {
      const Vector6 delta = (H + lambda * Matrix6::Identity()).ldlt().solve(-b);
      small_step = delta.tail<3>().norm() < settings.rotation_eps_rad &&
                   delta.head<3>().norm() < settings.translation_eps_m;
      const Isometry3 T_candidate = T * expSE3(delta);
      if (cost.error(T_candidate) <= lin.error) {
        T = T_candidate;
        lambda = std::max(lambda * 0.1, 1e-12);
        accepted = true;
        break;
      }
      // Worse: damp more (towards a short gradient step) and retry from the same pose.
      lambda *= 10.0;
      if (small_step) break;
    }
    if (accepted) lin = cost.linearise(T);  // new correspondences at the new pose
    if (small_step) {
      result.converged = true;
      break;
    }
  }

  result.T_target_source = T;
  fillResult(lin, source.size(), result);
  return result;
}

PreparedCloud prepareCloud(const PointCloud& points, const RegistrationSettings& settings) {
  PreparedCloud prepared;
  prepared.points = voxelDownsample(points, settings.downsampling_resolution_m);
  prepared.covariances =
      estimateCovariances(prepared.points, settings.num_neighbors, settings.num_threads);
  return prepared;
}

RegistrationResult alignVGICP(const std::vector<GaussianVoxelMap>& target_levels,
                              const PointCloud& source,
                              const std::vector<Matrix3>& source_covariances,
                              const Isometry3& T_target_source_guess,
                              const RegistrationSettings& settings) {
  RegistrationResult result;
  result.T_target_source = T_target_source_guess;
  int iterations = 0;
  for (const GaussianVoxelMap& level : target_levels) {
    result = alignVGICP(level, source, source_covariances, result.T_target_source, settings);
    iterations += result.iterations;
  }
  result.iterations = iterations;
  return result;
}

std::vector<GaussianVoxelMap> buildVoxelMaps(const PreparedCloud& target,
                                             const RegistrationSettings& settings) {
  std::vector<double> resolutions;
  if (settings.coarse_voxel_resolution_m > settings.voxel_resolution_m) {
    resolutions.push_back(settings.coarse_voxel_resolution_m);
  }
  resolutions.push_back(settings.voxel_resolution_m);
  std::vector<GaussianVoxelMap> maps;
  for (double resolution : resolutions) {
    maps.emplace_back(resolution);
    maps.back().insert(target.points, target.covariances);
  }
  return maps;
}

RegistrationResult align(const PointCloud& target_points, const PointCloud& source_points,
                         const Isometry3& T_target_source_guess,
                         const RegistrationSettings& settings) {
  const PreparedCloud target = prepareCloud(target_points, settings);
  const PreparedCloud source = prepareCloud(source_points, settings);
  return alignVGICP(buildVoxelMaps(target, settings), source.points, source.covariances,
                    T_target_source_guess, settings);
}

}  // namespace sgraphs
