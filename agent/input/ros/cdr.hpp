// ROS 2 serialised messages (CDR, as rosbag2 and MCAP store them and DDS sends them) ->
// the message structs. The buffer starts with the 4-byte encapsulation header (0x00 0x00
// big-endian CDR, 0x00 0x01 little-endian CDR, then two option bytes); primitives are aligned to
// their size relative to the byte after that header. Field order as the ROS 2 .msg definitions:
//   std_msgs/Header:  builtin_interfaces/Time stamp (int32 sec, uint32 nanosec), string frame_id
//   sensor_msgs/PointCloud2: header, uint32 height, width, PointField[] fields (string name,
//     uint32 offset, uint8 datatype, uint32 count), bool is_bigendian, uint32 point_step,
//     row_step, uint8[] data, bool is_dense
//   nav_msgs/Odometry: header, string child_frame_id, PoseWithCovariance (Pose: Point x y z,
//     Quaternion x y z w, float64[36]), TwistWithCovariance (Twist: Vector3 linear, angular,
//     float64[36]); the twist and covariances are skipped (checked to be present).
// Every read is bounds-checked: a truncated message, an unknown encapsulation or a length that
// does not fit the buffer is an InputError naming `where`; nothing is allocated past the buffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "agent/input/ros/ros_messages.hpp"

namespace sgraphs::input::ros {

PointCloud2 decodePointCloud2Cdr(const std::uint8_t* data, std::size_t size, const std::string& where);
Odometry decodeOdometryCdr(const std::uint8_t* data, std::size_t size, const std::string& where);

}  // namespace sgraphs::input::ros
