// SE(3) and plane conventions of DESIGN §4.
//
// T_a_b maps points from frame b to frame a: p_a = T_a_b * p_b.
// A plane pi = (n, d) has unit normal n and satisfies n.x + d = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace sgraphs {

using Isometry3 = Eigen::Isometry3d;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct Plane {
  Vector3 n = Vector3::UnitX();  // unit normal
  double d = 0.0;                // offset: n.x + d = 0

  double signedDistance(const Vector3& x) const { return n.dot(x) + d; }
};

// Plane expressed in frame j, re-expressed in frame i (paper eq. 5):
// n_i = R n_j, d_i = d_j - n_i^T t, with T_i_j = (R, t).
Plane transformPlane(const Isometry3& T_i_j, const Plane& plane_j);

// Normalises (n, d) so that |n| = 1; returns false if n is degenerate.
bool normalisePlane(Plane& plane);

// Skew-symmetric matrix [v]x, so that skew(a) * b = a x b.
Matrix3 skew(const Vector3& v);

// Exponential and logarithm of SO(3) and SE(3). Tangent order is (rho, phi): translation
// part first, rotation part last, as in Barfoot's "State Estimation for Robotics".
Matrix3 expSO3(const Vector3& phi);
Vector3 logSO3(const Matrix3& R);
Isometry3 expSE3(const Vector6& xi);
Vector6 logSE3(const Isometry3& T);
// Adjoint of T in (rho, phi) order: T expSE3(xi) T^-1 = expSE3(Ad_T xi).
Matrix6 adjointSE3(const Isometry3& T);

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
// T = T_reference exp(xi) with covariance (sum Lambda_k)^-1. A tiny ridge keeps a direction
// no estimate observes at the reference.
PoseWithCovariance fusePoses(const Isometry3& T_reference, const std::vector<WeightedPose>& estimates);
// The two-estimate case, in the tangent space at `a`; `a` unchanged if either covariance is
// not invertible.
PoseWithCovariance fused(const PoseWithCovariance& a, const PoseWithCovariance& b);

// Planar helpers for gravity-aligned frames.
Isometry3 makePose(double x, double y, double z, double yaw);
double yawOf(const Isometry3& T);
double wrapAngle(double angle);  // to (-pi, pi]

// Rotation angle of R (radians, [0, pi]) and translation norm of T: the usual error metrics.
double rotationAngle(const Matrix3& R);
inline double translationNorm(const Isometry3& T) { return T.translation().norm(); }

}  // namespace sgraphs
