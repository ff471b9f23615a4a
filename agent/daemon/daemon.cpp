#include "agent/daemon/daemon.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "agent/daemon/map_scene.hpp"
#include "agent/input/ros/input_error.hpp"
#include "agent/daemon/synthetic.hpp"

namespace sgraphs::agent {

namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace

Daemon::Daemon(AgentConfig config, std::unique_ptr<input::SensorSource> source)
    : config_(std::move(config)),
      incarnation_(std::random_device{}() ^
                   static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count())),
      started_(std::chrono::steady_clock::now()),
      unix_started_s_(std::chrono::duration<double>(
                          std::chrono::system_clock::now().time_since_epoch())
                          .count()) {
  std::error_code error;
  std::filesystem::create_directories(config_.output.dir, error);
  if (error) {
    throw std::runtime_error("output.dir: cannot create '" + config_.output.dir + "': " +
                             error.message());
  }
  transport_ = std::make_unique<Transport>(config_.dds, config_.security, config_.limits, config_.agent.name, queue_);
  if (config_.input.type != "none") {
    if (!source) throw std::runtime_error("input: no source for input.type " + config_.input.type);
    session_ = std::make_unique<Session>(config_, *transport_, std::move(source));
    if (config_.output.mcap)
      map_recording_ = std::make_unique<MapRecording>(
          (std::filesystem::path(config_.output.dir) / "map.mcap").string());
  }
  clock_start_unix_s_ = config_.input.start_unix_s > 0.0 ? config_.input.start_unix_s : unix_started_s_;
  if (!config_.agent.state_dir.empty()) {
    if (session_) {
      resumeFromState();
    } else {
      spdlog::warn("agent.state_dir: input.type none has no state to save; ignored");
    }
  }
  if (config_.ros2.enabled && !session_) spdlog::warn("ros2.enabled: input.type none has no map to show; ignored");
  if (config_.ros2.enabled && session_) {
    const dds::DdsConfig ros2_dds = ros2ViewDds(config_);
    ros2_view_ = std::make_unique<Ros2View>(ros2_dds, config_.agent.name);
    if (config_.security.enabled) {
      spdlog::warn("ros2.enabled: the ROS 2 views are plain DDS (RViz 2 reads them so), not secured: anyone on "
                   "DDS domain {} can read this agent's map and path",
                   ros2_dds.domain_id);
    }
  }
  spdlog::info("agent '{}' on DDS domain {} (interfaces {}, shm {}, multicast {})",
               config_.agent.name, config_.dds.domain_id, fmt::join(config_.dds.interfaces, ","),
               config_.dds.shared_memory ? "on" : "off", config_.dds.multicast ? "on" : "off");
}

Daemon::~Daemon() = default;

double Daemon::uptime() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

Inbox& Daemon::inbox() { return session_ ? static_cast<Inbox&>(*session_) : recording_; }

