// The monitor's DDS edge: one participant with a reader per fleet topic (the agent's topics and
// QoS) and no writer at all. Listener callbacks validate each sample as an agent does (counting
// rejects per reason), turn it into plain data and hand it to the fleet model under its lock:
// short, bounded work on the Fast DDS threads.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "common/dds/dds_config.hpp"
#include "common/dds/security.hpp"
#include "common/dds/traffic.hpp"
#include "common/dds/validation.hpp"
#include "tools/monitor/fleet_model.hpp"

namespace eprosima::fastdds::dds {
class SampleInfo;
}

namespace sgraphs::dds {
class Participant;
}

namespace sgraphs::monitor {

// The model and the lock that guards it, shared by the DDS threads and the views.
struct SharedFleet {
  std::mutex mutex;
  FleetModel model;
  explicit SharedFleet(double stale_after_s) : model(stale_after_s) {}
};

class FleetReader {
 public:
  // Throws std::runtime_error when DDS cannot start. With security on, authenticates as
  // `identity` (scripts/make_pki's read-only "monitor").
  FleetReader(const dds::DdsConfig& config, const dds::SecurityConfig& security,
              const dds::ValidationLimits& limits, const std::string& identity, SharedFleet& fleet);
  ~FleetReader();
  FleetReader(const FleetReader&) = delete;
  FleetReader& operator=(const FleetReader&) = delete;

  // Monotonic seconds since this reader started: the model's clock.
  double now() const;
  const dds::TrafficCounters& traffic() const { return traffic_; }
  const dds::RejectCounters& rejected() const { return rejected_; }
  // The participant's GUID prefix as 24 hex digits (for captures and tests).
  std::string guidPrefix() const;

 private:
  template <class T>
  bool accept(const T& sample, const eprosima::fastdds::dds::SampleInfo& info);

  dds::ValidationLimits limits_;
  SharedFleet& fleet_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  dds::TrafficCounters traffic_;
  dds::RejectCounters rejected_;
  std::unique_ptr<dds::Participant> participant_;

  struct Readers;  // one per topic (fleet_reader.cpp: only it sees the generated types)
  std::unique_ptr<Readers> readers_;
};

}  // namespace sgraphs::monitor
