// Every agent's published alignments, as one graph (beyond the paper): agents are
// nodes, an edge holds what either side estimated of the transform between them.
//
// Mutual consistency: the two estimates of a pair (a's T_a_b and b's T_b_a) are fused by one
// deterministic rule, always computed in the frame of the agent whose name sorts first, so
// two agents holding the same two samples use exactly inverse transforms (T_a_b * T_b_a = I).
// Transitivity: an agent not aligned with c directly reaches it through the chain of fused
// edges with the fewest hops (ties: the smaller rotational uncertainty), e.g. T_a_c =
// T_a_b * T_b_c. Edge weights are direction-free, so a and c pick the same chain.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/pose_with_covariance.hpp"

namespace sgraphs::fusion {

struct AlignmentChain {
  std::vector<std::string> agents;  // self ... target
  PoseWithCovariance T_self_target;  // composed along the chain
  bool direct() const { return agents.size() == 2; }
};

class AlignmentGraph {
 public:
  // `from`'s estimate of T_from_to; replaces its previous one.
  void set(const std::string& from, const std::string& to, const PoseWithCovariance& estimate);
  void erase(const std::string& from, const std::string& to);
  std::optional<PoseWithCovariance> estimate(const std::string& from, const std::string& to) const;

  // The fused edge T_a_b (either or both sides' estimates), if any.
  std::optional<PoseWithCovariance> edge(const std::string& a, const std::string& b) const;
  // Every agent reachable from `self`, with its chain (self excluded).
  std::map<std::string, AlignmentChain> reachable(const std::string& self) const;

  // Every estimate, keyed (from, to) (an agent's saved state).
  using Estimates = std::map<std::pair<std::string, std::string>, PoseWithCovariance>;
  const Estimates& state() const { return estimates_; }
  void restore(Estimates estimates) { estimates_ = std::move(estimates); }

 private:
  Estimates estimates_;
};

}  // namespace sgraphs::fusion
