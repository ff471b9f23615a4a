// The agent's DDS edge: one participant, a writer and a reader per topic of DESIGN §5.
// Listener callbacks validate each sample (counting rejects per reason) and enqueue it; the
// daemon's owner thread does everything else.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>

#include "agent/daemon/event_queue.hpp"
#include "common/dds/endpoint.hpp"
#include "common/dds/validation.hpp"
#include "idl/sgraphsPubSubTypes.h"

namespace sgraphs::agent {

namespace topics {
inline constexpr const char* kStatus = "sgraphs/status";
inline constexpr const char* kRoomDescriptors = "sgraphs/room_descriptors";
inline constexpr const char* kRoomVertices = "sgraphs/room_vertices";
inline constexpr const char* kPlaneVertices = "sgraphs/plane_vertices";
inline constexpr const char* kGeometryRequests = "sgraphs/geometry_requests";
inline constexpr const char* kRoomGeometry = "sgraphs/room_geometry";
inline constexpr const char* kAlignments = "sgraphs/alignments";
}  // namespace topics

struct StatusReceived {
  msg::AgentStatus status;
  std::string writer;  // the DDS writer's handle, to tie liveliness changes to a peer
};
struct WriterLost {
  std::string writer;
};
using Event = std::variant<StatusReceived, WriterLost, msg::RoomDescriptor, msg::RoomVertex,
                           msg::PlaneVertex, msg::GeometryRequest, msg::RoomGeometry,
                           msg::Alignment>;

class Transport {
 public:
  // Throws std::runtime_error when DDS cannot start (the daemon exits 3).
  // Its participant publishes in the partition `self` and, with security on, authenticates as
  // `self` with the files under security.dir.
  Transport(const dds::DdsConfig& config, const dds::SecurityConfig& security,
            const dds::ValidationLimits& limits, const std::string& self, EventQueue<Event>& queue);
  ~Transport();

  bool publish(const msg::AgentStatus& s) { return status_w_->write(s); }
  bool publish(const msg::RoomDescriptor& s) { return descriptor_w_->write(s); }
  bool publish(const msg::RoomVertex& s) { return room_w_->write(s); }
  bool publish(const msg::PlaneVertex& s) { return plane_w_->write(s); }
  bool publish(const msg::GeometryRequest& s) { return request_w_->write(s); }
  bool publish(const msg::RoomGeometry& s) { return geometry_w_->write(s); }
  bool publish(const msg::Alignment& s) { return alignment_w_->write(s); }

  const dds::TrafficCounters& traffic() const { return traffic_; }
  dds::TrafficCounters& traffic() { return traffic_; }
  const dds::RejectCounters& rejected() const { return rejected_; }
  std::uint64_t refusedParticipants() const { return participant_->refusedParticipants(); }

 private:
  // Why a received sample is dropped (validation, or a writer outside its author's partition).
  template <class T>
  std::optional<dds::RejectReason> check(const T& sample, const eprosima::fastdds::dds::SampleInfo& info) const;
  template <class T>
  void accept(T&& sample, const eprosima::fastdds::dds::SampleInfo& info, const char* topic);

  std::string self_;
  dds::ValidationLimits limits_;
  EventQueue<Event>& queue_;
  dds::TrafficCounters traffic_;
  dds::RejectCounters rejected_;
  std::atomic<std::int64_t> last_reject_log_ns_{0};  // written by listener threads
  std::unique_ptr<dds::Participant> participant_;

  template <class T, class P>
  using W = std::unique_ptr<dds::Writer<T, P>>;
  template <class T, class P>
  using R = std::unique_ptr<dds::Reader<T, P>>;
  W<msg::AgentStatus, msg::AgentStatusPubSubType> status_w_;
  W<msg::RoomDescriptor, msg::RoomDescriptorPubSubType> descriptor_w_;
  W<msg::RoomVertex, msg::RoomVertexPubSubType> room_w_;
  W<msg::PlaneVertex, msg::PlaneVertexPubSubType> plane_w_;
  W<msg::GeometryRequest, msg::GeometryRequestPubSubType> request_w_;
  W<msg::RoomGeometry, msg::RoomGeometryPubSubType> geometry_w_;
  W<msg::Alignment, msg::AlignmentPubSubType> alignment_w_;
  R<msg::AgentStatus, msg::AgentStatusPubSubType> status_r_;
  R<msg::RoomDescriptor, msg::RoomDescriptorPubSubType> descriptor_r_;
  R<msg::RoomVertex, msg::RoomVertexPubSubType> room_r_;
  R<msg::PlaneVertex, msg::PlaneVertexPubSubType> plane_r_;
  R<msg::GeometryRequest, msg::GeometryRequestPubSubType> request_r_;
  R<msg::RoomGeometry, msg::RoomGeometryPubSubType> geometry_r_;
  R<msg::Alignment, msg::AlignmentPubSubType> alignment_r_;
};

}  // namespace sgraphs::agent
