#include "broker/room_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_room.hpp"

namespace sgraphs::broker {
namespace {

TEST(RoomGeometry, RoundTripIsWithinHalfAStep) {
  const PointCloud points = test::sampleRoom(test::officeRoom(), 0.1);
  const CompactRoomCloud cloud = encodeRoomCloud(points, 0.01);
  EXPECT_EQ(wireBytes(cloud), 4 + 6 * points.size());
  const RoomCloudDecode decoded = decodeRoomCloud(cloud, 1 << 20);
  ASSERT_TRUE(decoded.ok) << decoded.reason;
  ASSERT_EQ(decoded.points_room.size(), points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    EXPECT_LE((decoded.points_room[i] - points[i]).cwiseAbs().maxCoeff(), 0.005 + 1e-6);
  }
}

TEST(RoomGeometry, BadSamplesAreRejectedWithAReason) {
  const CompactRoomCloud cloud = encodeRoomCloud(test::sampleRoom(test::officeRoom(), 0.1), 0.01);
  EXPECT_EQ(decodeRoomCloud(cloud, wireBytes(cloud) - 1).reason, "geometry_too_large");
  CompactRoomCloud ragged = cloud;
  ragged.xyz.pop_back();
  EXPECT_EQ(decodeRoomCloud(ragged, 1 << 20).reason, "geometry_size");
  CompactRoomCloud nan = cloud;
  nan.resolution_m = std::nanf("");
  EXPECT_EQ(decodeRoomCloud(nan, 1 << 20).reason, "geometry_non_finite");
  CompactRoomCloud zero = cloud;
  zero.resolution_m = 0.0f;
  EXPECT_EQ(decodeRoomCloud(zero, 1 << 20).reason, "geometry_range");
  EXPECT_EQ(decodeRoomCloud(CompactRoomCloud{}, 1 << 20).reason, "geometry_size");
}

TEST(RoomGeometry, PointsOutOfRangeAreDropped) {
  const CompactRoomCloud cloud =
      encodeRoomCloud({Vector3(1.0, 2.0, 0.5), Vector3(400.0, 0.0, 0.0)}, 0.01);
  EXPECT_EQ(cloud.xyz.size(), 3u);
}

}  // namespace
}  // namespace sgraphs::broker
