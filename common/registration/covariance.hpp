// Per-point covariances for GICP-style registration (Segal et al. 2009; Koide et al. 2021).
#pragma once

#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs {

// Replaces the eigenvalues of a covariance by (1e-3, 1, 1), keeping its eigenvectors: the
// point is modelled as lying on a plane whose normal is the least-variance direction. Making
// all covariances the same shape (scale-free) is what keeps the Mahalanobis cost well
// conditioned whatever the sampling density.
Matrix3 regulariseToPlane(const Matrix3& covariance);

// Covariance of each point's k nearest neighbours (the point included; nanoflann kd-tree),
// regularised to a plane. With fewer than 3 points in the cloud there is no plane to fit and
// the identity is returned for each point. num_threads > 1 splits the queries with OpenMP.
std::vector<Matrix3> estimateCovariances(const PointCloud& points, int num_neighbors = 20,
                                         int num_threads = 1);

}  // namespace sgraphs
