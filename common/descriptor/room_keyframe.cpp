#include "common/descriptor/room_keyframe.hpp"

#include "common/registration/voxel_grid.hpp"

namespace sgraphs {

PointCloud buildRoomKeyframe(const std::vector<KeyframeScan>& keyframes,
                             const Isometry3& T_map_room, const RoomKeyframeConfig& config) {
  const Isometry3 T_room_map = T_map_room.inverse();
  PointCloud points_room;
  for (const auto& kf : keyframes) {
    if (kf.points_keyframe == nullptr) continue;
    const Isometry3 T_room_keyframe = T_room_map * kf.T_map_keyframe;
    for (const auto& p_keyframe : *kf.points_keyframe) {
      const Vector3 p_room = T_room_keyframe * p_keyframe;
      if (config.crop_room && !config.crop_room->contains(p_room)) continue;
      points_room.push_back(p_room);
    }
  }
  return voxelDownsample(points_room, config.voxel_m);
}

}  // namespace sgraphs
