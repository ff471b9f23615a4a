// The fields of sensor_msgs/PointCloud2 and nav_msgs/Odometry after their header, in the order
// both ROS serialisations write them (ROS 2 CDR in cdr.cpp, ROS 1 in ros1_serialization.cpp):
// the two differ only in how a primitive, a string and a sequence length are laid out, which
// their Reader knows. A Reader has value<T>(field), string(field), arrayLength(min_element_bytes,
// field), bytes(out, field), skipDoubles(n, field) and a [[noreturn]] fail(what).
// Used by those two files only.
#pragma once

#include <cstdint>
#include <string>

#include "agent/input/ros/ros_messages.hpp"

namespace sgraphs::input::ros {

template <typename Reader>
void readPointCloud2Fields(Reader& in, PointCloud2& cloud) {
  cloud.height = in.template value<std::uint32_t>("height");
  cloud.width = in.template value<std::uint32_t>("width");
  // A PointField is at least a name length, offset, datatype and count: 13 bytes.
  cloud.fields.resize(in.arrayLength(13, "fields"));
  for (auto& field : cloud.fields) {
    field.name = in.string("fields.name");
    field.offset = in.template value<std::uint32_t>("fields.offset");
    field.datatype = in.template value<std::uint8_t>("fields.datatype");
    field.count = in.template value<std::uint32_t>("fields.count");
  }
  cloud.is_bigendian = in.template value<std::uint8_t>("is_bigendian") != 0;
  cloud.point_step = in.template value<std::uint32_t>("point_step");
  cloud.row_step = in.template value<std::uint32_t>("row_step");
  in.bytes(cloud.data, "data");
  cloud.is_dense = in.template value<std::uint8_t>("is_dense") != 0;
}

// The pose is checked: a finite position and a quaternion of norm near 1 (then normalised).
// The covariances and the twist are skipped (checked to be present).
template <typename Reader>
void readOdometryFields(Reader& in, Odometry& odometry) {
  odometry.child_frame_id = in.string("child_frame_id");
  const double px = in.template value<double>("pose.pose.position.x");
  const double py = in.template value<double>("pose.pose.position.y");
  const double pz = in.template value<double>("pose.pose.position.z");
  odometry.position = {px, py, pz};
  const double qx = in.template value<double>("pose.pose.orientation.x");
  const double qy = in.template value<double>("pose.pose.orientation.y");
  const double qz = in.template value<double>("pose.pose.orientation.z");
  const double qw = in.template value<double>("pose.pose.orientation.w");
  odometry.orientation = Eigen::Quaterniond(qw, qx, qy, qz);
  in.skipDoubles(36, "pose.covariance");
  in.skipDoubles(6, "twist.twist");
  in.skipDoubles(36, "twist.covariance");
  const double norm = odometry.orientation.norm();
  if (!(norm > 0.5 && norm < 2.0)) {
    in.fail("pose.pose.orientation is not a rotation (|q| = " + std::to_string(norm) + ")");
  }
  odometry.orientation.normalize();
  if (!odometry.position.allFinite()) in.fail("pose.pose.position is not finite");
}

}  // namespace sgraphs::input::ros
