// ROS 2 CDR decoding of PointCloud2 and Odometry: both byte orders, and every truncation of a
// message is an InputError (never a crash or a huge allocation).
#include "agent/input/ros/cdr.hpp"

#include <gtest/gtest.h>

#include "agent/input/ros/input_error.hpp"
#include "test/input/ros_fixtures.hpp"

namespace sgraphs::input::ros {
namespace {

class ByteOrder : public ::testing::TestWithParam<bool> {};

TEST_P(ByteOrder, PointCloud2RoundTrips) {
  PointCloud2 c = test::xyzCloud({{1, 2, 3}, {-4, 5.5f, 6}}, 1700000123.456789);
  c.header.frame_id = "os_sensor";  // a length that makes the fields unaligned
  const test::Bytes bytes = test::serialise(c, GetParam());
  const PointCloud2 d = decodePointCloud2Cdr(bytes.data(), bytes.size(), "t");
  EXPECT_EQ(d.header.stamp.sec, c.header.stamp.sec);
  EXPECT_EQ(d.header.stamp.nanosec, c.header.stamp.nanosec);
  EXPECT_EQ(d.header.frame_id, "os_sensor");
  EXPECT_EQ(d.width, 2u);
  EXPECT_EQ(d.height, 1u);
  ASSERT_EQ(d.fields.size(), 4u);
  EXPECT_EQ(d.fields[3].name, "t");
  EXPECT_EQ(d.fields[3].offset, 12u);
  EXPECT_EQ(d.fields[3].datatype, PointField::kUint32);
  EXPECT_EQ(d.point_step, 16u);
  EXPECT_EQ(d.row_step, 32u);
  EXPECT_EQ(d.data, c.data);
  EXPECT_FALSE(d.is_dense);
}

TEST_P(ByteOrder, OdometryRoundTrips) {
  const Odometry o = test::odometryAt(12.5, {1.25, -2.5, 0.75}, 0.3);
  const test::Bytes bytes = test::serialise(o, GetParam());
  const Odometry d = decodeOdometryCdr(bytes.data(), bytes.size(), "t");
  EXPECT_EQ(d.header.frame_id, "odom");
  EXPECT_EQ(d.child_frame_id, "base_link");
  EXPECT_EQ(d.header.stamp.sec, 12);
  EXPECT_EQ(d.header.stamp.nanosec, 500'000'000u);
  EXPECT_TRUE(d.position.isApprox(o.position, 1e-15));
  EXPECT_TRUE(d.orientation.isApprox(o.orientation, 1e-15));
}

INSTANTIATE_TEST_SUITE_P(Cdr, ByteOrder, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "BigEndian" : "LittleEndian"; });

TEST(Cdr, EveryTruncationIsAnInputError) {
  const test::Bytes cloud = test::serialise(test::xyzCloud({{1, 2, 3}, {4, 5, 6}}, 1.0));
  for (std::size_t n = 0; n < cloud.size(); ++n) {
    EXPECT_THROW(decodePointCloud2Cdr(cloud.data(), n, "t"), InputError) << n << " bytes";
  }
  const test::Bytes odometry = test::serialise(test::odometryAt(1.0, {1, 2, 3}, 0.1));
  for (std::size_t n = 0; n < odometry.size(); ++n) {
    EXPECT_THROW(decodeOdometryCdr(odometry.data(), n, "t"), InputError) << n << " bytes";
  }
}

TEST(Cdr, AbsurdLengthsAndUnknownEncapsulation) {
  PointCloud2 c = test::xyzCloud({{1, 2, 3}}, 1.0);
  test::Bytes bytes = test::serialise(c);
  // The frame_id length (bytes 12..15) claims 4 GB.
  test::Bytes huge = bytes;
  huge[12] = huge[13] = huge[14] = huge[15] = 0xFF;
  try {
    decodePointCloud2Cdr(huge.data(), huge.size(), "rec.db3 topic /points");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rec.db3 topic /points: sensor_msgs/msg/PointCloud2"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("header.frame_id"), std::string::npos) << e.what();
  }
  test::Bytes xcdr2 = bytes;
  xcdr2[1] = 0x07;
  EXPECT_THROW(decodePointCloud2Cdr(xcdr2.data(), xcdr2.size(), "t"), InputError);
}

}  // namespace
}  // namespace sgraphs::input::ros
