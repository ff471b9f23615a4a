#include "agent/fusion/peer_fusion.hpp"

#include <utility>

namespace sgraphs::fusion {

namespace {
constexpr double kDeg = M_PI / 180.0;

// Where the broker registered in the peer's map: the centre of the matched rooms it holds.
Vector3 matchedRoomsCentre(const std::vector<broker::RoomPair>& matched, const PeerMapLayer& peer) {
  Vector3 sum = Vector3::Zero();
  int n = 0;
  for (const auto& pair : matched) {
    for (const auto& room : peer.rooms) {
      if (room.id == static_cast<int>(pair.peer_room)) sum += room.centre_map, ++n;
    }
  }
  return n > 0 ? Vector3(sum / n) : Vector3::Zero();
}
}  // namespace

PeerFusion::PeerFusion(std::string self, const FusionConfig& config)
    : self_(std::move(self)), config_(config), imports_(config) {}

void PeerFusion::heard(const std::string& peer) {
  const auto it = peers_.find(peer);
  if (it != peers_.end()) it->second.alive = true;
}

void PeerFusion::addPeerRoom(const slam::Room& room) {
  heard(room.source_agent);
  store_.add(room);
}

void PeerFusion::addPeerPlane(const slam::PlaneLandmark& plane) {
  heard(plane.source_agent);
  store_.add(plane);
}

void PeerFusion::addBrokerAlignment(const broker::Alignment& a, double now_s) {
  if (a.withdrawn) {
    withdraw(a.peer);
    return;
  }
  PeerLink& peer = peers_[a.peer];
  if (!peer.broker) peer.broker_found_s = now_s;
  peer.broker = a;
  peer.refused = false;
}

void PeerFusion::withdraw(const std::string& name) {
  PeerLink& peer = peers_[name];
  peer.broker.reset();
  peer.refused = true;
  graph_.erase(self_, name);
  graph_.erase(name, self_);
  refined_from_.erase(name);
  if (peer.own) {
    withdrawals_.push_back(broker::withdrawalOf(*peer.own, peer.own->stamp_s));
    peer.own.reset();
  }
}

bool PeerFusion::addPublishedAlignment(const broker::Alignment& a) {
  if (a.self == self_) return true;  // ours: we hold them already
  heard(a.self);
  if (a.withdrawn) {
    graph_.erase(a.self, a.peer);
    return true;
  }
  if (a.peer == self_ && peers_.count(a.self) && peers_.at(a.self).refused) return true;
  const Matrix6 covariance = 0.5 * (a.covariance + a.covariance.transpose());
  if (Eigen::LLT<Matrix6>(covariance).info() != Eigen::Success) {
    ++dropped_alignments_;
    return false;
  }
  graph_.set(a.self, a.peer, PoseWithCovariance{a.T_self_peer, covariance});
  return true;
}

void PeerFusion::peerLeft(const std::string& peer, double now_s) {
  PeerLink& link = peers_[peer];
  if (!link.alive) return;
  link.alive = false;
  link.left_s = now_s;
}

PeerFusion::State PeerFusion::state() const {
  return {store_.state(), graph_.state(), imports_.state(),
          peers_,         map_version_,   dropped_alignments_};
}

void PeerFusion::restore(State state) {
  store_.restore(std::move(state.store));
  graph_.restore(std::move(state.graph));
  imports_.restore(std::move(state.imports));
  peers_ = std::move(state.peers);
  map_version_ = state.map_version;
  dropped_alignments_ = state.dropped_alignments;
  refined_from_.clear();
  imported_from_.clear();
}

std::pair<std::size_t, std::size_t> PeerFusion::peerVertices() const {
  std::pair<std::size_t, std::size_t> n{0, 0};
  for (const auto& [name, vertices] : store_.state()) {
    n.first += vertices.rooms.size();
    n.second += vertices.planes.size();
  }
  return n;
}

std::vector<std::string> PeerFusion::linkedPeers() const {
  std::vector<std::string> out;
  for (const auto& [name, peer] : peers_) {
    if (peer.chain) out.push_back(name);
  }
  return out;
}

bool PeerFusion::moved(const Isometry3& before, const Isometry3& after) const {
  const Isometry3 delta = before.inverse() * after;
  return delta.translation().norm() > config_.republish_m ||
         rotationAngle(delta.linear()) > config_.republish_deg * kDeg;
}

FusionUpdate PeerFusion::update(const std::vector<slam::Room>& own_rooms,
                                const std::vector<slam::PlaneLandmark>& own_planes, double now_s) {
  FusionUpdate out;
  out.publish = std::move(withdrawals_);
  withdrawals_.clear();
  refine(own_rooms, own_planes, now_s, out);
  link(now_s, out);
  import(own_rooms, own_planes, now_s, out);
  return out;
}

void PeerFusion::refine(const std::vector<slam::Room>& own_rooms,
                        const std::vector<slam::PlaneLandmark>& own_planes, double now_s,
                        FusionUpdate& out) {
  // Priors: the broker's VGICP estimate where it found one (its covariance scaled below, once the
  // peer's layer is at hand), else what the graph gives (a peer's estimate of us, or a chain
  // through others).
  struct Prior {
    PoseWithCovariance T_self_peer;
    bool from_broker = false;
  };
  std::map<std::string, Prior> priors;
  for (const auto& [name, peer] : peers_) {
    if (peer.broker) priors[name] = {{peer.broker->T_self_peer, peer.broker->covariance}, true};
  }
  for (const auto& [name, chain] : graph_.reachable(self_))
    priors.try_emplace(name, Prior{chain.T_self_target, false});

  for (auto& [name, prior] : priors) {
    const Inputs inputs{store_.changes(name), map_version_, prior.T_self_peer.T};
    if (const auto last = refined_from_.find(name);
        last != refined_from_.end() && last->second == inputs)
      continue;
    refined_from_[name] = inputs;
    const PeerMapLayer layer = store_.layer(name);
    if (prior.from_broker) {
      const Vector3 pivot = matchedRoomsCentre(peers_.at(name).broker->rooms, layer);
      prior.T_self_peer.covariance =
          scaledPriorCovariance(prior.T_self_peer.covariance, pivot, config_);
    }
    const RefinedAlignment refined =
        refineAlignment(prior.T_self_peer, own_rooms, own_planes, layer, config_);
    // A chain becomes our own estimate only once our maps overlap enough to check it.
    const bool checked =
        refined.refined &&
        refined.associations.rooms.size() >=
            static_cast<std::size_t>(std::max(1, config_.chain_min_rooms)) &&
        refined.associations.planes.size() >= static_cast<std::size_t>(config_.chain_min_walls);
    if (!prior.from_broker && !checked) continue;
    if (auto estimate = ownEstimate(name, refined, now_s)) {
      graph_.set(self_, name, PoseWithCovariance{estimate->T_self_peer, estimate->covariance});
      out.publish.push_back(std::move(*estimate));
    }
  }
}

std::optional<broker::Alignment> PeerFusion::ownEstimate(const std::string& name,
                                                         const RefinedAlignment& refined,
                                                         double now_s) {
  PeerLink& peer = peers_[name];
  if (peer.own && !moved(peer.own->T_self_peer, refined.T_self_peer.T)) return std::nullopt;
  broker::Alignment a = peer.own.value_or(broker::Alignment{});
  a.self = self_;
  a.peer = name;
  a.T_self_peer = refined.T_self_peer.T;
  a.covariance = refined.T_self_peer.covariance;
  a.stamp_s = now_s;
  a.revision += 1;
  a.score = peer.broker ? peer.broker->score : 0.0;
  a.rooms.clear();
  for (const auto& [local, theirs] : refined.associations.rooms) a.rooms.push_back({local, theirs});
  if (a.rooms.empty() && peer.broker) a.rooms = peer.broker->rooms;
  peer.own = a;
  peer.own_rooms_associated = refined.associations.rooms.size();
  peer.own_walls_associated = refined.associations.planes.size();
  return a;
}

void PeerFusion::link(double now_s, FusionUpdate& out) {
  std::map<std::string, AlignmentChain> reachable = graph_.reachable(self_);
  for (auto& [name, peer] : peers_) {
    if (!peer.chain || reachable.count(name)) continue;
    peer.chain.reset();
    imports_.remove(name);
    imported_from_.erase(name);
    out.unlinked.push_back(name);
  }
  for (auto& [name, chain] : reachable) {
    PeerLink& peer = peers_[name];
    if (!peer.chain) {
      peer.linked_s = peer.updated_s = now_s;
      out.linked.push_back(name);
    } else if (moved(peer.chain->T_self_target.T, chain.T_self_target.T)) {
      peer.updated_s = now_s;
    }
    peer.chain = std::move(chain);
  }
}

void PeerFusion::import(const std::vector<slam::Room>& own_rooms,
                        const std::vector<slam::PlaneLandmark>& own_planes, double now_s,
                        FusionUpdate& out) {
  for (const auto& [name, peer] : peers_) {
    if (!peer.chain) continue;
    const Isometry3& T_self_peer = peer.chain->T_self_target.T;
    const Inputs inputs{store_.changes(name), map_version_, T_self_peer};
    if (const auto last = imported_from_.find(name);
        last != imported_from_.end() && last->second == inputs)
      continue;
    imported_from_[name] = inputs;
    for (auto& key :
         imports_.update(name, T_self_peer, store_.layer(name), own_rooms, own_planes, now_s)) {
      out.imported.push_back(std::move(key));
    }
  }
}

}  // namespace sgraphs::fusion
