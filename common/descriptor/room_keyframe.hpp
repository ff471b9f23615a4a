// Room keyframe (paper §III-B): the union of the clouds of a room's keyframes, expressed in
// the room frame (origin at the room centre at floor height, axes parallel to the map frame)
// and voxel-downsampled. It is the input of the room descriptor and of room-to-room VGICP.
#pragma once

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

// Axis-aligned box in the room frame; points outside it are dropped (e.g. returns through a
// doorway, which differ between robots that enter a room from different sides).
struct CropBox {
  Vector3 min_room = Vector3::Constant(-1e9);  // m
  Vector3 max_room = Vector3::Constant(1e9);   // m

  bool contains(const Vector3& p_room) const {
    return (p_room.array() >= min_room.array()).all() && (p_room.array() <= max_room.array()).all();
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
