#include "agent/input/ros/ros2_live.hpp"

#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <utility>

#include "common/dds/participant.hpp"
#include "common/dds/ros2_reader.hpp"
#include "idl/ros2/ros2_messagesPubSubTypes.h"

namespace sgraphs::input::ros {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

// The one place where ROS 2 DDS samples become the plain structs.
Header fromDds(std_msgs::msg::dds_::Header_& header) {
  return {{header.stamp_().sec_(), header.stamp_().nanosec_()}, std::move(header.frame_id_())};
}

PointCloud2 fromDds(sensor_msgs::msg::dds_::PointCloud2_&& sample) {
  PointCloud2 cloud;
  cloud.header = fromDds(sample.header_());
  cloud.height = sample.height_();
  cloud.width = sample.width_();
  for (auto& field : sample.fields_()) {
    cloud.fields.push_back({std::move(field.name_()), field.offset_(), field.datatype_(), field.count_()});
  }
  cloud.is_bigendian = sample.is_bigendian_();
  cloud.point_step = sample.point_step_();
  cloud.row_step = sample.row_step_();
  cloud.data = std::move(sample.data_());
  cloud.is_dense = sample.is_dense_();
  return cloud;
}

Odometry fromDds(nav_msgs::msg::dds_::Odometry_&& sample) {
  Odometry odometry;
  odometry.header = fromDds(sample.header_());
  odometry.child_frame_id = std::move(sample.child_frame_id_());
  const auto& pose = sample.pose_().pose_();
  odometry.position = {pose.position_().x_(), pose.position_().y_(), pose.position_().z_()};
  const auto& q = pose.orientation_();
  odometry.orientation = Eigen::Quaterniond(q.w_(), q.x_(), q.y_(), q.z_());
  return odometry;
}

// ROS 2's sensor-data profile but for the depth: best effort (matches writers of either
// reliability), volatile (matches any durability), keep last `depth`.
fdds::DataReaderQos ros2ReaderQos(int depth) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  // Clouds are far larger than the generated types' preallocation assumes.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

using CloudReader = dds::Ros2Reader<sensor_msgs::msg::dds_::PointCloud2_, sensor_msgs::msg::dds_::PointCloud2_PubSubType>;
using OdometryReader = dds::Ros2Reader<nav_msgs::msg::dds_::Odometry_, nav_msgs::msg::dds_::Odometry_PubSubType>;

// A reader of one input topic: each sample, converted, goes to `push` (which only enqueues).
template <class Sample, class PubSubType>
std::unique_ptr<dds::Ros2Reader<Sample, PubSubType>> inputReader(dds::Participant& participant,
                                                                  fdds::Subscriber* subscriber,
                                                                  const std::string& topic_name, int depth,
                                                                  std::function<void(RosMessage&&)> push) {
  try {
    return std::make_unique<dds::Ros2Reader<Sample, PubSubType>>(
        participant, subscriber, topic_name, ros2ReaderQos(depth), "ROS 2 input",
        [push = std::move(push)](Sample&& sample) { push(fromDds(std::move(sample))); });
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
}

bool validRosNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '/';
}

}  // namespace

std::string ros2DdsTopic(const std::string& ros_name, const std::string& key) {
  const auto bad = [&](const std::string& why) {
    return InputError(key + ": '" + ros_name + "' is not a ROS 2 topic name (" + why + ")");
  };
  if (ros_name.empty() || ros_name == "/") throw bad("empty");
  if (ros_name.front() == '~') throw bad("private names need a node; give the full name");
  if (ros_name.back() == '/') throw bad("ends with '/'");
  if (ros_name.find("//") != std::string::npos) throw bad("'//'");
  for (std::size_t i = 0; i < ros_name.size(); ++i) {
    const char c = ros_name[i];
    if (!validRosNameChar(c)) throw bad(std::string("character '") + c + "'");
    const bool token_start = i == 0 || ros_name[i - 1] == '/';
    if (token_start && c >= '0' && c <= '9') throw bad("a name token starts with a digit");
  }
  return "rt/" + (ros_name.front() == '/' ? ros_name.substr(1) : ros_name);
}

