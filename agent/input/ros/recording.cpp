#include "agent/input/ros/recording.hpp"

#include <filesystem>

#include "agent/input/ros/db3_reader.hpp"
#include "agent/input/ros/mcap_reader.hpp"

namespace sgraphs::input::ros {

std::unique_ptr<MessageStream> openRecording(const std::string& path, const TopicNames& topics) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw InputError(path + ": no such recording");
  const std::string ext = fs::path(path).extension().string();
  if (fs::is_directory(path) || ext == ".db3") return std::make_unique<Db3Reader>(path, topics);
  if (ext == ".mcap") return std::make_unique<McapReader>(path, topics);
  // ROS 1 bags (.bag): openRos1Bag from agent/input/ros/ros1_bag.hpp goes here.
  throw InputError(path + ": unknown recording type '" + ext + "' (expected .mcap, .db3 or a rosbag2 directory)");
}

}  // namespace sgraphs::input::ros
