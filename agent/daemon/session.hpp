// One robot's mapping session inside the daemon: plays the input (SensorSource), runs the local
// S-Graph, publishes what changed, and runs the Graph Broker on peers' samples. Everything here
// runs on the daemon's owner thread, in order (DESIGN §3).
#pragma once

#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "agent/daemon/alignment_graph.hpp"
#include "agent/daemon/config.hpp"
#include "agent/daemon/inbox.hpp"
#include "agent/daemon/transport.hpp"
#include "agent/slam/sgraph.hpp"
#include "broker/graph_broker.hpp"
#include "agent/input/sensor_source.hpp"

namespace sgraphs::agent {

struct FoundAlignment {
  broker::Alignment alignment;
  double first_found_s = 0.0;  // robot time of the first accepted revision
};

// How we reach a peer's map: directly (our estimate and/or theirs, fused) or through others.
// What a refinement or an import of one peer was computed from: redone only when it changed.
struct FusionInputs {
  std::uint64_t peer_samples = 0;   // the peer's vertex samples taken so far
  std::uint64_t map_version = 0;    // our map's version (keyframes, final optimisation)
  Isometry3 T_self_peer = Isometry3::Identity();
  bool operator==(const FusionInputs& o) const {
    return peer_samples == o.peer_samples && map_version == o.map_version && T_self_peer.matrix() == o.T_self_peer.matrix();
  }
};

struct PeerLink {
  AlignmentChain chain;                   // self ... peer, with T_self_peer
  double first_linked_s = 0.0;            // robot time it first became reachable
  double updated_s = 0.0;
  slam::PeerAssociations associations;    // its vertices that are ours too, under the chain
  std::optional<FusionInputs> imported;   // what its import was computed from
  std::vector<slam::PlaneLandmark> planes;  // its walls new to us, in our frame
};

// What we publish of a peer: our own refined estimate of T_self_peer.
struct OwnEstimate {
  broker::Alignment alignment;            // as sent (revision counts our refinements)
  std::size_t room_associations = 0;
  std::size_t plane_associations = 0;
};

class Session : public Inbox {
 public:
  // Plays `source` (input.type sim | dataset, made by input::makeSensorSource).
  Session(const AgentConfig& config, Transport& transport,
          std::unique_ptr<input::SensorSource> source);
  ~Session() override;

  // Robot time of the next odometry frame; +inf once the input has ended.
  double nextStamp() const;
  bool ended() const { return !pending_; }
  // Processes the next frame (a keyframe triggers the per-keyframe step and publishing).
  void step();
  // One broker round at robot time now_s: geometry requests and alignments go out.
  void brokerRound(double now_s);
  // After the input: final optimisation, last publication, outputs in output.dir.
  void finish();
  void writeOutputs() const;

  double robotTime() const { return robot_time_s_; }
  std::size_t keyframes() const { return sgraph_->keyframes().size(); }
  std::size_t rooms() const { return sgraph_->rooms().size(); }
  std::size_t planes() const { return sgraph_->planes().size(); }
  const broker::GraphBroker& broker() const { return broker_; }
  // Peers whose maps we hold in our frame (directly aligned or through a chain).
  std::vector<std::string> alignedPeers() const {
    std::vector<std::string> peers;
    for (const auto& [peer, link] : links_) peers.push_back(peer);
    return peers;
  }

  // Inbox: validated peer samples.
  void onRoomDescriptor(const msg::RoomDescriptor& s) override;
  void onRoomVertex(const msg::RoomVertex& s) override;
  void onPlaneVertex(const msg::PlaneVertex& s) override;
  void onRoomGeometry(const msg::RoomGeometry& s) override;
  void onAlignment(const msg::Alignment& s) override;
  void onPeerLeft(const std::string&) override {}
  void onGeometryRequest(const msg::GeometryRequest& s);

 private:
  void publishMap();
  void updateRoomDescriptors();
  // Our estimate of each peer we can reach: T_self_peer refined by the associations it leads
  // to (prior: the broker's VGICP estimate, else the chain), published when it moved; then
  // the links to every reachable peer from the alignment graph.
  void updateAlignments(double now_s);
  void publishOwnEstimate(const std::string& peer, const slam::RefinedAlignment& refined, double now_s);
  slam::PeerMapLayer peerLayer(const std::string& peer) const;
  bool ours(const std::string& source_agent) const;  // a vertex of our own map
  std::vector<slam::Room> ownRooms() const;
  std::vector<slam::PlaneLandmark> ownPlanes() const;  // active ones
  // Paper §III-D: a linked peer's vertices re-expressed in our map frame (eqs. 4-5), the ones
  // associated with ours dropped, the rest added (once, when several peers hold the same room).
  void importPeerVertices();
  slam::MapSnapshot mapWithImports() const;

  const AgentConfig& config_;
  Transport& transport_;
  std::unique_ptr<input::SensorSource> source_;
  std::optional<input::SensorFrame> pending_;
  std::unique_ptr<slam::SGraph> sgraph_;
  broker::GraphBroker broker_;
  double robot_time_s_ = 0.0;

  // What was last published per id, so that only changes beyond a tolerance go out.
  std::map<int, slam::PlaneLandmark> published_planes_;
  std::map<int, slam::Room> published_rooms_;
  struct DescriptorState {
    std::uint32_t revision = 0;
    std::size_t keyframes = 0;
    Vector3 centre_map = Vector3::Zero();
  };
  std::map<int, DescriptorState> descriptors_;
  std::map<std::string, FoundAlignment> alignments_;          // the broker's, by peer
  AlignmentGraph graph_;                                      // everyone's published estimates
  std::map<std::string, OwnEstimate> own_estimates_;          // what we published, by peer
  std::map<std::string, PeerLink> links_;                     // peers we hold in our frame
  std::uint64_t bad_alignments_ = 0;                          // peers' alignments dropped
  std::map<std::string, std::map<std::uint64_t, msg::RoomVertex>> peer_rooms_;
  std::map<std::string, std::map<std::uint64_t, msg::PlaneVertex>> peer_planes_;
  struct Imported {
    slam::Room room;       // in our map frame, source_agent = the peer
    int local_room = -1;   // our room it was associated with, -1 = new to us
    std::pair<std::string, std::uint64_t> same_as;  // an earlier import of the same room
    double imported_s = 0.0;
  };
  std::map<std::pair<std::string, std::uint64_t>, Imported> imported_rooms_;
  std::map<std::string, FusionInputs> refined_from_;          // per peer: the last refinement's inputs
  std::map<std::string, std::uint64_t> peer_samples_;         // vertex samples taken, by peer
  std::uint64_t map_version_ = 0;                             // bumped when our map changes
  std::map<int, double> room_first_seen_s_;  // our rooms, robot time of first publication
};

}  // namespace sgraphs::agent
