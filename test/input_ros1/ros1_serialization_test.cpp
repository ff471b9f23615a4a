// The ROS 1 decoders on bytes laid out here by the .msg definitions; the bag tests check them
// against messages written by the real sensor_msgs / nav_msgs classes.
#include "agent/input/ros/ros1_serialization.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <utility>
#include <string>
#include <vector>

#include "agent/input/ros/input_error.hpp"

namespace sgraphs::input::ros {
namespace {

class Bytes {
 public:
  template <typename T>
  Bytes& put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    data.insert(data.end(), p, p + sizeof(T));
    return *this;
  }
  Bytes& str(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    data.insert(data.end(), s.begin(), s.end());
    return *this;
  }
  Bytes& header(std::uint32_t secs, std::uint32_t nsecs, const std::string& frame) {
    return put<std::uint32_t>(7).put(secs).put(nsecs).str(frame);
  }
  std::vector<std::uint8_t> data;
};

std::vector<std::uint8_t> cloudBytes() {
  Bytes b;
  b.header(1700000012, 345678901, "velodyne").put<std::uint32_t>(1).put<std::uint32_t>(2);
  b.put<std::uint32_t>(2);
  b.str("x").put<std::uint32_t>(0).put<std::uint8_t>(PointField::kFloat32).put<std::uint32_t>(1);
  b.str("ring").put<std::uint32_t>(4).put<std::uint8_t>(PointField::kUint16).put<std::uint32_t>(1);
  b.put<std::uint8_t>(0).put<std::uint32_t>(6).put<std::uint32_t>(12);
  b.put<std::uint32_t>(12);
  b.put(1.5f).put<std::uint16_t>(3).put(-2.25f).put<std::uint16_t>(15);
  b.put<std::uint8_t>(1);
  return b.data;
}

std::vector<std::uint8_t> odometryBytes() {
  Bytes b;
  b.header(1700000001, 500, "odom").str("base_link");
  for (double v : {1.0, -2.0, 0.5, 0.0, 0.0, 0.6, 0.8}) b.put(v);
  for (int i = 0; i < 36 + 6 + 36; ++i) b.put(0.25);
  return b.data;
}

TEST(Ros1Serialization, PointCloud2FieldsInDefinitionOrder) {
  const auto bytes = cloudBytes();
  const PointCloud2 cloud = decodePointCloud2Ros1(bytes.data(), bytes.size(), "here");
  EXPECT_EQ(cloud.header.stamp.sec, 1700000012);
  EXPECT_EQ(cloud.header.stamp.nanosec, 345678901u);
  EXPECT_EQ(cloud.header.frame_id, "velodyne");
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_EQ(cloud.width, 2u);
  ASSERT_EQ(cloud.fields.size(), 2u);
  EXPECT_EQ(cloud.fields[1].name, "ring");
  EXPECT_EQ(cloud.fields[1].offset, 4u);
  EXPECT_EQ(cloud.fields[1].datatype, PointField::kUint16);
  EXPECT_EQ(cloud.fields[1].count, 1u);
  EXPECT_FALSE(cloud.is_bigendian);
  EXPECT_EQ(cloud.point_step, 6u);
  EXPECT_EQ(cloud.row_step, 12u);
  ASSERT_EQ(cloud.data.size(), 12u);
  float x = 0;
  std::memcpy(&x, cloud.data.data() + 6, sizeof(x));
  EXPECT_EQ(x, -2.25f);
  EXPECT_TRUE(cloud.is_dense);
}

TEST(Ros1Serialization, OdometryPoseSkipsCovarianceAndTwist) {
  const auto bytes = odometryBytes();
  const Odometry odometry = decodeOdometryRos1(bytes.data(), bytes.size(), "here");
  EXPECT_EQ(odometry.header.stamp.sec, 1700000001);
  EXPECT_EQ(odometry.header.stamp.nanosec, 500u);
  EXPECT_EQ(odometry.header.frame_id, "odom");
  EXPECT_EQ(odometry.child_frame_id, "base_link");
  EXPECT_EQ(odometry.position, Eigen::Vector3d(1.0, -2.0, 0.5));
  EXPECT_EQ(odometry.orientation.coeffs(), Eigen::Vector4d(0.0, 0.0, 0.6, 0.8));  // x y z w
}

// Every prefix of a valid message is an InputError naming where, never a read past the end.
TEST(Ros1Serialization, EveryTruncationIsAnInputError) {
  for (const bool is_cloud : {true, false}) {
    const auto bytes = is_cloud ? cloudBytes() : odometryBytes();
    for (std::size_t size = 0; size < bytes.size(); ++size) {
      // A copy of exactly `size` bytes, so a read past it is caught by ASan in the sanitizer run.
      const std::vector<std::uint8_t> prefix(bytes.begin(),
                                             bytes.begin() + static_cast<std::ptrdiff_t>(size));
      try {
        if (is_cloud) {
          decodePointCloud2Ros1(prefix.data(), prefix.size(), "bag.bag, topic '/points'");
        } else {
          decodeOdometryRos1(prefix.data(), prefix.size(), "bag.bag, topic '/odom'");
        }
        ADD_FAILURE() << "no error for " << size << " of " << bytes.size() << " bytes";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(is_cloud ? "topic '/points'" : "topic '/odom'"),
                  std::string::npos);
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(Ros1Serialization, LengthsLargerThanTheMessageAreRejectedBeforeAllocating) {
  auto bytes = cloudBytes();
  // The fields count sits after the header (4 + 8 + 4 + 8 bytes) and height, width.
  const std::size_t fields_at = 4 + 8 + 4 + 8 + 8;
  const std::uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(bytes.data() + fields_at, &huge, sizeof(huge));
  try {
    decodePointCloud2Ros1(bytes.data(), bytes.size(), "bag.bag, topic '/points'");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fields"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("do not fit"), std::string::npos) << e.what();
  }
}

TEST(Ros1Serialization, TrailingBytesMeanAnotherType) {
  auto bytes = odometryBytes();
  bytes.push_back(0);
  EXPECT_THROW(decodeOdometryRos1(bytes.data(), bytes.size(), "here"), InputError);
  // An Odometry is no PointCloud2: its layout runs out or leaves bytes over, never decodes.
  const auto odometry = odometryBytes();
  EXPECT_THROW(decodePointCloud2Ros1(odometry.data(), odometry.size(), "here"), InputError);
}

TEST(Ros1Serialization, StampOutOfRange) {
  Bytes b;
  b.header(1, 1000000000u, "odom").str("base_link");
  for (int i = 0; i < 7 + 36 + 6 + 36; ++i) b.put(0.0);
  try {
    decodeOdometryRos1(b.data.data(), b.data.size(), "bag.bag, topic '/odom'");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stamp"), std::string::npos) << e.what();
  }
}

// The pose is checked as in the ROS 2 decoder: a rotation and a finite position.
TEST(Ros1Serialization, OdometryWithoutARotationOrAFinitePosition) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [pose, complaint] :
       {std::pair{std::vector<double>{1, 2, 3, 0, 0, 0, 0}, "orientation is not a rotation"},
        std::pair{std::vector<double>{nan, 2, 3, 0, 0, 0, 1}, "position is not finite"}}) {
    Bytes b;
    b.header(1700000001, 0, "odom").str("base_link");
    for (double v : pose) b.put(v);
    for (int i = 0; i < 36 + 6 + 36; ++i) b.put(0.0);
    try {
      decodeOdometryRos1(b.data.data(), b.data.size(), "bag.bag, topic '/odom'");
      FAIL() << "no error for " << complaint;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(complaint), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bag.bag"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sgraphs::input::ros
