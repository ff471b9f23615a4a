#include "agent/input/ros/recording.hpp"

#include <filesystem>

#include "agent/input/ros/db3_reader.hpp"
#include "agent/input/ros/mcap_reader.hpp"
#if SGRAPHS_HAVE_ROS1_BAG
#include "agent/input/ros/ros1_bag.hpp"
#endif

namespace sgraphs::input::ros {

std::unique_ptr<MessageStream> openRecording(const std::string& path, const TopicNames& topics) {
  namespace fs = std::filesystem;
  if (!fs::exists(path)) throw InputError(path + ": no such recording");
  const std::string ext = fs::path(path).extension().string();
  if (fs::is_directory(path) || ext == ".db3") return std::make_unique<Db3Reader>(path, topics);
  if (ext == ".mcap") return std::make_unique<McapReader>(path, topics);
  if (ext == ".bag") {
#if SGRAPHS_HAVE_ROS1_BAG
    return openRos1Bag(path, topics);
#else
    throw InputError(path + ": this build reads no ROS 1 bags (built without librosbag-storage-dev)");
#endif
  }
  throw InputError(path + ": unknown recording type '" + ext + "' (expected .mcap, .db3, a rosbag2 directory or .bag)");
}

}  // namespace sgraphs::input::ros
