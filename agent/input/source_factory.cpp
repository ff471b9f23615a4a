#include "agent/input/source_factory.hpp"

#include <stdexcept>

#include <Eigen/Geometry>

#include "agent/input/ros/ros2_live.hpp"
#include "sim/sensor_sources.hpp"

// RosSource (clouds paired with odometry) comes with the recording readers; until it is built
// here, input.type ros2 is refused with a message.
#if __has_include("agent/input/ros/ros_source.hpp")
#include "agent/input/ros/ros_source.hpp"
#define SGRAPHS_HAVE_ROS_SOURCE 1
#endif

namespace sgraphs::input {

namespace {

// R = Rz(yaw) Ry(pitch) Rx(roll), as the config documents it.
[[maybe_unused]] Isometry3 toIsometry(const agent::ExtrinsicSection& e) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(e.yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(e.pitch, Vector3::UnitY()) *
                Eigen::AngleAxisd(e.roll, Vector3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vector3(e.x, e.y, e.z);
  return T;
}

std::unique_ptr<SensorSource> makeRos2Source(const agent::InputSection& input, dds::DdsConfig dds,
                                             const std::atomic<bool>* stop) {
  if (input.ros2_domain_id >= 0) dds.domain_id = input.ros2_domain_id;
  const ros::TopicNames topics{input.cloud_topic, input.odometry == "wheel" ? input.odom_topic : ""};
  ros::Ros2LiveOptions live;
  live.wait_s = input.ros2_wait_s;
  live.idle_s = input.ros2_idle_s;
  live.stop = stop;
#ifdef SGRAPHS_HAVE_ROS_SOURCE
  ros::RosSourceOptions options;
  options.topics = topics;
  options.T_base_lidar = toIsometry(input.T_base_lidar);
  options.robot = input.robot.empty() ? "ros2" : input.robot;
  return std::make_unique<ros::RosSource>(ros::openRos2Live(dds, topics, live), options);
#else
  (void)topics;
  throw std::runtime_error("input.type ros2: this build has no RosSource (agent/input/ros/ros_source.hpp)");
#endif
}

}  // namespace

std::unique_ptr<SensorSource> makeSensorSource(const agent::InputSection& input, const dds::DdsConfig& dds,
                                               const std::atomic<bool>* stop) {
  if (input.type == "sim") return sim::makeSimSource(input.scenario, input.seed, input.robot);
  if (input.type == "dataset") return sim::makeDatasetSource(input.path);
  if (input.type == "ros2") return makeRos2Source(input, dds, stop);
  return nullptr;
}

}  // namespace sgraphs::input
