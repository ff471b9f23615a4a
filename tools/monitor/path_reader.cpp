#include "tools/monitor/path_reader.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <stdexcept>

#include "agent/daemon/ros2_markers.hpp"
#include "agent/daemon/ros2_view.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/sample_type.hpp"
#include "common/viz/scene.hpp"
#include "idl/ros2/ros2_messagesPubSubTypes.h"

namespace sgraphs::monitor {

namespace fdds = eprosima::fastdds::dds;
using PathType = nav_msgs::msg::dds_::Path_;

namespace {

// Matches the views' writers (reliable, transient local, keep last 1): the last path of an
// agent arrives when the reader joins, and only the newest is worth reading.
fdds::DataReaderQos pathReaderQos() {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 1;
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

}  // namespace

class PathReader::TopicReader : public fdds::DataReaderListener {
 public:
  TopicReader(dds::Participant& participant, fdds::Subscriber* subscriber, const std::string& agent,
              const std::string& topic_name, SharedFleet& fleet)
      : subscriber_(subscriber), agent_(agent), topic_name_(topic_name), fleet_(fleet) {
    fdds::Topic* topic = participant.topic(
        topic_name, fdds::TypeSupport(new dds::SampleType<nav_msgs::msg::dds_::Path_PubSubType>()));
    reader_ = subscriber->create_datareader(topic, pathReaderQos(), this);
    if (reader_ == nullptr) throw std::runtime_error("cannot create a DDS reader of " + topic_name);
  }
  ~TopicReader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  void on_data_available(fdds::DataReader* reader) override {
    PathType path;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&path, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) take(path);
      path = PathType();
    }
  }

 private:
  void take(const PathType& path) {
    std::string error;
    auto poses = agent::pathPoses(path, viz::mapFrame(agent_), error);
    std::lock_guard<std::mutex> lock(fleet_.mutex);
    if (poses) {
      fleet_.model.onTrajectory({agent_, std::move(*poses)});
      return;
    }
    fleet_.model.onRejected("bad_path");
    if (++dropped_ == 1 || dropped_ % 100 == 0)
      spdlog::warn("monitor: a path on {} dropped: {} ({} so far)", topic_name_, error, dropped_);
  }

  fdds::Subscriber* subscriber_;
  std::string agent_, topic_name_;
  SharedFleet& fleet_;
  std::uint64_t dropped_ = 0;  // under fleet_.mutex
  fdds::DataReader* reader_ = nullptr;
};

// The views write in the default partition, which a subscriber of "*" (the participant's own)
// is not relied on to match (DDS leaves wildcard against default to the vendor): the readers
// have a subscriber of the default QoS, as the ROS 2 input's do.
PathReader::PathReader(const dds::DdsConfig& config, SharedFleet& fleet) : fleet_(fleet) {
  participant_ = std::make_unique<dds::Participant>(config, "sgraphs-monitor-paths");
  subscriber_ = participant_->get()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (subscriber_ == nullptr) throw std::runtime_error("cannot create a DDS subscriber for the agents' paths");
}

PathReader::~PathReader() {
  readers_.clear();
  participant_->get()->delete_subscriber(subscriber_);
  participant_.reset();
}

void PathReader::follow(const std::string& agent) {
  if (!followed_.insert(agent).second) return;
  std::string topic;
  try {
    topic = agent::ros2ViewTopic(agent, "path");
  } catch (const std::exception& e) {
    spdlog::warn("monitor: no trajectory of agent {}: {}", agent, e.what());
    return;
  }
  try {
    readers_.push_back(std::make_unique<TopicReader>(*participant_, subscriber_, agent, topic, fleet_));
  } catch (const std::exception& e) {
    spdlog::warn("monitor: no trajectory of agent {}: {}", agent, e.what());
  }
}

std::string PathReader::guidPrefix() const {
  return dds::guidPrefixText(participant_->get()->guid().guidPrefix);
}

}  // namespace sgraphs::monitor
