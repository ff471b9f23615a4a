// ROS 1 serialised messages (as a .bag stores them and TCPROS sends them) -> the message structs.
// Little-endian, no alignment, no encapsulation header; strings and arrays are a uint32 length
// then the elements, fixed-size arrays only the elements. Field order as the ROS 1 .msg
// definitions:
//   std_msgs/Header:  uint32 seq, time stamp (uint32 secs, uint32 nsecs), string frame_id
//   sensor_msgs/PointCloud2: header, uint32 height, width, PointField[] fields (string name,
//     uint32 offset, uint8 datatype, uint32 count), bool is_bigendian, uint32 point_step,
//     row_step, uint8[] data, bool is_dense
//   nav_msgs/Odometry: header, string child_frame_id, PoseWithCovariance (Pose: Point x y z,
//     Quaternion x y z w, float64[36]), TwistWithCovariance (Twist: Vector3 linear, angular,
//     float64[36]); the twist and covariances are skipped (checked to be present).
// Every read is bounds-checked: a truncated message, trailing bytes or a length that does not fit
// the buffer is an InputError naming `where`; nothing is allocated past the buffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "agent/input/ros/ros_messages.hpp"

namespace sgraphs::input::ros {

// The md5sums ROS 1 computes from the two definitions above; a bag names them per connection.
inline constexpr const char* kPointCloud2Ros1Md5 = "1158d486dd51d683ce2f1be655c3c181";
inline constexpr const char* kOdometryRos1Md5 = "cd5e73d190d741a2f92e81eda573aca7";

PointCloud2 decodePointCloud2Ros1(const std::uint8_t* data, std::size_t size,
                                  const std::string& where);
Odometry decodeOdometryRos1(const std::uint8_t* data, std::size_t size, const std::string& where);

}  // namespace sgraphs::input::ros
