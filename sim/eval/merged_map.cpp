#include "sim/eval/merged_map.hpp"

#include <map>

#include "sim/eval/fleet_report.hpp"
#include "sim/eval/map_metrics.hpp"

namespace sgraphs::eval {

std::vector<sim::MergedMapLayer> mergedMapLayers(const std::vector<std::string>& robots,
                                                 const std::filesystem::path& run) {
  std::vector<sim::MergedMapLayer> layers;
  if (robots.empty()) return layers;
  const std::string& base = robots.front();
  std::map<std::string, Isometry3> T_base_agent{{base, Isometry3::Identity()}};
  for (const auto& [peer, a] : loadAlignments(run / base / "alignments.json", base))
    T_base_agent[peer] = a.T_self_peer;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string& name = robots[i];
    const auto frame = T_base_agent.find(name);
    if (frame == T_base_agent.end()) continue;
    const Isometry3& T = frame->second;
    sim::MergedMapLayer layer;
    layer.agent = name;
    layer.colour = i;
    AgentMap map;
    std::string error;
    if (loadMapJson((run / name / "map.json").string(), map, error)) {  // none yet: an empty layer
      for (const MapPlane& p : map.planes) {
        if (!p.source_agent.empty() && p.source_agent != name) continue;
        if (!p.vertical) continue;
        for (const auto& [a, b] : p.segments_map) layer.walls.emplace_back(T * a, T * b);
      }
      for (const MapRoom& r : map.rooms) {
        if (!r.source_agent.empty() && r.source_agent != name) continue;
        layer.rooms.emplace_back(T * r.centre_map, name + ":" + std::to_string(r.id));
      }
    }
    layers.push_back(std::move(layer));
  }
  return layers;
}

}  // namespace sgraphs::eval