class Ros2LiveStream::Impl {
 public:
  Impl(const dds::DdsConfig& dds, const TopicNames& topics, const Ros2LiveOptions& options)
      : options_(options),
        participant_(dds, "sgraphs-ros2-input"),
        // ROS 2 writers publish in the default partition; the participant's own subscriber
        // reads every partition, so ours has the default QoS.
        subscriber_(participant_.get()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)) {
    if (subscriber_ == nullptr) throw InputError("ROS 2 input: cannot create a DDS subscriber");
    cloud_topic_ = ros2DdsTopic(topics.cloud, "input.cloud_topic");
    cloud_ = inputReader<sensor_msgs::msg::dds_::PointCloud2_, sensor_msgs::msg::dds_::PointCloud2_PubSubType>(
        participant_, subscriber_, cloud_topic_, 5, [this](RosMessage&& m) { push(std::move(m)); });
    if (!topics.odometry.empty()) {
      odometry_topic_ = ros2DdsTopic(topics.odometry, "input.odom_topic");
      odometry_ = inputReader<nav_msgs::msg::dds_::Odometry_, nav_msgs::msg::dds_::Odometry_PubSubType>(
          participant_, subscriber_, odometry_topic_, 10, [this](RosMessage&& m) { push(std::move(m)); });
    }
  }

  ~Impl() {
    odometry_.reset();
    cloud_.reset();
    participant_.get()->delete_subscriber(subscriber_);
  }

  bool ready() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!queue_.empty() || ended_ || (options_.stop != nullptr && options_.stop->load())) return true;
    const auto now = Clock::now();
    if (last_arrival_) return std::chrono::duration<double>(now - *last_arrival_).count() >= options_.idle_s;
    return options_.wait_s > 0.0 && std::chrono::duration<double>(now - created_).count() >= options_.wait_s;
  }

  std::optional<RosMessage> next() {
    const auto check = std::chrono::duration<double>(kStopCheckS);
    std::unique_lock<std::mutex> lock(mutex_);
    while (queue_.empty()) {
      if (ended_) return std::nullopt;
      if (options_.stop != nullptr && options_.stop->load()) {
        logSummary("stopped");
        return std::nullopt;
      }
      const auto now = Clock::now();
      if (last_arrival_) {
        if (std::chrono::duration<double>(now - *last_arrival_).count() >= options_.idle_s) {
          logSummary("no message for input.ros2_idle_s");
          return std::nullopt;
        }
      } else if (options_.wait_s > 0.0 && std::chrono::duration<double>(now - created_).count() >= options_.wait_s) {
        throw InputError(fmt::format("ROS 2 input: no message on {} on domain {} within {:g} s (input.ros2_wait_s)",
                                     topicsText(), participant_.config().domain_id, options_.wait_s));
      }
      arrived_.wait_for(lock, check);
    }
    RosMessage message = std::move(queue_.front());
    queue_.pop_front();
    (std::holds_alternative<PointCloud2>(message) ? queued_clouds_ : queued_odometry_) -= 1;
    return message;
  }

  Ros2LiveCounters counters() const {
    std::lock_guard<std::mutex> lock(mutex_);
    Ros2LiveCounters c = counters_;
    c.lost = cloud_->lost() + (odometry_ ? odometry_->lost() : 0);
    c.publishers = cloud_->publishers() + (odometry_ ? odometry_->publishers() : 0);
    return c;
  }

  std::string topicsText() const {
    return odometry_topic_.empty() ? cloud_topic_ : cloud_topic_ + " or " + odometry_topic_;
  }

 private:
  // Under mutex_: the input has ended.
  void logSummary(const char* why) {
    ended_ = true;
    spdlog::info("ROS 2 input ended, {}: {} clouds and {} odometry messages received, {} and {} dropped "
                 "(queue full), {} lost on the wire",
                 why, counters_.clouds, counters_.odometry, counters_.clouds_dropped, counters_.odometry_dropped,
                 cloud_->lost() + (odometry_ ? odometry_->lost() : 0));
  }

  // Listener threads: enqueue, dropping the oldest message of the same topic when full.
  void push(RosMessage&& message) {
    const bool is_cloud = std::holds_alternative<PointCloud2>(message);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      std::size_t& queued = is_cloud ? queued_clouds_ : queued_odometry_;
      if (queued >= (is_cloud ? options_.max_clouds : options_.max_odometry)) {
        for (auto it = queue_.begin(); it != queue_.end(); ++it) {
          if (std::holds_alternative<PointCloud2>(*it) != is_cloud) continue;
          queue_.erase(it);
          queued -= 1;
          break;
        }
        const std::uint64_t dropped = ++(is_cloud ? counters_.clouds_dropped : counters_.odometry_dropped);
        if (dropped == 1 || dropped % 100 == 0) {
          spdlog::warn("ROS 2 input: the agent falls behind on {}: {} dropped so far (queue full, oldest first)",
                       is_cloud ? cloud_topic_ : odometry_topic_, dropped);
        }
      }
      queue_.push_back(std::move(message));
      queued += 1;
      (is_cloud ? counters_.clouds : counters_.odometry) += 1;
      last_arrival_ = Clock::now();
    }
    arrived_.notify_one();
  }

  Ros2LiveOptions options_;
  const Clock::time_point created_ = Clock::now();  // input.ros2_wait_s counts from here
  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<RosMessage> queue_;
  std::size_t queued_clouds_ = 0;
  std::size_t queued_odometry_ = 0;
  Ros2LiveCounters counters_;
  std::optional<Clock::time_point> last_arrival_;
  bool ended_ = false;  // stopped or idle: every later next() returns nullopt
  std::string cloud_topic_;
  std::string odometry_topic_;
  // Destroyed in reverse: readers, then the subscriber (~Impl), then the participant.
  dds::Participant participant_;
  fdds::Subscriber* subscriber_ = nullptr;
  std::unique_ptr<CloudReader> cloud_;
  std::unique_ptr<OdometryReader> odometry_;
};

Ros2LiveStream::Ros2LiveStream(const dds::DdsConfig& dds, const TopicNames& topics, const Ros2LiveOptions& options)
    : impl_(std::make_unique<Impl>(dds, topics, options)) {
  name_ = "ROS 2 topics " + impl_->topicsText() + " on domain " + std::to_string(dds.domain_id);
}

Ros2LiveStream::~Ros2LiveStream() = default;

std::optional<RosMessage> Ros2LiveStream::next() { return impl_->next(); }
bool Ros2LiveStream::ready() { return impl_->ready(); }

Ros2LiveCounters Ros2LiveStream::counters() const { return impl_->counters(); }

std::unique_ptr<Ros2LiveStream> openRos2Live(const dds::DdsConfig& dds, const TopicNames& topics,
                                             const Ros2LiveOptions& options) {
  return std::make_unique<Ros2LiveStream>(dds, topics, options);
}

}  // namespace sgraphs::input::ros
