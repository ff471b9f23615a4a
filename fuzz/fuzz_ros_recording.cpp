// The ROS 2 recording inputs (agent/input/ros): CDR messages, PointCloud2 layouts and MCAP files
// played through RosSource. Input and findings: fuzz/ros_input_fuzzing.hpp.
#include <memory>

#include "agent/input/ros/cdr.hpp"
#include "agent/input/ros/mcap_reader.hpp"
#include "fuzz/ros_input_fuzzing.hpp"

namespace {

std::unique_ptr<sgraphs::input::ros::MessageStream> openMcap(const std::string& path,
                                                             const sgraphs::input::ros::TopicNames& topics) {
  return std::make_unique<sgraphs::input::ros::McapReader>(path, topics);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::input::ros;
  static const sgraphs::fuzz::ScratchFile scratch("sgraphs_fuzz_ros_recording", ".mcap");
  return sgraphs::fuzz::fuzzRosInput(data, size, scratch, {decodePointCloud2Cdr, decodeOdometryCdr, openMcap});
}
