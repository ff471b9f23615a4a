// ROS 1 recordings (.bag format 2.0, plain or with bz2 / lz4 chunks) as a MessageStream, read with
// Debian's rosbag_storage (librosbag-storage-dev). Only this reader's library sees ROS 1 headers.
#pragma once

#include <memory>
#include <string>

#include "agent/input/ros/message_stream.hpp"

namespace sgraphs::input::ros {

// Opens the bag and checks the topics: `topics.cloud` must be in it as sensor_msgs/PointCloud2,
// `topics.odometry` (unless empty) as nav_msgs/Odometry, by datatype and md5sum. The stream
// yields both topics' messages in the bag's record-time order. Throws InputError naming the file
// (and the topic) and what is wrong: not a bag, truncated, damaged (ros1_bag_structure.hpp) or
// unindexed, a topic not in the bag (the message lists those present), a topic of another type,
// a message that does not decode. duration_s() is the span of the two topics' record times.
std::unique_ptr<MessageStream> openRos1Bag(const std::string& path, const TopicNames& topics);

}  // namespace sgraphs::input::ros
