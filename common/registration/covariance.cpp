#include "common/registration/covariance.hpp"

#include <nanoflann.hpp>

#include <algorithm>
#include <cstdint>

#include <Eigen/Eigenvalues>

namespace sgraphs {
namespace {

// nanoflann's dataset interface over the shared cloud type, without copying it.
struct CloudAdaptor {
  const PointCloud& points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t index, std::size_t dim) const { return points[index][dim]; }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*bbox*/) const {
    return false;  // let nanoflann compute it
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, CloudAdaptor>, CloudAdaptor, 3, std::uint32_t>;

}  // namespace

Matrix3 regulariseToPlane(const Matrix3& covariance) {
  // computeDirect is the closed-form 3x3 solver: an order of magnitude faster than the
  // iterative one, and accurate enough in double precision for 3x3 covariances.
  Eigen::SelfAdjointEigenSolver<Matrix3> solver;
  solver.computeDirect(covariance);
  const Matrix3& U = solver.eigenvectors();  // columns sorted by increasing eigenvalue
  const Vector3 values(1e-3, 1.0, 1.0);
  return U * values.asDiagonal() * U.transpose();
}

std::vector<Matrix3> estimateCovariances(const PointCloud& points, int num_neighbors,
                                         int num_threads) {
  std::vector<Matrix3> covariances(points.size(), Matrix3::Identity());
  if (points.size() < 3) return covariances;

  const CloudAdaptor adaptor{points};
  const KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(20));
  const auto k = static_cast<std::size_t>(
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(num_neighbors, 3)), 3,
                              points.size()));
  const auto n = static_cast<std::int64_t>(points.size());

#pragma omp parallel num_threads(std::max(num_threads, 1))
  {
    std::vector<std::uint32_t> indices(k);
    std::vector<double> sq_distances(k);
#pragma omp for schedule(guided, 64)
    for (std::int64_t i = 0; i < n; ++i) {
      const std::size_t found = tree.knnSearch(points[i].data(), k, indices.data(),
                                               sq_distances.data());
      if (found < 3) continue;
      Vector3 sum = Vector3::Zero();
      Matrix3 sum_outer = Matrix3::Zero();
      for (std::size_t j = 0; j < found; ++j) {
        const Vector3& q = points[indices[j]];
        sum += q;
        sum_outer.noalias() += q * q.transpose();
      }
      const double inv = 1.0 / static_cast<double>(found);
      const Vector3 mean = sum * inv;
      const Matrix3 covariance = sum_outer * inv - mean * mean.transpose();
      covariances[i] = regulariseToPlane(covariance);
    }
  }
  return covariances;
}

}  // namespace sgraphs
