// RAII DomainParticipant with one Publisher and one Subscriber (DESIGN §5 facts applied).
// Construction throws std::runtime_error naming what failed; destruction deletes the contained
// entities, then the participant. Endpoints (Writer, Reader) must be destroyed first.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <mutex>
#include <string>

#include "common/dds/dds_config.hpp"

namespace sgraphs::dds {

// Name of the flow controller that bulk topics publish through.
inline constexpr const char* kBulkFlowController = "sgraphs_bulk";

class Participant {
 public:
  Participant(const DdsConfig& config, const std::string& name);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic of that name, created on first use with the type registered once.
  eprosima::fastdds::dds::Topic* topic(const std::string& name,
                                       eprosima::fastdds::dds::TypeSupport type);

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const DdsConfig& config() const { return config_; }

 private:
  DdsConfig config_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::mutex topics_mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// The IPv4 addresses DDS may use: each entry of `interfaces` is an address or an interface
// name, checked against (and names resolved with) getifaddrs. Throws naming an entry that is
// not one of this host's IPv4 addresses or interfaces.
std::vector<std::string> resolveInterfaces(const std::vector<std::string>& interfaces);

}  // namespace sgraphs::dds
