// Live ROS 2 topics read over plain Fast DDS (no ROS installation): a MessageStream of the
// PointCloud2 and Odometry messages a ROS 2 graph publishes on the DDS domain.
//
// ROS 2 on DDS: a topic "/points" is the DDS topic "rt/points", its type the rosidl DDS name
// (sensor_msgs::msg::dds_::PointCloud2_, idl/ros2/), in the default partition. Both readers are
// BEST_EFFORT and VOLATILE: a best-effort reader matches reliable and best-effort writers alike,
// a reliable one only reliable writers, and publishers of either kind are common for both topics
// (drivers publish clouds with the sensor-data profile, odometry sources either). The cloud keeps
// the sensor-data depth (5), the odometry the default one (10).
//
// Messages are converted to the plain structs in the DDS listener and queued; the queue is
// bounded per topic, and when it is full the oldest message of that topic is dropped (counted).
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "agent/input/ros/message_stream.hpp"
#include "common/dds/dds_config.hpp"

namespace sgraphs::input::ros {

struct Ros2LiveOptions {
  double wait_s = 0.0;             // for the first message (s); 0 = until stopped
  double idle_s = 10.0;            // after it, the stream ends when none arrived this long (s)
  std::size_t max_clouds = 8;      // queued clouds; beyond, the oldest is dropped
  std::size_t max_odometry = 500;  // queued odometry messages; beyond, the oldest is dropped
  // next() returns nullopt soon after this is set (it checks every kStopCheckS).
  const std::atomic<bool>* stop = nullptr;
};

// How often a waiting next() looks at the stop flag (s).
inline constexpr double kStopCheckS = 0.2;

struct Ros2LiveCounters {
  std::uint64_t clouds = 0;            // received
  std::uint64_t odometry = 0;          // received
  std::uint64_t clouds_dropped = 0;    // queue full: dropped before next() returned them
  std::uint64_t odometry_dropped = 0;
  std::uint64_t lost = 0;              // announced by the writers but never received (DDS)
  std::uint64_t publishers = 0;        // matched writers now, both topics
};

// The DDS topic of a ROS 2 topic name: "/points" and "points" -> "rt/points",
// "/robot/odom" -> "rt/robot/odom". Throws InputError naming the key for a name that is not a
// valid absolute or relative ROS 2 name (empty, "//", a trailing "/", "~", other characters).
std::string ros2DdsTopic(const std::string& ros_name, const std::string& key);

class Ros2LiveStream : public MessageStream {
 public:
  // Creates the participant (dds: domain, interfaces, transports as the fleet's) and the
  // readers. Throws InputError naming the topic when a reader cannot be created,
  // std::runtime_error when the participant cannot.
  Ros2LiveStream(const dds::DdsConfig& dds, const TopicNames& topics, const Ros2LiveOptions& options);
  ~Ros2LiveStream() override;

  // Blocks until a message arrives. nullopt once stopped, or once idle_s passed without a
  // message after the first one. Throws InputError when no message arrived within wait_s.
  std::optional<RosMessage> next() override;
  bool ready() override;
  const std::string& name() const override { return name_; }
  double duration_s() const override { return 0.0; }

  Ros2LiveCounters counters() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
  std::string name_;
};

std::unique_ptr<Ros2LiveStream> openRos2Live(const dds::DdsConfig& dds, const TopicNames& topics,
                                             const Ros2LiveOptions& options);

}  // namespace sgraphs::input::ros
