// The monitor's DDS edge: one participant with a reader per fleet topic (the agent's topics and
// QoS) and no writer at all. Listener callbacks validate each sample as an agent does (counting
// rejects per reason), turn it into plain data and hand it to the fleet model under its lock:
// short, bounded work on the Fast DDS threads.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "common/dds/endpoint.hpp"
#include "common/dds/validation.hpp"
#include "idl/sgraphsPubSubTypes.h"
#include "tools/monitor/fleet_model.hpp"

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

  template <class T, class P>
  using R = std::unique_ptr<dds::Reader<T, P>>;
  R<msg::AgentStatus, msg::AgentStatusPubSubType> status_r_;
  R<msg::RoomDescriptor, msg::RoomDescriptorPubSubType> descriptor_r_;
  R<msg::RoomVertex, msg::RoomVertexPubSubType> room_r_;
  R<msg::PlaneVertex, msg::PlaneVertexPubSubType> plane_r_;
  R<msg::GeometryRequest, msg::GeometryRequestPubSubType> request_r_;
  R<msg::RoomGeometry, msg::RoomGeometryPubSubType> geometry_r_;
  R<msg::Alignment, msg::AlignmentPubSubType> alignment_r_;
};

}  // namespace sgraphs::monitor
