#include "agent/daemon/transport.hpp"

#include <spdlog/spdlog.h>

#include <sstream>

namespace sgraphs::agent {

namespace fdds = eprosima::fastdds::dds;

namespace {

std::string handleText(const eprosima::fastrtps::rtps::InstanceHandle_t& handle) {
  std::ostringstream out;
  out << handle;
  return out.str();
}

}  // namespace

template <class T>
std::optional<dds::RejectReason> Transport::check(const T& sample, const fdds::SampleInfo& info) const {
  if (const auto reason = dds::validate(sample, limits_, self_)) return reason;
  // A writer speaks only for the agent whose partition it publishes in.
  if (participant_->writerPartition(info.publication_handle) != participant_->partitionOf(dds::authorOf(sample))) {
    return dds::RejectReason::kWrongWriter;
  }
  return std::nullopt;
}

template <class T>
void Transport::accept(T&& sample, const fdds::SampleInfo& info, const char* topic) {
  if (const auto reason = check(sample, info)) {
    rejected_.add(*reason);
    // Rate-limited: a misbehaving peer must not flood the log (one line per 5 s at most).
    const std::int64_t now = std::chrono::steady_clock::now().time_since_epoch().count();
    std::int64_t last = last_reject_log_ns_.load();
    if (now - last > 5'000'000'000 && last_reject_log_ns_.compare_exchange_strong(last, now)) {
      spdlog::warn("dropped a bad sample on {} ({}); {} rejected so far", topic,
                   dds::toString(*reason), rejected_.total());
    }
    return;
  }
  queue_.push(Event(std::forward<T>(sample)));
}

Transport::Transport(const dds::DdsConfig& config, const dds::SecurityConfig& security,
                     const dds::ValidationLimits& limits, const std::string& self, EventQueue<Event>& queue)
    : self_(self), limits_(limits), queue_(queue) {
  // Participant names cross the wire in the clear even with security on: then they name nobody.
  const std::string participant_name = security.enabled ? "sgraphs-agent" : "sgraphs-agent/" + self;
  participant_ = std::make_unique<dds::Participant>(config, participant_name, self, security);
  auto& p = *participant_;
  using K = dds::TopicKind;
  status_w_ = std::make_unique<dds::Writer<msg::AgentStatus, msg::AgentStatusPubSubType>>(
      p, topics::kStatus, K::kStatus, traffic_);
  descriptor_w_ =
      std::make_unique<dds::Writer<msg::RoomDescriptor, msg::RoomDescriptorPubSubType>>(
          p, topics::kRoomDescriptors, K::kState, traffic_);
  room_w_ = std::make_unique<dds::Writer<msg::RoomVertex, msg::RoomVertexPubSubType>>(
      p, topics::kRoomVertices, K::kState, traffic_);
  plane_w_ = std::make_unique<dds::Writer<msg::PlaneVertex, msg::PlaneVertexPubSubType>>(
      p, topics::kPlaneVertices, K::kState, traffic_);
  request_w_ =
      std::make_unique<dds::Writer<msg::GeometryRequest, msg::GeometryRequestPubSubType>>(
          p, topics::kGeometryRequests, K::kRequest, traffic_);
  geometry_w_ = std::make_unique<dds::Writer<msg::RoomGeometry, msg::RoomGeometryPubSubType>>(
      p, topics::kRoomGeometry, K::kBulk, traffic_);
  alignment_w_ = std::make_unique<dds::Writer<msg::Alignment, msg::AlignmentPubSubType>>(
      p, topics::kAlignments, K::kState, traffic_);

  // The readers never hand us our own participant's samples, so a peer that claims our name
  // is rejected (own_id) and counted.
  status_r_ = std::make_unique<dds::Reader<msg::AgentStatus, msg::AgentStatusPubSubType>>(
      p, topics::kStatus, K::kStatus, traffic_,
      [this](msg::AgentStatus&& s, const fdds::SampleInfo& info) {
        if (const auto reason = check(s, info)) {
          rejected_.add(*reason);
          return;
        }
        queue_.push(StatusReceived{std::move(s), handleText(info.publication_handle)});
      },
      [this](const fdds::LivelinessChangedStatus& status) {
        spdlog::debug("liveliness changed: alive {} (+{}), not alive {} (+{}), writer {}", status.alive_count, status.alive_count_change, status.not_alive_count, status.not_alive_count_change, handleText(status.last_publication_handle));
        // alive -1 covers both a writer that lost liveliness and one removed while alive.
        if (status.alive_count_change < 0) {
          queue_.push(WriterLost{handleText(status.last_publication_handle)});
        }
      });
  descriptor_r_ =
      std::make_unique<dds::Reader<msg::RoomDescriptor, msg::RoomDescriptorPubSubType>>(
          p, topics::kRoomDescriptors, K::kState, traffic_,
          [this](msg::RoomDescriptor&& s, const fdds::SampleInfo& info) {
            accept(std::move(s), info, topics::kRoomDescriptors);
          });
  room_r_ = std::make_unique<dds::Reader<msg::RoomVertex, msg::RoomVertexPubSubType>>(
      p, topics::kRoomVertices, K::kState, traffic_,
      [this](msg::RoomVertex&& s, const fdds::SampleInfo& info) {
        accept(std::move(s), info, topics::kRoomVertices);
      });
  plane_r_ = std::make_unique<dds::Reader<msg::PlaneVertex, msg::PlaneVertexPubSubType>>(
      p, topics::kPlaneVertices, K::kState, traffic_,
      [this](msg::PlaneVertex&& s, const fdds::SampleInfo& info) {
        accept(std::move(s), info, topics::kPlaneVertices);
      });
  // Requests not addressed to us are not ours to judge. Geometry is taken whoever asked for it:
  // an owner answers one revision once for every agent that asks within
  // broker.geometry_share_s, so the others hear the answer addressed to the first.
  request_r_ =
      std::make_unique<dds::Reader<msg::GeometryRequest, msg::GeometryRequestPubSubType>>(
          p, topics::kGeometryRequests, K::kRequest, traffic_,
          [this](msg::GeometryRequest&& s, const fdds::SampleInfo& info) {
            if (s.owner() == self_) accept(std::move(s), info, topics::kGeometryRequests);
          });
  geometry_r_ = std::make_unique<dds::Reader<msg::RoomGeometry, msg::RoomGeometryPubSubType>>(
      p, topics::kRoomGeometry, K::kBulk, traffic_,
      [this](msg::RoomGeometry&& s, const fdds::SampleInfo& info) {
        accept(std::move(s), info, topics::kRoomGeometry);
      });
  alignment_r_ = std::make_unique<dds::Reader<msg::Alignment, msg::AlignmentPubSubType>>(
      p, topics::kAlignments, K::kState, traffic_,
      [this](msg::Alignment&& s, const fdds::SampleInfo& info) {
        accept(std::move(s), info, topics::kAlignments);
      });
}

Transport::~Transport() {
  // Readers first (their listeners push into the queue), then writers, then the participant.
  alignment_r_.reset();
  geometry_r_.reset();
  request_r_.reset();
  plane_r_.reset();
  room_r_.reset();
  descriptor_r_.reset();
  status_r_.reset();
  alignment_w_.reset();
  geometry_w_.reset();
  request_w_.reset();
  plane_w_.reset();
  room_w_.reset();
  descriptor_w_.reset();
  status_w_.reset();
  participant_.reset();
}

}  // namespace sgraphs::agent
