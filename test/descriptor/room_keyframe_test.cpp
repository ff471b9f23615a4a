#include "common/descriptor/room_keyframe.hpp"

#include <gtest/gtest.h>

namespace sgraphs {
namespace {

TEST(RoomKeyframe, PointsLandInTheRoomFrame) {
  // One point 2 m ahead of a keyframe at (5, 3) facing +y: it is at (5, 5) in the map.
  const PointCloud points_keyframe{Vector3(2.0, 0.0, 0.5)};
  const Isometry3 T_map_keyframe = makePose(5.0, 3.0, 0.0, M_PI / 2);
  const Isometry3 T_map_room = makePose(4.0, 4.0, 0.0, 0.0);
  const PointCloud points_room =
      buildRoomKeyframe({{T_map_keyframe, &points_keyframe}}, T_map_room, {0.0, std::nullopt});
  ASSERT_EQ(points_room.size(), 1u);
  EXPECT_NEAR((points_room[0] - Vector3(1.0, 1.0, 0.5)).norm(), 0.0, 1e-12);
}

TEST(RoomKeyframe, UnionIsCroppedAndDownsampled) {
  // Two keyframes seeing the same 1 m x 1 m patch densely: the union voxelised at 0.1 m
  // holds one point per voxel, and the crop removes what is outside the box.
  PointCloud patch_map;
  for (double x = 0.0; x < 1.0; x += 0.01) {
    for (double y = 0.0; y < 1.0; y += 0.01) patch_map.emplace_back(x + 0.005, y + 0.005, 0.05);
  }
  const Isometry3 T_map_kf1 = makePose(-1.0, 0.0, 0.0, 0.3);
  const Isometry3 T_map_kf2 = makePose(2.0, 1.0, 0.0, -1.2);
  PointCloud kf1, kf2;
  for (const auto& p : patch_map) {
    kf1.push_back(T_map_kf1.inverse() * p);
    kf2.push_back(T_map_kf2.inverse() * p);
  }
  RoomKeyframeConfig config;
  config.voxel_m = 0.1;
  const PointCloud all = buildRoomKeyframe({{T_map_kf1, &kf1}, {T_map_kf2, &kf2}},
                                           Isometry3::Identity(), config);
  EXPECT_EQ(all.size(), 100u);
  config.crop_room = CropBox{Vector3(-1.0, -1.0, -1.0), Vector3(0.5, 1.0, 1.0)};
  const PointCloud cropped = buildRoomKeyframe({{T_map_kf1, &kf1}, {T_map_kf2, &kf2}},
                                               Isometry3::Identity(), config);
  EXPECT_EQ(cropped.size(), 50u);
  for (const auto& p : cropped) EXPECT_LE(p.x(), 0.5);
}

TEST(RoomKeyframe, CropBoxTurnsWithTheRoomWalls) {
  // A 2 m x 1 m box turned by 30 degrees: points along its long axis are in up to 1 m,
  // points across it only up to 0.5 m.
  const double yaw = M_PI / 6;
  const CropBox box{Vector3(-1.0, -0.5, -1.0), Vector3(1.0, 0.5, 1.0), yaw};
  const Vector3 along(std::cos(yaw), std::sin(yaw), 0.0), across(-std::sin(yaw), std::cos(yaw), 0.0);
  EXPECT_TRUE(box.contains(0.9 * along));
  EXPECT_FALSE(box.contains(1.1 * along));
  EXPECT_TRUE(box.contains(0.4 * across));
  EXPECT_FALSE(box.contains(0.6 * across));
  EXPECT_FALSE(box.contains(Vector3(0.0, 0.0, 1.5)));
}

}  // namespace
}  // namespace sgraphs
