// Room keyframe (paper §III-B): the union of the clouds of a room's keyframes, expressed in
// the room frame (origin at the room centre at floor height, axes parallel to the map frame)
// and voxel-downsampled. It is the input of the room descriptor and of room-to-room VGICP.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"

namespace sgraphs {

// One keyframe's scan and its pose in the map frame. The cloud is not owned: it must outlive
// the call that reads it.
struct KeyframeScan {
  Isometry3 T_map_keyframe = Isometry3::Identity();
  const PointCloud* points_keyframe = nullptr;
};

// Box in the room frame, turned by yaw_rad about z (a room's walls need not be parallel to
// the map axes); points outside it are dropped, e.g. returns through a doorway, which differ
// between robots that enter a room from different sides.
struct CropBox {
  Vector3 min_room = Vector3::Constant(-1e9);  // m, in the box axes
  Vector3 max_room = Vector3::Constant(1e9);   // m
  double yaw_rad = 0.0;                        // box axes = room axes turned by this

  bool contains(const Vector3& p_room) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    const Vector3 p_box(c * p_room.x() + s * p_room.y(), -s * p_room.x() + c * p_room.y(),
                        p_room.z());
    return (p_box.array() >= min_room.array()).all() && (p_box.array() <= max_room.array()).all();
  }
};

struct RoomKeyframeConfig {
  double voxel_m = 0.1;              // voxel edge of the downsampled room keyframe (m)
  std::optional<CropBox> crop_room;  // optional crop, room frame
};

// p_room = T_map_room^-1 * T_map_keyframe * p_keyframe for every point, cropped, then
// voxel-downsampled with common/registration's voxelDownsample (centroid per voxel).
PointCloud buildRoomKeyframe(const std::vector<KeyframeScan>& keyframes,
                             const Isometry3& T_map_room, const RoomKeyframeConfig& config = {});

}  // namespace sgraphs
