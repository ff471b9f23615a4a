// One robot's mapping session inside the daemon, its steps named: the input (SensorSource), the
// local S-Graph, the publisher of what changed in it, the Graph Broker on peers' samples, the
// fusion of peers' maps into ours, and the outputs. Everything here runs on the daemon's owner
// thread, in order (DESIGN §3).
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent/daemon/agent_state.hpp"
#include "agent/daemon/config.hpp"
#include "agent/daemon/inbox.hpp"
#include "agent/daemon/output_writer.hpp"
#include "agent/daemon/publisher.hpp"
#include "agent/daemon/transport.hpp"
#include "agent/fusion/peer_fusion.hpp"
#include "agent/input/sensor_source.hpp"
#include "agent/slam/sgraph.hpp"
#include "broker/graph_broker.hpp"

namespace sgraphs::agent {

class Session : public Inbox {
 public:
  // Plays `source` (input.type sim | dataset, made by input::makeSensorSource).
  Session(const AgentConfig& config, Transport& transport,
          std::unique_ptr<input::SensorSource> source);
  ~Session() override;

  // Robot time of the next odometry frame; +inf while the input has none (ended, or a live robot
  // not yet sending).
  double nextStamp() const;
  bool ended() const { return ended_; }
  // Takes the next frame from the input when it has one without waiting (a live robot may not
  // yet); step() plays it. Throws input::InputError on bad data.
  void poll();
  bool hasFrame() const { return pending_.has_value(); }
  // Processes the next frame (a keyframe triggers the per-keyframe step and publishing).
  void step();
  // One broker round at robot time now_s: geometry requests and alignments go out, then the
  // peers' maps are fused into ours.
  void brokerRound(double now_s);
  // After the input: final optimisation, last publication, outputs in output.dir.
  void finish();
  void writeOutputs() const;
  // The map and what the output files report, as of now (points into the session).
  SessionOutputs outputs() const;

  // Everything needed to go on after a restart (agent_state.hpp).
  SessionState state() const;
  // Into a session that has played nothing yet: the saved graph, broker, fusion and publication
  // state, the input moved to the first frame not played. With `due_s` (the replay clock's
  // robot time now), frames earlier than it are skipped: the returned count. Revisions jump
  // above anything published since the save, then our descriptors, vertices and alignments go
  // out again, so that the new DDS writers carry them for late joiners.
  std::uint64_t restore(SessionState state, std::optional<double> due_s);
  // True once since the last call if a peer was aligned or linked for the first time (worth
  // saving the state at once: the first alignment's time is a figure peers report).
  bool takeMilestone() { return std::exchange(milestone_, false); }
  // Before the first frame the robot time follows the replay clock (a late start is not
  // robot time 0).
  void clockAt(double robot_time_s);

  double robotTime() const { return robot_time_s_; }
  std::size_t keyframes() const { return sgraph_->keyframes().size(); }
  std::size_t rooms() const { return sgraph_->rooms().size(); }
  std::size_t planes() const { return sgraph_->planes().size(); }
  const broker::GraphBroker& broker() const { return broker_; }
  // Peers whose maps we hold in our frame (directly aligned or through a chain).
  std::vector<std::string> alignedPeers() const { return fusion_.linkedPeers(); }
  // Peers' vertices held (rooms, planes); peers the broker itself aligned us with.
  std::pair<std::size_t, std::size_t> peerVertices() const { return fusion_.peerVertices(); }
  std::size_t brokerAlignments() const;

  // Inbox: validated peer samples, converted once here (wire).
  void onRoomDescriptor(const msg::RoomDescriptor& s) override;
  void onRoomVertex(const msg::RoomVertex& s) override;
  void onPlaneVertex(const msg::PlaneVertex& s) override;
  void onRoomGeometry(const msg::RoomGeometry& s) override;
  void onAlignment(const msg::Alignment& s) override;
  void onPeerLeft(const std::string& peer) override;
  void onGeometryRequest(const msg::GeometryRequest& s);
  // A peer that started over without its state (a new incarnation).
  void onPeerRestarted(const std::string& peer);

 private:
  // Paper §III-B: the room keyframes of rooms that grew, their descriptors to the broker and out.
  void publishDescriptors();
  // Paper §III-D: our vertices that changed.
  void publishVertices();
  // Our refined alignments out; peers' vertices into our map.
  void fusePeers(double now_s);
  std::vector<slam::PlaneLandmark> activePlanes() const;
  void republish();

  const AgentConfig& config_;
  Transport& transport_;
  std::unique_ptr<input::SensorSource> source_;
  std::optional<input::SensorFrame> pending_;
  bool ended_ = false;  // the input has no more frames
  std::unique_ptr<slam::SGraph> sgraph_;
  Publisher publisher_;
  broker::GraphBroker broker_;
  fusion::PeerFusion fusion_;
  double robot_time_s_ = 0.0;
  bool played_ = false;  // a frame was played (or a saved state restored)
  bool milestone_ = false;
};

}  // namespace sgraphs::agent
