// Messages are decoded by ros1_serialization.cpp from the bytes rosbag_storage hands out, not by
// instantiating the sensor_msgs / nav_msgs classes: their generated deserialisers resize a vector
// to whatever length prefix the bytes hold before checking it fits (a corrupt length means a
// multi-gigabyte allocation), and they would add two -dev packages for the same few fields. The
// library reads the records, chunks (decompressing them) and index, after
// ros1_bag_structure.cpp has checked the record layout it trusts.
#include "agent/input/ros/ros1_bag.hpp"

#include <ros/exception.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/view.h>

#include <algorithm>
#include <vector>

#include "agent/input/ros/ros1_bag_structure.hpp"
#include "agent/input/ros/ros1_serialization.hpp"

namespace sgraphs::input::ros {
namespace {

struct ExpectedTopic {
  const std::string& name;
  const char* datatype;
  const char* md5sum;
};

// Every connection (publisher) on the topic must carry the expected type.
void checkTopic(const std::string& path,
                const std::vector<const rosbag::ConnectionInfo*>& connections,
                const ExpectedTopic& expected) {
  bool found = false;
  for (const auto* connection : connections) {
    if (connection->topic != expected.name) continue;
    found = true;
    if (connection->datatype != expected.datatype) {
      throw InputError(path + ": topic '" + expected.name + "' has type " + connection->datatype +
                       ", expected " + expected.datatype);
    }
    if (connection->md5sum != expected.md5sum) {
      throw InputError(path + ": topic '" + expected.name + "' has " + expected.datatype +
                       " with md5sum " + connection->md5sum + ", expected " + expected.md5sum +
                       " (another definition of the type)");
    }
  }
  if (found) return;
  std::vector<std::string> present;
  for (const auto* connection : connections) {
    present.push_back(connection->topic + " (" + connection->datatype + ")");
  }
  std::sort(present.begin(), present.end());
  present.erase(std::unique(present.begin(), present.end()), present.end());
  std::string list;
  for (const auto& topic : present) list += (list.empty() ? "" : ", ") + topic;
  throw InputError(path + ": topic '" + expected.name + "' is not in the bag; it has " +
                   (list.empty() ? std::string("no topics") : list));
}

std::string wantedTopics(const TopicNames& topics) {
  std::string list = "topic '" + topics.cloud + "'";
  if (!topics.odometry.empty()) list += " and '" + topics.odometry + "'";
  return list;
}

class Ros1BagStream final : public MessageStream {
 public:
  Ros1BagStream(const std::string& path, const TopicNames& topics) : path_(path), topics_(topics) {
    try {
      checkRos1BagStructure(path);
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + ", reading " + wantedTopics(topics));
    }
    try {
      bag_.open(path, rosbag::bagmode::Read);
      rosbag::View everything(bag_);
      const auto connections = everything.getConnections();
      checkTopic(path, connections, {topics.cloud, kPointCloud2Ros1, kPointCloud2Ros1Md5});
      std::vector<std::string> wanted{topics.cloud};
      if (!topics.odometry.empty()) {
        checkTopic(path, connections, {topics.odometry, kOdometryRos1, kOdometryRos1Md5});
        wanted.push_back(topics.odometry);
      }
      view_ = std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery(wanted));
      if (view_->size() > 0) duration_s_ = (view_->getEndTime() - view_->getBeginTime()).toSec();
      it_ = view_->begin();
    } catch (const rosbag::BagUnindexedException&) {
      throw InputError(path +
                       ": not a complete ROS 1 bag (no index: an unfinished recording; "
                       "`rosbag reindex` repairs it), reading " +
                       wantedTopics(topics));
    } catch (const ::ros::Exception& e) {
      throw InputError(path + ": not a readable ROS 1 bag (" + e.what() + "), reading " +
                       wantedTopics(topics));
    }
  }

  std::optional<RosMessage> next() override {
    std::string topic;
    try {
      if (it_ == view_->end()) return std::nullopt;
      const rosbag::MessageInstance& message = *it_;
      topic = message.getTopic();
      buffer_.resize(message.size());
      ::ros::serialization::OStream out(buffer_.data(), static_cast<std::uint32_t>(buffer_.size()));
      message.write(out);
      ++it_;
    } catch (const ::ros::Exception& e) {
      throw InputError(path_ + (topic.empty() ? std::string() : ", topic '" + topic + "'") +
                       ": cannot read the next message (" + e.what() + ")");
    }
    const std::string where = path_ + ", topic '" + topic + "'";
    if (topic == topics_.cloud) return decodePointCloud2Ros1(buffer_.data(), buffer_.size(), where);
    return decodeOdometryRos1(buffer_.data(), buffer_.size(), where);
  }

  const std::string& name() const override { return path_; }
  double duration_s() const override { return duration_s_; }

 private:
  std::string path_;
  TopicNames topics_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;  // over bag_, which must outlive it
  rosbag::View::iterator it_;
  std::vector<std::uint8_t> buffer_;  // the current message's bytes
  double duration_s_ = 0.0;
};

}  // namespace

std::unique_ptr<MessageStream> openRos1Bag(const std::string& path, const TopicNames& topics) {
  return std::make_unique<Ros1BagStream>(path, topics);
}

}  // namespace sgraphs::input::ros
