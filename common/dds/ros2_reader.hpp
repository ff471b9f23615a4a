// A reader of one ROS 2 topic over plain Fast DDS (the ROS 2 input's clouds and odometry, the
// monitor's agent paths): a DataReader of `Sample` whose listener takes every valid sample and
// hands it to `on_sample`, on a Fast DDS thread (keep it short). It counts the matched
// publishers and the samples lost on the wire, and logs, prefixed by `who`, a publisher that
// matches, leaves, or asks for a QoS that does not match ours.
//
// ROS 2 writers publish in the default partition: give it a subscriber of the default QoS, not the
// participant's own (which reads every partition through "*").
#pragma once

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/dds/participant.hpp"
#include "common/dds/sample_type.hpp"

namespace sgraphs::dds {

inline const char* qosPolicyName(eprosima::fastdds::dds::QosPolicyId_t id) {
  namespace fdds = eprosima::fastdds::dds;
  switch (id) {
    case fdds::RELIABILITY_QOS_POLICY_ID: return "reliability";
    case fdds::DURABILITY_QOS_POLICY_ID: return "durability";
    case fdds::DEADLINE_QOS_POLICY_ID: return "deadline";
    case fdds::LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case fdds::OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case fdds::DATAREPRESENTATION_QOS_POLICY_ID: return "data representation";
    default: return "another policy";
  }
}

template <class Sample, class PubSubType>
class Ros2Reader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // Throws std::runtime_error "ROS 2 topic T: reason" when the topic or reader cannot be made.
  Ros2Reader(Participant& participant, eprosima::fastdds::dds::Subscriber* subscriber,
             const std::string& topic_name, const eprosima::fastdds::dds::DataReaderQos& qos, std::string who,
             std::function<void(Sample&&)> on_sample)
      : subscriber_(subscriber), topic_name_(topic_name), who_(std::move(who)), on_sample_(std::move(on_sample)) {
    eprosima::fastdds::dds::Topic* topic = nullptr;
    try {
      topic = participant.topic(topic_name, eprosima::fastdds::dds::TypeSupport(new SampleType<PubSubType>()));
    } catch (const std::exception& e) {
      throw std::runtime_error("ROS 2 topic " + topic_name + ": " + e.what());
    }
    reader_ = subscriber->create_datareader(topic, qos, this);
    if (reader_ == nullptr) throw std::runtime_error("ROS 2 topic " + topic_name + ": cannot create a DDS reader");
  }
  ~Ros2Reader() override {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  Ros2Reader(const Ros2Reader&) = delete;
  Ros2Reader& operator=(const Ros2Reader&) = delete;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    Sample sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) on_sample_(std::move(sample));
      sample = Sample();
    }
  }

  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    publishers_ = static_cast<std::uint64_t>(std::max(status.current_count, 0));
    if (status.current_count_change > 0) spdlog::info("{}: a publisher of {} matched", who_, topic_name_);
    if (status.current_count_change < 0) spdlog::info("{}: a publisher of {} left", who_, topic_name_);
  }

  void on_sample_lost(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::SampleLostStatus& status) override {
    if (status.total_count_change > 0) lost_ += static_cast<std::uint64_t>(status.total_count_change);
  }

  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override {
    spdlog::warn("{}: a publisher of {} does not match: its {} QoS is incompatible with ours", who_, topic_name_,
                 qosPolicyName(status.last_policy_id));
  }

  std::uint64_t publishers() const { return publishers_.load(); }
  std::uint64_t lost() const { return lost_.load(); }

 private:
  eprosima::fastdds::dds::Subscriber* subscriber_;
  std::string topic_name_, who_;
  std::function<void(Sample&&)> on_sample_;
  std::atomic<std::uint64_t> publishers_{0};
  std::atomic<std::uint64_t> lost_{0};
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace sgraphs::dds
