#include "bench/bandwidth/baseline.hpp"

#include <algorithm>
#include <set>
#include <tuple>

namespace sgraphs::bandwidth {

namespace {

struct Message {
  double stamp_s;
  std::uint64_t bytes;
  bool descriptor;  // else a candidate cloud (baseline 2 only)
};

// Indices of the `k` keyframes of `peer` nearest to `query` by ring key (L2), as Scan Context's
// kd-tree would return them; keyframes without a descriptor are skipped.
std::vector<std::size_t> ringKeyNeighbours(const KeyframeSummary& query,
                                           const std::vector<KeyframeSummary>& peer,
                                           std::size_t k) {
  std::vector<std::pair<double, std::size_t>> ranked;
  if (query.descriptor.empty()) return {};
  const Eigen::VectorXd key = query.descriptor.ringKey();
  for (std::size_t j = 0; j < peer.size(); ++j) {
    if (peer[j].descriptor.empty() || peer[j].descriptor.rings() != query.descriptor.rings()) {
      continue;
    }
    ranked.emplace_back((peer[j].descriptor.ringKey() - key).squaredNorm(), j);
  }
  const std::size_t n = std::min(k, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(n), ranked.end());
  std::vector<std::size_t> out;
  for (std::size_t m = 0; m < n; ++m) out.push_back(ranked[m].second);
  return out;
}

}  // namespace

std::map<std::string, AgentBaselines> computeBaselines(
    const std::map<std::string, std::vector<KeyframeSummary>>& keyframes,
    const BaselineConfig& config, const WireModel& wire) {
  const std::uint64_t peers = keyframes.empty() ? 0 : keyframes.size() - 1;
  const std::uint64_t sc_payload =
      config.header_bytes + 4ull * static_cast<std::uint64_t>(config.scan_context.rings) *
                                static_cast<std::uint64_t>(config.scan_context.sectors);

  // Candidate pairs between every two agents, found as Scan Context does: the ring-key
  // nearest neighbours of each keyframe among the peer's, then the full distance. The later
  // keyframe's cloud goes to the peer.
  std::set<std::tuple<std::string, std::size_t, std::string>> sent;  // owner, keyframe, peer
  std::set<std::tuple<std::string, std::size_t, std::string, std::size_t>> pairs;
  for (const auto& [a, frames_a] : keyframes) {
    for (const auto& [b, frames_b] : keyframes) {
      if (a == b) continue;
      for (std::size_t i = 0; i < frames_a.size(); ++i) {
        for (const std::size_t j : ringKeyNeighbours(frames_a[i], frames_b, config.sc_ring_key_neighbours)) {
          const auto& ka = frames_a[i];
          const auto& kb = frames_b[j];
          if (distance(ka.descriptor, kb.descriptor, config.sc_search_radius_sectors).distance >=
              config.sc_threshold) {
            continue;
          }
          // Each unordered pair once, whichever side found it.
          const bool a_first = a < b;
          if (!pairs.emplace(a_first ? a : b, a_first ? i : j, a_first ? b : a, a_first ? j : i).second) {
            continue;
          }
          if (ka.stamp_s >= kb.stamp_s) {
            sent.emplace(a, i, b);
          } else {
            sent.emplace(b, j, a);
          }
        }
      }
    }
  }
  std::map<std::string, std::uint64_t> pair_count;
  for (const auto& [a, i, b, j] : pairs) {
    pair_count[a] += 1;
    pair_count[b] += 1;
  }

  std::map<std::string, AgentBaselines> out;
  for (const auto& [name, frames] : keyframes) {
    AgentBaselines& result = out[name];
    result.keyframes = frames.size();
    result.candidate_pairs = pair_count[name];
    std::vector<Message> messages;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const auto& f = frames[k];
      result.raw_clouds.add(
          f.stamp_s, peers * wire(config.header_bytes + config.bytes_per_point * f.points));
      messages.push_back({f.stamp_s, peers * wire(sc_payload), true});
    }
    for (const auto& [owner, k, peer] : sent) {
      if (owner != name) continue;
      messages.push_back(
          {frames[k].stamp_s,
           wire(config.header_bytes + config.bytes_per_point * frames[k].voxel_points), false});
    }
    std::stable_sort(messages.begin(), messages.end(),
                     [](const Message& x, const Message& y) { return x.stamp_s < y.stamp_s; });
    std::set<std::size_t> candidate_keyframes;
    for (const auto& [owner, k, peer] : sent) {
      if (owner == name) candidate_keyframes.insert(k);
    }
    result.candidate_keyframes = candidate_keyframes.size();
    for (const auto& m : messages) {
      result.keyframe_descriptors.add(m.stamp_s, m.bytes);
      (m.descriptor ? result.descriptor_bytes : result.candidate_cloud_bytes) += m.bytes;
    }
  }
  return out;
}

}  // namespace sgraphs::bandwidth
