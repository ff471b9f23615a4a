// The agent daemon: owns the transport, the peer table and the inbox, and runs the owner thread
// that applies events in order (DESIGN §3). Lifecycle (signals, config, exit codes) is in main.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "agent/daemon/config.hpp"
#include "agent/daemon/event_queue.hpp"
#include "agent/daemon/inbox.hpp"
#include "agent/daemon/map_recording.hpp"
#include "agent/daemon/peer_table.hpp"
#include "agent/daemon/ros2_view.hpp"
#include "agent/daemon/session.hpp"
#include "agent/daemon/state_store.hpp"
#include "agent/daemon/transport.hpp"
#include "agent/input/sensor_source.hpp"

namespace sgraphs::agent {

class Daemon {
 public:
  // `source`: the input to play (input::makeSensorSource), null for input.type none. Throws
  // std::runtime_error when it cannot start (DDS, output directory, no source): exit code 3.
  Daemon(AgentConfig config, std::unique_ptr<input::SensorSource> source);
  ~Daemon();

  // Runs until `stop` is set or, once the input has ended, agent.linger_s has passed since
  // the last peer stopped mapping (at most agent.linger_max_s), or until the input fails
  // (an InputError while playing: the outputs so far are written, inputError() says why).
  void run(const std::atomic<bool>& stop);
  // What ended the input early ("" when it did not): sgraphs-agent exits 3 with it.
  const std::string& inputError() const { return input_error_; }

 private:
  void handle(Event&& event);
  bool lingeredEnough() const;
  void onTick();
  void publishStatus(const std::string& state);
  void publishSynthetic();
  // stats.json (received.json for a bare peer) and, with output.mcap, a snapshot into map.mcap.
  void writeOutputs() const;
  // ros2.enabled: the map and trajectory to the ROS 2 view.
  void publishViews();
  double uptime() const;
  // Robot time now on the replay clock (input.rate, input.start_unix_s).
  double replayClock() const;
  void playInput();
  Inbox& inbox();
  // agent.state_dir: resume from the saved state if there is one (throws StateError when it
  // cannot be resumed), and save it.
  void resumeFromState();
  void saveState();
  double unixNow() const;

  AgentConfig config_;
  std::uint64_t incarnation_;
  std::chrono::steady_clock::time_point started_;
  double unix_started_s_;
  EventQueue<Event> queue_;
  std::unique_ptr<Transport> transport_;
  PeerTable peers_;
  RecordingInbox recording_;          // bare peers and synthetic input: what arrived
  std::unique_ptr<Session> session_;  // input.type sim | dataset
  std::unique_ptr<MapRecording> map_recording_;  // output.mcap, with a session
  std::set<std::string> geometry_requested_;  // peers whose first room we asked for
  double input_ended_s_ = -1.0;               // uptime at which the input ended; <0 = running
  std::string input_error_;                   // the input failed while playing: why
  double peer_mapping_s_ = -1.0;              // uptime of the last status of a peer still mapping
  double clock_start_unix_s_ = 0.0;           // wall-clock instant of robot time 0
  std::unique_ptr<StateStore> state_store_;   // agent.state_dir set
  std::vector<RestartRecord> restarts_;       // every resume of this agent, oldest first
  std::uint64_t state_saves_ = 0, state_save_failures_ = 0;
  double state_saved_unix_s_ = 0.0;
  std::unique_ptr<Ros2View> ros2_view_;       // ros2.enabled; destroyed first (flushes)
};

}  // namespace sgraphs::agent
