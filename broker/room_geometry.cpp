#include "broker/room_geometry.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace sgraphs::broker {

CompactRoomCloud encodeRoomCloud(const PointCloud& points_room, double resolution_m) {
  CompactRoomCloud cloud;
  cloud.resolution_m = static_cast<float>(resolution_m);
  cloud.xyz.reserve(points_room.size() * 3);
  constexpr double kLimit = std::numeric_limits<std::int16_t>::max();
  for (const auto& p : points_room) {
    const Eigen::Vector3d q = (p / resolution_m).array().round();
    if (!q.allFinite() || q.cwiseAbs().maxCoeff() > kLimit) continue;
    for (int i = 0; i < 3; ++i) cloud.xyz.push_back(static_cast<std::int16_t>(q[i]));
  }
  return cloud;
}

std::size_t wireBytes(const CompactRoomCloud& cloud) {
  return sizeof(cloud.resolution_m) + cloud.xyz.size() * sizeof(std::int16_t);
}

RoomCloudDecode decodeRoomCloud(const CompactRoomCloud& cloud, std::size_t max_bytes) {
  RoomCloudDecode out;
  if (wireBytes(cloud) > max_bytes) {
    out.reason = "geometry_too_large";
  } else if (cloud.xyz.empty() || cloud.xyz.size() % 3 != 0) {
    out.reason = "geometry_size";
  } else if (!std::isfinite(cloud.resolution_m)) {
    out.reason = "geometry_non_finite";
  } else if (cloud.resolution_m <= 0.0f || cloud.resolution_m > 0.5f) {
    out.reason = "geometry_range";  // a room keyframe at > 50 cm steps validates nothing
  }
  if (!out.reason.empty()) return out;
  out.points_room.reserve(cloud.xyz.size() / 3);
  for (std::size_t i = 0; i < cloud.xyz.size(); i += 3) {
    out.points_room.emplace_back(cloud.xyz[i], cloud.xyz[i + 1], cloud.xyz[i + 2]);
    out.points_room.back() *= cloud.resolution_m;
  }
  out.ok = true;
  return out;
}

}  // namespace sgraphs::broker
