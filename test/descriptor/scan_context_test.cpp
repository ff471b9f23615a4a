#include "common/descriptor/scan_context.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "common/descriptor/room_keyframe.hpp"
#include "synthetic_room.hpp"

namespace sgraphs {
namespace {

// The acceptance threshold used by the broker's default config.
constexpr double kThreshold = 0.13;

ScanContextConfig roomConfig() { return ScanContextConfig{}; }  // the broker's defaults

ScanContext describe(const PointCloud& points_room) {
  RoomKeyframeConfig kf;
  kf.voxel_m = 0.1;
  const PointCloud keyframe = buildRoomKeyframe({{Isometry3::Identity(), &points_room}},
                                                Isometry3::Identity(), kf);
  return ScanContext::fromPoints(keyframe, roomConfig());
}

TEST(ScanContext, KeysAreRowAndColumnMeans) {
  const ScanContext sc = describe(test::sampleRoom(test::officeRoom()));
  ASSERT_EQ(sc.rings(), 20);
  ASSERT_EQ(sc.sectors(), 60);
  EXPECT_NEAR(sc.ringKey()(3), sc.cells().row(3).mean(), 1e-12);
  EXPECT_NEAR(sc.sectorKey()(7), sc.cells().col(7).mean(), 1e-12);
  EXPECT_GT(sc.cells().maxCoeff(), 0.0);
}

class ScanContextYaw : public ::testing::TestWithParam<double> {};

// b is the room seen from a frame rotated by yaw: points_b = Rz(yaw) points_a, so
// R_a_b = Rz(-yaw) and distance(a, b) must report -yaw (and distance(b, a) +yaw).
TEST_P(ScanContextYaw, RotatedRoomMatchesWithTheRightShift) {
  const double yaw_deg = GetParam();
  const double yaw = yaw_deg * M_PI / 180.0;
  const PointCloud points_a = test::sampleRoom(test::officeRoom());
  const PointCloud points_b = test::transformCloud(makePose(0, 0, 0, yaw), points_a);
  const ScanContext a = describe(points_a);
  const ScanContext b = describe(points_b);
  const double sector = a.sectorWidthRad();

  const ScanContextMatch forward = distance(a, b);
  EXPECT_LT(forward.distance, kThreshold) << "yaw " << yaw_deg;
  EXPECT_LE(std::abs(wrapAngle(forward.yaw_rad + yaw)), sector + 1e-9) << "yaw " << yaw_deg;

  const ScanContextMatch inverse = distance(b, a);
  EXPECT_LT(inverse.distance, kThreshold);
  EXPECT_LE(std::abs(wrapAngle(inverse.yaw_rad - yaw)), sector + 1e-9);

  // Near the sector-key guess: the sector key of a rectangle is 180-degree ambiguous, so the
  // local search may land on the flipped yaw, never elsewhere and never better than the
  // full search.
  const ScanContextMatch local = distance(a, b, 3);
  EXPECT_GE(local.distance, forward.distance - 1e-12);
  const double local_error = std::abs(wrapAngle(local.yaw_rad + yaw));
  EXPECT_TRUE(local_error <= sector + 1e-9 || std::abs(local_error - M_PI) <= sector + 1e-9)
      << local_error;
}

INSTANTIATE_TEST_SUITE_P(AnyYaw, ScanContextYaw,
                         ::testing::Values(0.0, 3.0, 17.0, 45.0, 90.0, 133.0, 180.0, -61.0,
                                           -90.0, -150.0, 271.0));

TEST(ScanContext, SmallOffsetOfTheRoomCentreStillMatches) {
  const PointCloud points_a = test::sampleRoom(test::officeRoom());
  const ScanContext a = describe(points_a);
  for (const Vector3& offset : {Vector3(0.05, 0.0, 0.0), Vector3(-0.03, 0.04, 0.0),
                               Vector3(0.0, -0.08, 0.02)}) {
    const ScanContext b = describe(test::transformCloud(
        Isometry3(Eigen::Translation3d(offset)), points_a));
    const ScanContextMatch m = distance(a, b);
    std::printf("offset %.2f %.2f %.2f: distance %.3f\n", offset.x(), offset.y(), offset.z(),
                m.distance);
    EXPECT_LT(m.distance, kThreshold) << offset.transpose();
    // The half turn of a rectangle is a close second (see below); off-centre, it may win.
    // The broker tries both yaws, so the yaw must be one of the two, within one sector.
    const double yaw_error = std::abs(m.yaw_rad);
    EXPECT_TRUE(yaw_error <= a.sectorWidthRad() + 1e-9 ||
                std::abs(yaw_error - M_PI) <= a.sectorWidthRad() + 1e-9)
        << yaw_error;
  }
}

TEST(ScanContext, DifferentRoomsAreFartherThanTheThreshold) {
  const std::vector<test::RoomSpec> rooms = {test::officeRoom(6.0, 4.0), test::officeRoom(4.0, 3.0),
                                             test::officeRoom(9.0, 6.0), test::officeRoom(10.0, 2.0)};
  std::vector<ScanContext> descriptors;
  for (const auto& spec : rooms) descriptors.push_back(describe(test::sampleRoom(spec)));
  for (size_t i = 0; i < rooms.size(); ++i) {
    for (size_t j = i + 1; j < rooms.size(); ++j) {
      const double d = distance(descriptors[i], descriptors[j]).distance;
      std::printf("synthetic rooms %zu vs %zu: distance %.3f\n", i, j, d);
      EXPECT_GT(d, kThreshold) << i << " " << j;
    }
  }
}

// Under a ceiling seen everywhere, max heights only show the room's footprint: a rectangle
// then matches itself rotated by 180 degrees too. This is why the broker tries several yaw
// hypotheses and lets VGICP and consistency decide.
TEST(ScanContext, ARectangleUnderItsCeilingIsHalfTurnAmbiguous) {
  const ScanContext a = describe(test::sampleRoom(test::officeRoom(6.0, 4.0, true)));
  const ScanContextMatch m = distance(a, a);
  EXPECT_LT(m.distance, 1e-9);
  EXPECT_EQ(m.shift, 0);
  EXPECT_LT(distanceAtShift(a, a, a.sectors() / 2).distance, 0.5 * kThreshold);
  EXPECT_GT(distanceAtShift(a, a, a.sectors() / 4).distance, kThreshold);
}

TEST(ScanContext, NoComparableColumnsIsDistanceOneNotNaN) {
  const ScanContext a = describe(test::sampleRoom(test::officeRoom()));
  const ScanContext empty = ScanContext::fromPoints({}, roomConfig());
  const ScanContextMatch m = distance(a, empty);
  EXPECT_EQ(m.valid_columns, 0);
  EXPECT_EQ(m.distance, 1.0);
  // Different grids are not comparable either.
  ScanContextConfig coarse = roomConfig();
  coarse.sectors = 30;
  EXPECT_EQ(distance(a, ScanContext::fromPoints(test::sampleRoom(test::officeRoom()), coarse))
                .distance,
            1.0);
}

}  // namespace
}  // namespace sgraphs
