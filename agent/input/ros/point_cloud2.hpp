// sensor_msgs/PointCloud2 -> points in the cloud's frame, with per-point times where the cloud
// has them, and intensity / ring where present.
//
// Fields are found by name ("x", "y", "z"; time: "t", then "time", then "timestamp";
// "intensity"; "ring"), with any datatype int8..float64 at the offset the message declares, in
// the message's byte order. Organised (height > 1) and unorganised clouds alike; points with a
// NaN or infinite coordinate, and points at exactly (0, 0, 0) (drivers' "no return"), are
// dropped, whatever is_dense says.
//
// Point times, in seconds after the header stamp: an integer field is nanoseconds (Ouster `t`,
// uint32), a floating-point field is seconds (Velodyne `time`, float32). A time above 1e6 s is
// absolute (seconds since the epoch) and the header stamp is subtracted from it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agent/input/ros/ros_messages.hpp"
#include "agent/input/sensor_source.hpp"

namespace sgraphs::input::ros {

struct DecodedCloud {
  TimedScan scan;                   // points (sensor frame) and time_s (empty: no time field)
  std::vector<float> intensity;     // per kept point; empty: no intensity field
  std::vector<std::uint16_t> ring;  // per kept point; empty: no ring field
  std::size_t dropped = 0;          // NaN / infinite / all-zero points
};

// Throws InputError naming `where` (file and topic) and what is wrong: no x/y/z field, a field
// that ends past point_step, an unknown datatype, data shorter than row_step * height, a
// row_step shorter than width * point_step.
DecodedCloud decodePointCloud2(const PointCloud2& cloud, const std::string& where);

// Bytes of one value of a PointField datatype; 0 for an unknown code.
std::size_t datatypeSize(std::uint8_t datatype);

}  // namespace sgraphs::input::ros
