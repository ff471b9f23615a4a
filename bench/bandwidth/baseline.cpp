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

}  // namespace

std::map<std::string, AgentBaselines> computeBaselines(
    const std::map<std::string, std::vector<KeyframeSummary>>& keyframes,
    const BaselineConfig& config, const WireModel& wire) {
  const std::uint64_t peers = keyframes.empty() ? 0 : keyframes.size() - 1;
  const std::uint64_t sc_payload =
      config.header_bytes + 4ull * static_cast<std::uint64_t>(config.scan_context.rings) *
                                static_cast<std::uint64_t>(config.scan_context.sectors);

  // Candidate pairs between every two agents; the later keyframe's cloud goes to the peer.
  std::set<std::tuple<std::string, std::size_t, std::string>> sent;  // owner, keyframe, peer
  std::map<std::string, std::uint64_t> pairs;
  for (auto a = keyframes.begin(); a != keyframes.end(); ++a) {
    for (auto b = std::next(a); b != keyframes.end(); ++b) {
      for (std::size_t i = 0; i < a->second.size(); ++i) {
        for (std::size_t j = 0; j < b->second.size(); ++j) {
          const auto& ka = a->second[i];
          const auto& kb = b->second[j];
          if (ka.descriptor.empty() || kb.descriptor.empty()) continue;
          const auto match =
              distance(ka.descriptor, kb.descriptor, config.sc_search_radius_sectors);
          if (match.distance >= config.sc_threshold) continue;
          pairs[a->first] += 1;
          pairs[b->first] += 1;
          if (ka.stamp_s >= kb.stamp_s) {
            sent.emplace(a->first, i, b->first);
          } else {
            sent.emplace(b->first, j, a->first);
          }
        }
      }
    }
  }

  std::map<std::string, AgentBaselines> out;
  for (const auto& [name, frames] : keyframes) {
    AgentBaselines& result = out[name];
    result.keyframes = frames.size();
    result.candidate_pairs = pairs[name];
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
