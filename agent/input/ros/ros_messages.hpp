// The two ROS messages an agent reads, as plain structs with the fields of their ROS definitions
// (sensor_msgs/PointCloud2 with sensor_msgs/PointField, nav_msgs/Odometry; ROS 1 and ROS 2 have
// the same fields, the ROS 1 header also a seq). Every reader fills these: the ROS 2 CDR and ROS 1
// decoders of recordings, and the live DDS subscriber. What only the agent uses of Odometry is
// kept: the pose of child_frame_id in frame_id, not its covariance or twist.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sgraphs::input::ros {

struct Stamp {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  double seconds() const { return sec + nanosec * 1e-9; }
};

struct Header {
  Stamp stamp;
  std::string frame_id;
};

// sensor_msgs/PointField: datatype codes of the ROS definition.
struct PointField {
  enum Datatype : std::uint8_t {
    kInt8 = 1, kUint8 = 2, kInt16 = 3, kUint16 = 4, kInt32 = 5, kUint32 = 6, kFloat32 = 7, kFloat64 = 8
  };
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  std::uint32_t count = 1;
};

struct PointCloud2 {
  Header header;
  std::uint32_t height = 1;
  std::uint32_t width = 0;
  std::vector<PointField> fields;
  bool is_bigendian = false;
  std::uint32_t point_step = 0;
  std::uint32_t row_step = 0;
  std::vector<std::uint8_t> data;
  bool is_dense = false;
};

struct Odometry {
  Header header;
  std::string child_frame_id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // of child_frame_id in frame_id
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // (x, y, z, w) in ROS order
};

// ROS type names, as recordings and DDS spell them.
inline constexpr const char* kPointCloud2Ros2 = "sensor_msgs/msg/PointCloud2";
inline constexpr const char* kOdometryRos2 = "nav_msgs/msg/Odometry";
inline constexpr const char* kPointCloud2Ros1 = "sensor_msgs/PointCloud2";
inline constexpr const char* kOdometryRos1 = "nav_msgs/Odometry";
inline constexpr const char* kPointCloud2Dds = "sensor_msgs::msg::dds_::PointCloud2_";
inline constexpr const char* kOdometryDds = "nav_msgs::msg::dds_::Odometry_";

}  // namespace sgraphs::input::ros
