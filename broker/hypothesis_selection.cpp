#include "broker/hypothesis_selection.hpp"

#include <algorithm>
#include <numeric>

#include "common/pose_with_covariance.hpp"

namespace sgraphs::broker {
namespace {

bool compatible(const MatchHypothesis& a, const MatchHypothesis& b,
                const ConsistencyConfig& config) {
  // One-to-one: a room cannot be matched to two rooms of the other agent in one hypothesis.
  if (a.rooms.self_room == b.rooms.self_room || a.rooms.peer_room == b.rooms.peer_room) {
    return false;
  }
  return transformsAgree(a.T_self_peer, b.T_self_peer, config.translation_m, config.rotation_rad);
}

}  // namespace

bool transformsAgree(const Isometry3& a, const Isometry3& b, double translation_m,
                     double rotation_rad) {
  const Isometry3 delta = a.inverse() * b;
  return delta.translation().norm() <= translation_m && rotationAngle(delta.linear()) <= rotation_rad;
}

Selection selectConsistentSet(const std::vector<MatchHypothesis>& hypotheses,
                              const ConsistencyConfig& config) {
  Selection selection;
  if (hypotheses.empty()) {
    selection.reason = "no_hypotheses";
    return selection;
  }
  // Best first, so that greedy sets grow from good matches.
  std::vector<std::size_t> order(hypotheses.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return hypotheses[a].inlier_ratio > hypotheses[b].inlier_ratio;
  });

  // One greedy agreeing set per seed: exact maximum cliques are not needed for the handful of
  // hypotheses a pair of agents produces, and every seed gets its own chance.
  std::vector<std::vector<std::size_t>> sets;
  for (const std::size_t seed : order) {
    std::vector<std::size_t> set{seed};
    for (const std::size_t j : order) {
      if (j == seed) continue;
      const bool fits = std::all_of(set.begin(), set.end(), [&](std::size_t m) {
        return compatible(hypotheses[m], hypotheses[j], config);
      });
      if (fits) set.push_back(j);
    }
    sets.push_back(std::move(set));
  }
  auto quality = [&](const std::vector<std::size_t>& set) {
    double q = 0.0;
    for (const std::size_t m : set) q += hypotheses[m].inlier_ratio;
    return q;
  };
  auto support = [&](const std::vector<std::size_t>& set) {
    return static_cast<std::size_t>(std::count_if(
        set.begin(), set.end(), [&](std::size_t m) { return hypotheses[m].four_wall; }));
  };
  std::size_t best = 0;
  for (std::size_t i = 1; i < sets.size(); ++i) {
    const std::size_t si = support(sets[i]), sb = support(sets[best]);
    if (si > sb || (si == sb && quality(sets[i]) > quality(sets[best]))) best = i;
  }
  const Isometry3& T_best = hypotheses[sets[best].front()].T_self_peer;
  std::size_t runner_up = 0;
  for (const auto& set : sets) {
    const bool distinct =
        !transformsAgree(T_best, hypotheses[set.front()].T_self_peer,
                         config.distinct_factor * config.translation_m,
                         config.distinct_factor * config.rotation_rad);
    if (!distinct) continue;
    ++selection.rival_sets;
    if (selection.runner_up.empty() || support(set) > runner_up) {
      runner_up = support(set);
      selection.runner_up = set;
    }
  }
  selection.members = sets[best];
  selection.support = support(sets[best]);
  selection.runner_up_support = runner_up;
  const bool repetitive = std::any_of(selection.members.begin(), selection.members.end(),
                                      [&](std::size_t m) { return hypotheses[m].has_twin; });
  if (selection.support < static_cast<std::size_t>(std::max(config.min_support, 1))) {
    selection.reason = "support";
  } else if (repetitive &&
             (selection.support < static_cast<std::size_t>(config.min_support_repetitive) ||
              runner_up > 0)) {
    selection.reason = "repetitive";
  } else if (static_cast<double>(runner_up) >=
             config.runner_up_ratio * static_cast<double>(selection.support)) {
    selection.reason = "ambiguous";
  } else {
    selection.accepted = true;
  }
  return selection;
}

Matrix6 informationOfAlignment(const Matrix6& H_room, const Isometry3& T_peermap_peerroom) {
  const Matrix6 ad_inv = adjointSE3(T_peermap_peerroom.inverse());
  return ad_inv.transpose() * H_room * ad_inv;
}

FusedEstimate fuseHypotheses(const std::vector<MatchHypothesis>& hypotheses,
                             const std::vector<std::size_t>& members) {
  FusedEstimate fused;
  if (members.empty()) return fused;
  // Reference: the member with the best inlier ratio.
  std::size_t ref = members.front();
  for (const std::size_t m : members) {
    if (hypotheses[m].inlier_ratio > hypotheses[ref].inlier_ratio) ref = m;
  }
  std::vector<WeightedPose> estimates;
  double score = 0.0;
  for (const std::size_t m : members) {
    estimates.push_back({hypotheses[m].T_self_peer, hypotheses[m].information});
    score += hypotheses[m].inlier_ratio;
  }
  // A tiny ridge keeps a direction no member observes (a corridor's axis) at the reference.
  const PoseWithCovariance mean = fusePoses(hypotheses[ref].T_self_peer, estimates, 1e-9);
  fused.T_self_peer = mean.T;
  fused.covariance = mean.covariance;
  fused.score = score / static_cast<double>(members.size());
  return fused;
}

}  // namespace sgraphs::broker
