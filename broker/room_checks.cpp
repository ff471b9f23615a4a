#include "broker/room_checks.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sgraphs::broker {
namespace {

constexpr double kMaxRoomSize = 200.0;  // m: nothing indoors is wider

double percentile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  return values[static_cast<std::size_t>(q * static_cast<double>(values.size() - 1))];
}

}  // namespace

bool isRigid(const Isometry3& T) {
  if (!T.matrix().allFinite()) return false;
  const Matrix3 R = T.linear();
  return (R.transpose() * R - Matrix3::Identity()).norm() < 1e-3 && R.determinant() > 0.0;
}

bool sizesCompatible(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double tolerance_m) {
  return std::abs(a.minCoeff() - b.minCoeff()) <= tolerance_m &&
         std::abs(a.maxCoeff() - b.maxCoeff()) <= tolerance_m;
}

Eigen::Vector2d extentOf(const PointCloud& points_room) {
  std::vector<double> xs, ys;
  for (const auto& p : points_room) {
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  if (xs.empty()) return Eigen::Vector2d::Zero();
  return {percentile(xs, 0.98) - percentile(xs, 0.02), percentile(ys, 0.98) - percentile(ys, 0.02)};
}

std::string checkPeerDescriptor(const PeerRoomDescriptor& d, const std::string& self_agent) {
  if (d.agent.empty()) return "descriptor_agent";
  if (d.agent == self_agent) return "descriptor_own_agent";
  if (d.room_id < 0) return "descriptor_id";
  if (d.kind != RoomKind::kTwoWall && d.kind != RoomKind::kFourWall) return "descriptor_kind";
  if (!isRigid(d.T_map_room) || !std::isfinite(d.stamp_s)) return "descriptor_pose";
  if (!d.size_m.allFinite() || (d.size_m.array() < 0.0).any() ||
      d.size_m.maxCoeff() > kMaxRoomSize) {
    return "descriptor_room_size";
  }
  return "";
}

}  // namespace sgraphs::broker
