#include "agent/fusion/alignment_graph.hpp"

#include <limits>
#include <set>

namespace sgraphs::fusion {

namespace {

// Direction-free edge weight: fewest hops first (one hop outweighs any variance), then the
// (Ad-invariant) rotational variance.
double weight(const PoseWithCovariance& e) {
  return 1000.0 + std::min(1.0, e.covariance.bottomRightCorner<3, 3>().trace());
}

}  // namespace

void AlignmentGraph::set(const std::string& from, const std::string& to, const PoseWithCovariance& estimate) {
  if (from == to) return;
  estimates_[{from, to}] = estimate;
}

void AlignmentGraph::erase(const std::string& from, const std::string& to) { estimates_.erase({from, to}); }

std::optional<PoseWithCovariance> AlignmentGraph::estimate(const std::string& from, const std::string& to) const {
  const auto it = estimates_.find({from, to});
  if (it == estimates_.end()) return std::nullopt;
  return it->second;
}

std::optional<PoseWithCovariance> AlignmentGraph::edge(const std::string& a, const std::string& b) const {
  const bool a_first = a < b;
  const std::string& lo = a_first ? a : b;
  const std::string& hi = a_first ? b : a;
  const auto forward = estimate(lo, hi);
  const auto backward = estimate(hi, lo);
  std::optional<PoseWithCovariance> lo_hi;
  if (forward && backward) lo_hi = fused(*forward, inverted(*backward));
  else if (forward) lo_hi = forward;
  else if (backward) lo_hi = inverted(*backward);
  if (!lo_hi) return std::nullopt;
  return a_first ? *lo_hi : inverted(*lo_hi);
}

std::map<std::string, AlignmentChain> AlignmentGraph::reachable(const std::string& self) const {
  std::map<std::string, std::set<std::string>> neighbours;
  for (const auto& [key, estimate] : estimates_) {
    neighbours[key.first].insert(key.second);
    neighbours[key.second].insert(key.first);
  }
  // Dijkstra over the fused edges; the settled set is small (one node per agent).
  std::map<std::string, double> cost{{self, 0.0}};
  std::map<std::string, std::string> previous;
  std::set<std::string> settled;
  while (true) {
    std::string next;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [agent, c] : cost) {
      if (!settled.count(agent) && c < best) best = c, next = agent;
    }
    if (next.empty()) break;
    settled.insert(next);
    for (const auto& other : neighbours[next]) {
      if (settled.count(other)) continue;
      const auto e = edge(next, other);
      if (!e) continue;
      const double c = best + weight(*e);
      const auto known = cost.find(other);
      if (known == cost.end() || c < known->second) cost[other] = c, previous[other] = next;
    }
  }
  std::map<std::string, AlignmentChain> out;
  for (const auto& [target, c] : cost) {
    if (target == self) continue;
    AlignmentChain chain;
    for (std::string at = target; at != self; at = previous.at(at)) chain.agents.insert(chain.agents.begin(), at);
    chain.agents.insert(chain.agents.begin(), self);
    chain.T_self_target = *edge(chain.agents[0], chain.agents[1]);
    for (std::size_t i = 2; i < chain.agents.size(); ++i) {
      chain.T_self_target = composed(chain.T_self_target, *edge(chain.agents[i - 1], chain.agents[i]));
    }
    out[target] = std::move(chain);
  }
  return out;
}

}  // namespace sgraphs::fusion
