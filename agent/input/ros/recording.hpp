// A ROS recording opened by its path: .mcap (McapReader), .db3 or a rosbag2 directory holding
// one (Db3Reader). ROS 1 .bag files are read by a reader of their own (ros1_bag.hpp).
#pragma once

#include <memory>
#include <string>

#include "agent/input/ros/message_stream.hpp"

namespace sgraphs::input::ros {

// Throws InputError naming the path when it does not exist, has an extension no reader takes,
// or its reader cannot open it.
std::unique_ptr<MessageStream> openRecording(const std::string& path, const TopicNames& topics);

}  // namespace sgraphs::input::ros