double Daemon::unixNow() const {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

double Daemon::replayClock() const {
  return (unixNow() - clock_start_unix_s_) * config_.input.rate;
}

// Plays the frames that are due on the replay clock (as fast as possible: one frame). A turn
// plays for at most kInputSliceS of wall time, so that DDS events and broker rounds are handled
// in between even when the agent has fallen behind the clock; it catches up over later turns.
void Daemon::playInput() {
  if (!session_ || input_ended_s_ >= 0.0) return;
  constexpr double kInputSliceS = 0.05;
  try {
    session_->poll();
    if (config_.input.rate <= 0.0) {
      session_->step();
    } else {
      const double now = replayClock();
      const double slice_end = uptime() + kInputSliceS;
      while (!session_->ended() && session_->nextStamp() <= now && uptime() < slice_end)
        session_->step();
    }
  } catch (const input::InputError& e) {
    // Bad data mid-recording: what was mapped so far is kept and written, then the daemon stops.
    input_error_ = std::string("input: ") + e.what();
    spdlog::error("{}", input_error_);
    session_->finish();
    input_ended_s_ = uptime();
    return;
  }
  if (session_->ended()) {
    session_->finish();
    input_ended_s_ = uptime();
    spdlog::info("input ended at robot time {:.1f} s: {} keyframes, {} planes, {} rooms",
                 session_->robotTime(), session_->keyframes(), session_->planes(), session_->rooms());
  }
}

void Daemon::run(const std::atomic<bool>& stop) {
  publishStatus("starting");
  publishSynthetic();
  // With no input to play, the input has ended at once; a bare peer serves until signalled.
  if (!session_) input_ended_s_ = uptime();
  using Clock = std::chrono::steady_clock;
  // The instant `seconds` after `from`, on the loop's clock.
  const auto after = [](Clock::time_point from, double seconds) {
    return from + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  };
  auto next_broker = Clock::now();
  auto next_tick = Clock::now();
  auto next_stats = next_tick;
  auto next_view = next_tick;
  auto next_state = after(next_tick, config_.agent.state_period_s);
  while (!stop.load()) {
    const auto now = Clock::now();
    if (now >= next_tick) {
      onTick();
      next_tick = after(now, config_.agent.status_period_s);
    }
    if (session_ && now >= next_broker) {
      if (config_.input.rate > 0.0) session_->clockAt(replayClock());
      session_->brokerRound(session_->robotTime());
      if (session_->takeMilestone()) saveState();
      next_broker = after(now, config_.publish.broker_period_s);
    }
    playInput();
    if (now >= next_stats) {
      writeOutputs();
      next_stats = after(now, config_.agent.stats_period_s);
    }
    if (ros2_view_ && now >= next_view) {
      publishViews();
      next_view = after(now, config_.ros2.period_s);
    }
    if (state_store_ && now >= next_state) {
      saveState();
      next_state = after(now, config_.agent.state_period_s);
    }
    if (lingeredEnough() || !input_error_.empty()) break;
    // Wait for events until the next thing is due; while replaying as fast as possible or
    // behind the replay clock, only drain what is queued.
    const bool busy = session_ && input_ended_s_ < 0.0 && session_->hasFrame() &&
                      (config_.input.rate <= 0.0 || session_->nextStamp() <= replayClock());
    auto timeout = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::min(next_tick, next_stats) - std::chrono::steady_clock::now());
    timeout = std::clamp(timeout, std::chrono::milliseconds(1), std::chrono::milliseconds(busy ? 1 : 20));
    if (busy) timeout = std::chrono::milliseconds(0);
    while (auto event = queue_.pop(timeout)) {
      handle(std::move(*event));
      timeout = std::chrono::milliseconds(0);
    }
  }
  publishStatus("stopping");
  saveState();
  publishViews();  // the final map: counted in the stats written next
  writeOutputs();
  if (session_) session_->writeOutputs();  // the final map and alignments
}

void Daemon::publishViews() {
  if (ros2_view_ && session_) ros2_view_->publish(sceneOfMap(session_->outputs()));
}

bool Daemon::lingeredEnough() const {
  const AgentSection& a = config_.agent;
  if (a.linger_s < 0.0 || input_ended_s_ < 0.0) return false;
  const double now = uptime();
  // Peers still mapping may yet bring the evidence of a shared room: serve them, and go on
  // matching, until linger_s after the last of them (or our input) ended.
  if (now - std::max(input_ended_s_, peer_mapping_s_) >= a.linger_s) {
    spdlog::info("input ended {:.1f} s ago, no peer mapping for {:.1f} s (agent.linger_s): stopping",
                 now - input_ended_s_, a.linger_s);
    return true;
  }
  if (a.linger_max_s >= 0.0 && now - input_ended_s_ >= a.linger_max_s) {
    spdlog::info("input ended {:.1f} s ago (agent.linger_max_s), peers still mapping: stopping",
                 now - input_ended_s_);
    return true;
  }
  return false;
}

