// What the usual ways of sharing maps would send on the same keyframes:
//  (1) raw map sharing: every keyframe cloud to every peer;
//  (2) descriptor-based (Swarm-SLAM / DCL-SLAM style): a Scan Context per keyframe to every
//      peer, plus the keyframe cloud at a coarse voxel size for each candidate match (a pair of
//      keyframes of two agents whose descriptor distance is below a threshold).
// Pure functions over per-keyframe summaries; the wire-size model is passed in, so that the
// baselines are charged the same RTPS/UDP/IP overhead as the agents' own samples.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/descriptor/scan_context.hpp"

namespace sgraphs::bandwidth {

struct BaselineConfig {
  std::uint64_t bytes_per_point = 16;   // float32 x, y, z, intensity
  std::uint64_t header_bytes = 64;      // agent id, keyframe id, stamp, pose (one message)
  double candidate_voxel_m = 0.5;       // clouds sent for candidate matches
  double sc_threshold = 0.2;            // Scan Context distance below which a pair is a candidate
  int sc_search_radius_sectors = 3;     // around the sector-key yaw guess (-1: all shifts)
  std::size_t sc_ring_key_neighbours = 10;  // per keyframe and peer, compared in full
  ScanContextConfig scan_context{20, 60, 20.0, 3.0};  // 20 x 60 cells, sent as float32
};

// One keyframe as the baselines see it (the cloud itself is not kept).
struct KeyframeSummary {
  double stamp_s = 0.0;
  std::uint64_t points = 0;            // full keyframe scan
  std::uint64_t voxel_points = 0;      // at candidate_voxel_m
  ScanContext descriptor;              // of the scan in the sensor frame
};

// Cumulative bytes sent by one agent, one entry per message (robot time, total so far).
struct Series {
  std::vector<double> time_s;
  std::vector<std::uint64_t> bytes;
  void add(double t, std::uint64_t b) {
    time_s.push_back(t);
    bytes.push_back((bytes.empty() ? 0 : bytes.back()) + b);
  }
  std::uint64_t total() const { return bytes.empty() ? 0 : bytes.back(); }
};

struct AgentBaselines {
  std::uint64_t keyframes = 0;
  Series raw_clouds;                      // baseline (1)
  Series keyframe_descriptors;            // baseline (2): descriptors and candidate clouds
  std::uint64_t descriptor_bytes = 0;     // part of (2): the Scan Contexts
  std::uint64_t candidate_cloud_bytes = 0;  // part of (2): the clouds of candidate matches
  std::uint64_t candidate_keyframes = 0;  // keyframes whose cloud went to at least one peer
  std::uint64_t candidate_pairs = 0;      // keyframe pairs below the threshold, with any peer
};

// Bytes on the wire for one message of `payload` bytes to one reader.
using WireModel = std::function<std::uint64_t(std::uint64_t payload)>;

// Every agent sends to every other agent (N - 1 readers). Candidates are searched as Scan
// Context does (ring-key nearest neighbours, then the full distance), from both sides. For a
// candidate pair, the owner of
// the later keyframe sends its voxelised cloud to the other agent, once per keyframe and peer
// (a lower bound: real systems also exchange clouds for rejected candidates more than once).
std::map<std::string, AgentBaselines> computeBaselines(
    const std::map<std::string, std::vector<KeyframeSummary>>& keyframes,
    const BaselineConfig& config, const WireModel& wire);

}  // namespace sgraphs::bandwidth
