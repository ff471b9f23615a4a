// What the daemon writes into output.dir besides the session's map outputs: stats.json (peers,
// traffic, faults, broker, restarts, state, views, security), each agent.stats_period_s and on
// exit, with a map.mcap snapshot each time; received.json for an agent without input.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agent/daemon/daemon.hpp"
#include "agent/daemon/fault_stats.hpp"

namespace sgraphs::agent {
namespace {

// Writes through a temporary file and a rename, so a reader never sees half a file.
void writeAtomically(const std::filesystem::path& path, const std::string& text) {
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text << '\n';
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void Daemon::writeOutputs() const {
  namespace fs = std::filesystem;
  nlohmann::json stats;
  stats["agent"] = config_.agent.name;
  stats["incarnation"] = incarnation_;
  stats["uptime_s"] = uptime();
  stats["peers"] = peers_.alive();
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : peers_.history()) {
    // unix_s lets a test relate the event to what it did (a kill) on its own clock.
    const double unix_s = unix_started_s_ + e.wall_s;
    events.push_back({{"peer", e.peer},
                      {"change", toString(e.change)},
                      {"wall_s", e.wall_s},
                      {"unix_s", unix_s}});
  }
  stats["peer_events"] = events;
  nlohmann::json topics = nlohmann::json::object();
  for (const auto& [name, t] : transport_->traffic().snapshot()) {
    topics[name] = {{"samples_sent", t.samples_sent},
                    {"bytes_sent", t.bytes_sent},
                    {"samples_received", t.samples_received},
                    {"bytes_received", t.bytes_received}};
  }
  stats["topics"] = topics;
  const auto total = transport_->traffic().total();
  stats["bytes_sent"] = total.bytes_sent;
  stats["bytes_received"] = total.bytes_received;
  stats["faults"] = faultsJson(peers_, transport_->traffic(), unix_started_s_);
  if (session_) {
    stats["robot_time_s"] = session_->robotTime();
    stats["keyframes"] = session_->keyframes();
    stats["rooms"] = session_->rooms();
    stats["planes"] = session_->planes();
    stats["alignments"] = session_->alignedPeers();
    stats["input_ended"] = input_ended_s_ >= 0.0;
    // The broker's own checks of peer samples (descriptor shape, geometry bound, ...) and work.
    const auto& broker = session_->broker();
    stats["broker"] = {{"rejected", broker.counters()},
                       {"descriptors_received", broker.stats().descriptors_received},
                       {"candidates", broker.stats().candidates},
                       {"geometry_requests_sent", broker.stats().geometry_requests_sent},
                       {"geometry_received", broker.stats().geometry_received},
                       {"geometry_served", broker.stats().geometry_served},
                       {"geometry_reused", broker.stats().geometry_reused},
                       {"geometry_overheard", broker.stats().geometry_overheard},
                       {"geometry_shared", broker.stats().geometry_shared},
                       {"room_registrations", broker.stats().room_registrations},
                       {"alignments_published", broker.stats().alignments_published},
                       {"alignments_withdrawn", broker.stats().alignments_withdrawn},
                       {"rejected_candidates", broker.rejected().size()}};
  }
  stats["rejected"] = transport_->rejected().snapshot();
  stats["rejected_total"] = transport_->rejected().total();
  if (state_store_) {
    nlohmann::json restarts = nlohmann::json::array();
    for (const RestartRecord& r : restarts_) {
      restarts.push_back({{"unix_s", r.unix_s},
                          {"state_age_s", r.state_age_s},
                          {"saved_robot_time_s", r.saved_robot_time_s},
                          {"resumed_robot_time_s", r.resumed_robot_time_s},
                          {"frames_skipped", r.frames_skipped},
                          {"keyframes", r.keyframes},
                          {"planes", r.planes},
                          {"rooms", r.rooms},
                          {"peer_rooms", r.peer_rooms},
                          {"peer_planes", r.peer_planes},
                          {"alignments", r.alignments},
                          {"broker_alignments", r.broker_alignments}});
    }
    stats["restarts"] = restarts.size();
    // What the latest resume recovered (null before any), then every resume, oldest first.
    stats["recovered"] = restarts.empty() ? nlohmann::json(nullptr) : restarts.back();
    stats["restart_history"] = restarts;
    stats["state"] = {{"dir", config_.agent.state_dir},
                      {"saves", state_saves_},
                      {"save_failures", state_save_failures_},
                      {"bytes", state_store_->lastStateBytes()},
                      {"saved_unix_s", state_saved_unix_s_}};
  }
  if (ros2_view_) {
    const Ros2ViewCounters views = ros2_view_->counters();
    stats["ros2_view"] = {{"published", views.published}, {"failed", views.failed}, {"readers", views.readers}};
  }
  stats["security"] = {{"enabled", config_.security.enabled},
                       {"refused_participants", transport_->refusedParticipants()}};
  const fs::path dir(config_.output.dir);
  writeAtomically(dir / "stats.json", stats.dump(1));
  if (map_recording_) map_recording_->record(session_->outputs());
  if (!session_) writeAtomically(dir / "received.json", recording_.toJson());
}

}  // namespace sgraphs::agent
