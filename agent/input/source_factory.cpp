#include "agent/input/source_factory.hpp"

#include "agent/input/ros/recording.hpp"
#include "agent/input/ros/ros_source.hpp"
#include "sim/sensor_sources.hpp"

namespace sgraphs::input {

namespace {

// R = Rz(yaw) Ry(pitch) Rx(roll), as the config documents it.
Isometry3 toIsometry(const agent::ExtrinsicSection& e) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(e.yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(e.pitch, Vector3::UnitY()) *
                Eigen::AngleAxisd(e.roll, Vector3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vector3(e.x, e.y, e.z);
  return T;
}

std::unique_ptr<SensorSource> makeBagSource(const agent::InputSection& input) {
  ros::RosSourceOptions options;
  options.topics.cloud = input.cloud_topic;
  if (input.odometry == "wheel") options.topics.odometry = input.odom_topic;
  options.T_base_lidar = toIsometry(input.T_base_lidar);
  options.robot = input.robot;
  return std::make_unique<ros::RosSource>(ros::openRecording(input.path, options.topics), options);
}

}  // namespace

std::unique_ptr<SensorSource> makeSensorSource(const agent::InputSection& input) {
  if (input.type == "sim") return sim::makeSimSource(input.scenario, input.seed, input.robot);
  if (input.type == "dataset") return sim::makeDatasetSource(input.path);
  if (input.type == "bag") return makeBagSource(input);
  return nullptr;
}

}  // namespace sgraphs::input