void Daemon::handle(Event&& event) {
  const std::string& self = config_.agent.name;
  std::visit(
      Overloaded{
          [&](StatusReceived& e) {
            const std::string state = e.status.state().to_string();
            if (state == "starting" || state == "mapping") peer_mapping_s_ = uptime();
            if (auto change = peers_.onStatus(e.status.agent().to_string(), e.status.incarnation(),
                                              e.writer, uptime())) {
              spdlog::info("peer {} {} ({} alive)", change->peer, toString(change->change),
                           peers_.alive().size());
              if (change->new_incarnation && session_) session_->onPeerRestarted(change->peer);
            }
          },
          [&](WriterLost& e) {
            if (auto change = peers_.onWriterLost(e.writer, uptime())) {
              spdlog::info("peer {} {}: liveliness lost ({} alive)", change->peer,
                           toString(change->change), peers_.alive().size());
              inbox().onPeerLeft(change->peer);
            }
          },
          [&](msg::RoomDescriptor& s) {
            inbox().onRoomDescriptor(s);
            const std::string peer = s.agent().to_string();
            if (config_.synthetic.request_geometry && geometry_requested_.insert(peer).second) {
              msg::GeometryRequest request;
              request.requester(self);
              request.owner(peer);
              request.room_id(s.room_id());
              request.revision(s.revision());
              request.stamp_s(uptime());
              transport_->publish(request);
              spdlog::info("asked {} for the geometry of room {}", peer, s.room_id());
            }
          },
          [&](msg::RoomVertex& s) { inbox().onRoomVertex(s); },
          [&](msg::PlaneVertex& s) { inbox().onPlaneVertex(s); },
          [&](msg::GeometryRequest& s) {
            if (session_) {
              session_->onGeometryRequest(s);
              return;
            }
            if (config_.synthetic.geometry_points <= 0) return;
            auto geometry = synthetic::geometry(self, s.requester().to_string(), s.room_id(),
                                                config_.synthetic.geometry_points);
            geometry.stamp_s(uptime());
            if (!transport_->publish(geometry)) {
              spdlog::warn("could not send the geometry of room {} to {}", s.room_id(),
                           s.requester().to_string());
            }
          },
          [&](msg::RoomGeometry& s) {
            if (s.requester() == config_.agent.name) {
              spdlog::info("received the geometry of room {} from {} ({} points)", s.room_id(),
                           s.owner().to_string(), s.points_room().size() / 3);
            } else {
              spdlog::debug("heard the geometry of room {} from {} ({} points), the answer to {}",
                            s.room_id(), s.owner().to_string(), s.points_room().size() / 3,
                            s.requester().to_string());
            }
            inbox().onRoomGeometry(s);
          },
          [&](msg::Alignment& s) { inbox().onAlignment(s); },
      },
      event);
}

void Daemon::onTick() {
  publishStatus(input_ended_s_ >= 0.0 ? "serving" : "mapping");
  if (session_ && input_ended_s_ < 0.0) {
    spdlog::info("robot time {:.1f} s: {} keyframes, {} planes, {} rooms, {} peers",
                 session_->robotTime(), session_->keyframes(), session_->planes(), session_->rooms(),
                 peers_.alive().size());
  }
}

void Daemon::publishStatus(const std::string& state) {
  msg::AgentStatus status;
  status.agent(config_.agent.name);
  status.incarnation(incarnation_);
  status.stamp_s(uptime());
  status.state(state);
  status.peers(static_cast<std::uint32_t>(peers_.alive().size()));
  if (session_) {
    status.keyframes(static_cast<std::uint32_t>(session_->keyframes()));
    status.rooms(static_cast<std::uint32_t>(session_->rooms()));
    status.planes(static_cast<std::uint32_t>(session_->planes()));
  }
  const auto total = transport_->traffic().total();
  status.bytes_sent(total.bytes_sent);
  status.bytes_received(total.bytes_received);
  status.samples_rejected(transport_->rejected().total());
  transport_->publish(status);
}

void Daemon::publishSynthetic() {
  const auto& name = config_.agent.name;
  const auto& syn = config_.synthetic;
  int failed = 0;
  for (int i = 0; i < syn.rooms; ++i) {
    failed += !transport_->publish(synthetic::descriptor(name, i));
    failed += !transport_->publish(synthetic::room(name, i));
  }
  for (int i = 0; i < syn.planes; ++i) failed += !transport_->publish(synthetic::plane(name, i));
  if (syn.rooms > 0 || syn.planes > 0) {
    spdlog::info("published {} synthetic rooms and {} planes ({} writes failed)", syn.rooms,
                 syn.planes, failed);
  }
}

}  // namespace sgraphs::agent
