// A transform with its uncertainty, and the operations on it that the broker and the fusion of
// peers' maps share: inversion and composition with first-order covariance propagation, and the
// one information-weighted fusion of estimates of a transform. Conventions of geometry.hpp
// (tangent order (rho, phi), right perturbations).
#pragma once

#include <vector>

#include "common/geometry.hpp"

namespace sgraphs {

// A transform with its uncertainty: T_from_to and the covariance of the right perturbation
// T * expSE3(xi), xi = (rho, phi).
struct PoseWithCovariance {
  Isometry3 T = Isometry3::Identity();
  Matrix6 covariance = Matrix6::Identity();
};

// The same uncertainty seen from the other end: T^-1 with its right-perturbation covariance,
// (T exp(xi))^-1 = T^-1 exp(-Ad_T xi).
PoseWithCovariance inverted(const PoseWithCovariance& e);
// a * b with first-order propagation: A exp(xa) B exp(xb) = A B exp(Ad_{B^-1} xa) exp(xb).
PoseWithCovariance composed(const PoseWithCovariance& a, const PoseWithCovariance& b);

// One estimate entering a fusion, weighted by its information (which may be singular: a
// direction it does not observe has zero information).
struct WeightedPose {
  Isometry3 T = Isometry3::Identity();
  Matrix6 information = Matrix6::Identity();  // of the right perturbation (rho, phi)
};

// Information-weighted mean of estimates of one transform: one Gauss-Newton step in the tangent
// space at T_reference, xi = (sum Lambda_k)^-1 sum Lambda_k log(T_reference^-1 T_k), and
// T = T_reference exp(xi) with covariance (sum Lambda_k)^-1. `ridge` (a fraction of the largest
// diagonal entry of the summed information, at least 1) is added to its diagonal, so that a
// direction no estimate observes stays at the reference; 0 when every estimate is full rank.
PoseWithCovariance fusePoses(const Isometry3& T_reference, const std::vector<WeightedPose>& estimates,
                             double ridge = 0.0);
// The two-estimate case, in the tangent space at `a`; `a` unchanged if either covariance is
// not invertible.
PoseWithCovariance fused(const PoseWithCovariance& a, const PoseWithCovariance& b);

}  // namespace sgraphs
