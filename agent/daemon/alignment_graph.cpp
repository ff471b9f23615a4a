#include "agent/daemon/alignment_graph.hpp"

#include <limits>
#include <set>

namespace sgraphs::agent {

namespace {

Matrix6 symmetric(const Matrix6& m) { return 0.5 * (m + m.transpose()); }

// Direction-free edge weight: fewest hops first (one hop outweighs any variance), then the
// (Ad-invariant) rotational variance.
double weight(const PoseEstimate& e) {
  return 1000.0 + std::min(1.0, e.covariance.bottomRightCorner<3, 3>().trace());
}

}  // namespace

PoseEstimate inverted(const PoseEstimate& e) {
  // (T exp(xi))^-1 = T^-1 exp(-Ad_T xi).
  const Matrix6 ad = adjointSE3(e.T);
  return {e.T.inverse(), symmetric(ad * e.covariance * ad.transpose())};
}

PoseEstimate composed(const PoseEstimate& a, const PoseEstimate& b) {
  // A exp(xa) B exp(xb) = A B exp(Ad_{B^-1} xa) exp(xb).
  const Matrix6 ad = adjointSE3(b.T.inverse());
  return {a.T * b.T, symmetric(ad * a.covariance * ad.transpose() + b.covariance)};
}

PoseEstimate fused(const PoseEstimate& a, const PoseEstimate& b) {
  const Matrix6 info_a = a.covariance.inverse(), info_b = b.covariance.inverse();
  const Matrix6 info = info_a + info_b;
  if (!info.allFinite()) return a;
  const Vector6 xi_b = logSE3(a.T.inverse() * b.T);
  const Matrix6 covariance = info.inverse();
  const Vector6 xi = covariance * info_b * xi_b;
  return {a.T * expSE3(xi), symmetric(covariance)};
}

void AlignmentGraph::set(const std::string& from, const std::string& to, const PoseEstimate& estimate) {
  if (from == to) return;
  estimates_[{from, to}] = estimate;
}

void AlignmentGraph::erase(const std::string& from, const std::string& to) { estimates_.erase({from, to}); }

std::optional<PoseEstimate> AlignmentGraph::estimate(const std::string& from, const std::string& to) const {
  const auto it = estimates_.find({from, to});
  if (it == estimates_.end()) return std::nullopt;
  return it->second;
}

std::optional<PoseEstimate> AlignmentGraph::edge(const std::string& a, const std::string& b) const {
  const bool a_first = a < b;
  const std::string& lo = a_first ? a : b;
  const std::string& hi = a_first ? b : a;
  const auto forward = estimate(lo, hi);
  const auto backward = estimate(hi, lo);
  std::optional<PoseEstimate> lo_hi;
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

}  // namespace sgraphs::agent
