#include "common/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace sgraphs {

Plane transformPlane(const Isometry3& T_i_j, const Plane& plane_j) {
  Plane plane_i;
  plane_i.n = T_i_j.linear() * plane_j.n;
  plane_i.d = plane_j.d - plane_i.n.dot(T_i_j.translation());
  return plane_i;
}

bool normalisePlane(Plane& plane) {
  const double norm = plane.n.norm();
  if (!std::isfinite(norm) || norm < 1e-12) return false;
  plane.n /= norm;
  plane.d /= norm;
  return true;
}

Matrix3 skew(const Vector3& v) {
  Matrix3 S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

Matrix3 expSO3(const Vector3& phi) {
  const double theta = phi.norm();
  if (theta < 1e-10) return Matrix3::Identity() + skew(phi);
  return Eigen::AngleAxisd(theta, phi / theta).toRotationMatrix();
}

Vector3 logSO3(const Matrix3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

namespace {
// Left Jacobian of SO(3), J(phi), and its inverse.
Matrix3 leftJacobian(const Vector3& phi) {
  const double theta = phi.norm();
  const Matrix3 W = skew(phi);
  if (theta < 1e-8) return Matrix3::Identity() + 0.5 * W;
  const double t2 = theta * theta;
  return Matrix3::Identity() + (1.0 - std::cos(theta)) / t2 * W +
         (theta - std::sin(theta)) / (t2 * theta) * W * W;
}

Matrix3 leftJacobianInverse(const Vector3& phi) {
  const double theta = phi.norm();
  const Matrix3 W = skew(phi);
  if (theta < 1e-8) return Matrix3::Identity() - 0.5 * W;
  const double t2 = theta * theta;
  const double c = 1.0 / t2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  return Matrix3::Identity() - 0.5 * W + c * W * W;
}
}  // namespace

Isometry3 expSE3(const Vector6& xi) {
  const Vector3 rho = xi.head<3>();
  const Vector3 phi = xi.tail<3>();
  Isometry3 T = Isometry3::Identity();
  T.linear() = expSO3(phi);
  T.translation() = leftJacobian(phi) * rho;
  return T;
}

Vector6 logSE3(const Isometry3& T) {
  Vector6 xi;
  const Vector3 phi = logSO3(T.linear());
  xi.tail<3>() = phi;
  xi.head<3>() = leftJacobianInverse(phi) * T.translation();
  return xi;
}

Matrix6 adjointSE3(const Isometry3& T) {
  Matrix6 ad = Matrix6::Zero();
  const Matrix3 R = T.linear();
  ad.topLeftCorner<3, 3>() = R;
  ad.topRightCorner<3, 3>() = skew(T.translation()) * R;
  ad.bottomRightCorner<3, 3>() = R;
  return ad;
}

Isometry3 makePose(double x, double y, double z, double yaw) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  T.translation() = Vector3(x, y, z);
  return T;
}

double yawOf(const Isometry3& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

double wrapAngle(double angle) {
  angle = std::fmod(angle + M_PI, 2.0 * M_PI);
  if (angle <= 0.0) angle += 2.0 * M_PI;
  return angle - M_PI;
}

Isometry3 orthonormalised(const Isometry3& T) {
  Isometry3 out = Isometry3::Identity();
  out.linear() = Eigen::Quaterniond(T.linear()).normalized().toRotationMatrix();
  out.translation() = T.translation();
  return out;
}

double rotationAngle(const Matrix3& R) {
  const double c = std::clamp((R.trace() - 1.0) * 0.5, -1.0, 1.0);
  return std::acos(c);
}

}  // namespace sgraphs
