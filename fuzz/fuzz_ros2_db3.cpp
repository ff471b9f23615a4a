// The rosbag2 sqlite3 recording (agent/input/ros/db3_reader): a .db3 file played through
// RosSource, and the CDR messages it holds. Input and findings: fuzz/ros_input_fuzzing.hpp.
#include <memory>

#include "agent/input/ros/cdr.hpp"
#include "agent/input/ros/db3_reader.hpp"
#include "fuzz/ros_input_fuzzing.hpp"

namespace {

std::unique_ptr<sgraphs::input::ros::MessageStream> openDb3(const std::string& path,
                                                            const sgraphs::input::ros::TopicNames& topics) {
  return std::make_unique<sgraphs::input::ros::Db3Reader>(path, topics);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::input::ros;
  static const sgraphs::fuzz::ScratchFile scratch("sgraphs_fuzz_ros2_db3", ".db3");
  return sgraphs::fuzz::fuzzRosInput(data, size, scratch, {decodePointCloud2Cdr, decodeOdometryCdr, openDb3});
}
