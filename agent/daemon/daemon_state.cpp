// Daemon's saved state (agent.state_dir): resuming on start and saving while it runs. The
// state's layout is in state_store.hpp; this is where the daemon's own parts join it.
#include <spdlog/spdlog.h>

#include "agent/daemon/daemon.hpp"

namespace sgraphs::agent {

// On the shared replay clock the input has gone on while we were down: its frames already past
// are skipped. Without a shared clock (or as fast as possible) the input goes on from the first
// frame not played, robot time continuing from there.
void Daemon::resumeFromState() {
  state_store_ = std::make_unique<StateStore>(config_.agent.state_dir);
  std::optional<AgentState> saved = state_store_->load(identityOf(config_));
  if (!saved) {
    spdlog::info("agent.state_dir {}: no saved state, starting afresh", config_.agent.state_dir);
    return;
  }
  const bool shared_clock = config_.input.rate > 0.0 && config_.input.start_unix_s > 0.0;
  const std::optional<double> due =
      shared_clock ? std::optional<double>(replayClock()) : std::nullopt;
  RestartRecord record;
  record.unix_s = unixNow();
  record.state_age_s = record.unix_s - saved->saved_unix_s;
  record.saved_robot_time_s = saved->session.robot_time_s;
  try {
    record.frames_skipped = session_->restore(std::move(saved->session), due);
  } catch (const std::exception& e) {
    throw StateError("the saved state file '" + state_store_->statePath().string() +
                     "': " + e.what());
  }
  if (config_.input.rate > 0.0 && !shared_clock && session_->hasFrame()) {
    clock_start_unix_s_ = record.unix_s - session_->nextStamp() / config_.input.rate;
  }
  record.resumed_robot_time_s = session_->hasFrame() ? session_->nextStamp() : session_->robotTime();
  record.keyframes = session_->keyframes();
  record.planes = session_->planes();
  record.rooms = session_->rooms();
  const auto [peer_rooms, peer_planes] = session_->peerVertices();
  record.peer_rooms = peer_rooms;
  record.peer_planes = peer_planes;
  record.alignments = session_->alignedPeers().size();
  record.broker_alignments = session_->brokerAlignments();
  incarnation_ = saved->incarnation;
  transport_->traffic().add(saved->traffic);
  restarts_ = std::move(saved->restarts);
  restarts_.push_back(record);
  spdlog::info(
      "resumed from {} (saved {:.1f} s ago at robot time {:.1f} s): {} keyframes, {} rooms, {} "
      "peer "
      "rooms, {} peers aligned; {} frames skipped, going on at robot time {:.1f} s",
      state_store_->statePath().string(), record.state_age_s, record.saved_robot_time_s,
      record.keyframes, record.rooms, record.peer_rooms, record.alignments, record.frames_skipped,
      record.resumed_robot_time_s);
}

void Daemon::saveState() {
  if (!state_store_ || !session_) return;
  AgentState state;
  state.identity = identityOf(config_);
  state.saved_unix_s = unixNow();
  state.incarnation = incarnation_;
  state.session = session_->state();
  state.traffic = transport_->traffic().snapshot();
  state.restarts = restarts_;
  std::string error;
  if (state_store_->save(state, error)) {
    ++state_saves_;
    state_saved_unix_s_ = state.saved_unix_s;
  } else if (state_save_failures_++ % 100 == 0) {
    spdlog::warn("agent.state_dir: could not save the state: {}", error);
  }
}

}  // namespace sgraphs::agent
