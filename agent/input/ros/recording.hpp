// A ROS recording opened by its path: .mcap (McapReader), .db3 or a rosbag2 directory holding
// one (Db3Reader), .bag (openRos1Bag, ros1_bag.hpp, in builds with librosbag-storage-dev).
#pragma once

#include <memory>
#include <string>

#include "agent/input/ros/message_stream.hpp"

namespace sgraphs::input::ros {

// Throws InputError naming the path when it does not exist, has an extension no reader takes,
// or its reader cannot open it.
std::unique_ptr<MessageStream> openRecording(const std::string& path, const TopicNames& topics);

}  // namespace sgraphs::input::ros
