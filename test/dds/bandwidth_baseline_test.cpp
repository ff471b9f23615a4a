// The bandwidth baselines on hand-made keyframes: sizes follow the stated point format and
// message header, descriptors go to every peer, candidate clouds once per keyframe and peer.
#include <gtest/gtest.h>

#include "bench/bandwidth/baseline.hpp"

namespace sgraphs::bandwidth {
namespace {

// A descriptor with one occupied ring: the same ring matches at any yaw (distance 0), two
// different rings never (orthogonal columns, distance 1).
ScanContext oneRing(int ring) {
  Eigen::MatrixXd cells = Eigen::MatrixXd::Zero(20, 60);
  cells.row(ring).setConstant(2.0);
  return ScanContext(cells, 20.0);
}

KeyframeSummary keyframe(double t, std::uint64_t points, std::uint64_t voxels, int ring) {
  return KeyframeSummary{t, points, voxels, oneRing(ring)};
}

const WireModel kPayloadOnly = [](std::uint64_t payload) { return payload; };

TEST(BandwidthBaseline, RawCloudsAreEveryKeyframeToEveryPeer) {
  BaselineConfig config;
  std::map<std::string, std::vector<KeyframeSummary>> frames;
  frames["a"] = {keyframe(1.0, 1000, 100, 0), keyframe(2.0, 2000, 200, 10)};
  frames["b"] = {keyframe(1.5, 500, 50, 19)};
  frames["c"] = {};
  const auto result = computeBaselines(frames, config, kPayloadOnly);
  // Two peers each: (64 + 16 * points) per keyframe per peer.
  EXPECT_EQ(result.at("a").raw_clouds.total(), 2u * ((64 + 16000) + (64 + 32000)));
  EXPECT_EQ(result.at("b").raw_clouds.total(), 2u * (64 + 8000));
  EXPECT_EQ(result.at("c").raw_clouds.total(), 0u);
  ASSERT_EQ(result.at("a").raw_clouds.time_s.size(), 2u);
  EXPECT_DOUBLE_EQ(result.at("a").raw_clouds.time_s[1], 2.0);
}

TEST(BandwidthBaseline, CandidateCloudsOncePerKeyframeAndPeer) {
  BaselineConfig config;
  std::map<std::string, std::vector<KeyframeSummary>> frames;
  // a's second keyframe matches both of b's (same descriptor), later than both: a sends it
  // once; a's first keyframe matches nothing.
  frames["a"] = {keyframe(1.0, 1000, 100, 0), keyframe(5.0, 1000, 300, 7)};
  frames["b"] = {keyframe(2.0, 1000, 50, 7), keyframe(3.0, 1000, 60, 7)};
  const auto result = computeBaselines(frames, config, kPayloadOnly);
  const std::uint64_t descriptor = 64 + 4 * 20 * 60;
  const auto& a = result.at("a");
  EXPECT_EQ(a.candidate_pairs, 2u);
  EXPECT_EQ(a.candidate_keyframes, 1u);
  EXPECT_EQ(a.descriptor_bytes, 2 * descriptor);
  EXPECT_EQ(a.candidate_cloud_bytes, 64 + 16u * 300);
  EXPECT_EQ(a.keyframe_descriptors.total(), 2 * descriptor + 64 + 16u * 300);
  const auto& b = result.at("b");
  EXPECT_EQ(b.candidate_keyframes, 0u);
  EXPECT_EQ(b.keyframe_descriptors.total(), 2 * descriptor);
  // Cumulative and in time order.
  for (std::size_t i = 1; i < a.keyframe_descriptors.bytes.size(); ++i) {
    EXPECT_GE(a.keyframe_descriptors.bytes[i], a.keyframe_descriptors.bytes[i - 1]);
    EXPECT_GE(a.keyframe_descriptors.time_s[i], a.keyframe_descriptors.time_s[i - 1]);
  }
}

}  // namespace
}  // namespace sgraphs::bandwidth
