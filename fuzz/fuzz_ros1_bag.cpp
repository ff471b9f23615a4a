// The ROS 1 inputs (agent/input/ros/ros1_*): the ROS 1 serialisation of PointCloud2 and Odometry,
// and bag files played through RosSource (the layout check, then Debian's rosbag_storage).
// Input: a mode byte (0 a serialised PointCloud2, then decoded to points; 1 a serialised
// Odometry; 2 a bag of /points and /odom), then the bytes. Bad input is an InputError; anything
// else (a crash, a sanitizer report, another exception) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "agent/input/ros/input_error.hpp"
#include "agent/input/ros/point_cloud2.hpp"
#include "agent/input/ros/ros1_bag.hpp"
#include "agent/input/ros/ros1_serialization.hpp"
#include "agent/input/ros/ros_source.hpp"

namespace {

const std::string& scratchPath() {
  // /dev/shm when there is one: the file is rewritten for every input.
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  static const std::string path = dir + "/sgraphs_fuzz_ros1_bag." + std::to_string(getpid()) + ".bag";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::input;
  if (size < 1) return 0;
  const std::uint8_t mode = data[0] % 3;
  try {
    if (mode == 0) {
      const ros::PointCloud2 cloud = ros::decodePointCloud2Ros1(data + 1, size - 1, "fuzz");
      (void)ros::decodePointCloud2(cloud, "fuzz");
    } else if (mode == 1) {
      (void)ros::decodeOdometryRos1(data + 1, size - 1, "fuzz");
    } else {
      std::FILE* f = std::fopen(scratchPath().c_str(), "wb");
      if (f == nullptr) return 0;
      std::fwrite(data + 1, 1, size - 1, f);
      std::fclose(f);
      ros::RosSourceOptions options;
      options.topics = {"/points", "/odom"};
      ros::RosSource source(ros::openRos1Bag(scratchPath(), options.topics), options);
      while (const auto frame = source.next()) (void)source.timedScan(*frame);
    }
  } catch (const InputError&) {
  }
  return 0;
}
