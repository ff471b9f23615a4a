// A stream of the two ROS messages an agent reads, decoded: what a recording reader (MCAP,
// rosbag2 sqlite3, ROS 1 bag) and the live ROS 2 subscriber each provide. RosSource turns a
// stream into SensorFrames (scans paired with odometry by stamp).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>

#include "agent/input/ros/input_error.hpp"
#include "agent/input/ros/ros_messages.hpp"

namespace sgraphs::input::ros {

using RosMessage = std::variant<PointCloud2, Odometry>;

struct TopicNames {
  std::string cloud;     // sensor_msgs/PointCloud2
  std::string odometry;  // nav_msgs/Odometry; empty = not read (LiDAR-only odometry)
};

class MessageStream {
 public:
  virtual ~MessageStream() = default;
  // The next message on either topic, in the order the source has them (a recording's log
  // time; a live subscription's arrival); nullopt at the end. Throws InputError with a message
  // that names the file or topic and what is wrong.
  virtual std::optional<RosMessage> next() = 0;
  // Whether next() returns (a message, the end or an error) without waiting; recordings are
  // always ready, live topics once a message is queued or the input has ended.
  virtual bool ready() { return true; }
  // What the stream reads, for messages: the file, or "ROS 2 topics on domain N".
  virtual const std::string& name() const = 0;
  // The length of the recording in seconds (last minus first message stamp) where the stream
  // knows it before reading; 0 when it does not (live topics).
  virtual double duration_s() const = 0;
};

}  // namespace sgraphs::input::ros
