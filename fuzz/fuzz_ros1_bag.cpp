// The ROS 1 inputs (agent/input/ros/ros1_*): the ROS 1 serialisation of PointCloud2 and Odometry,
// and bag files played through RosSource (the layout check, then Debian's rosbag_storage).
// Input and findings: fuzz/ros_input_fuzzing.hpp.
#include "agent/input/ros/ros1_bag.hpp"
#include "agent/input/ros/ros1_serialization.hpp"
#include "fuzz/ros_input_fuzzing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::input::ros;
  static const sgraphs::fuzz::ScratchFile scratch("sgraphs_fuzz_ros1_bag", ".bag");
  return sgraphs::fuzz::fuzzRosInput(data, size, scratch, {decodePointCloud2Ros1, decodeOdometryRos1, openRos1Bag});
}
