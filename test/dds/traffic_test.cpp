// The wire-size estimate of common/dds/traffic against what tshark showed on loopback
// (docs/BANDWIDTH.md): one PlaneVertex sample of 200 CDR bytes was a 364-byte IP datagram,
// a RoomGeometry sample of ~32 KB one datagram 160 bytes larger than its payload.
#include <gtest/gtest.h>

#include "common/dds/traffic.hpp"

namespace sgraphs::dds {
namespace {

TEST(WireBytes, MatchesCapturedSmallSample) {
  EXPECT_EQ(wireBytes(200), 364u);  // PlaneVertex, captured
  EXPECT_EQ(wireBytes(1100) - wireBytes(100), 1000u);  // linear within one datagram
}

TEST(WireBytes, MatchesCapturedLargeSampleInOneDatagram) {
  // RoomGeometry as captured: 32187 IP bytes for 32023 CDR bytes (+ 4 encapsulation).
  EXPECT_EQ(wireBytes(32023), 32187u);
  EXPECT_EQ(wireBytes(65500 - 164), 65500u);  // the largest single DATA datagram
}

TEST(WireBytes, LargeSampleIsFragmented) {
  // A 1 MB sample goes out in 16 fragments, each with its own headers.
  EXPECT_EQ(wireBytes(1'000'000), 1'000'004u + 16u * kFragmentOverheadBytes);
  const std::uint64_t big = 300000;
  const std::uint64_t fragments = (big + 4 + kFragmentBytes - 1) / kFragmentBytes;  // 5
  EXPECT_EQ(wireBytes(big), big + 4 + fragments * kFragmentOverheadBytes);
  EXPECT_GT(wireBytes(65500), 65500u + 4u + kDatagramOverheadBytes);  // two DATA_FRAGs
  // Within 1% of the payload: headers are small next to 64 KB fragments.
  EXPECT_LT(wireBytes(big), big + big / 100);
}

TEST(SentBytes, UnicastPerReaderMulticastOnce) {
  EXPECT_EQ(sentBytes(200, 0, false), 0u);
  EXPECT_EQ(sentBytes(200, 0, true), 0u);  // nobody listening: nothing sent
  EXPECT_EQ(sentBytes(200, 3, false), 3 * 364u);
  EXPECT_EQ(sentBytes(200, 3, true), 348u);  // captured: the group datagram has no INFO_DST
  EXPECT_EQ(sentBytes(200, 2, true), sentBytes(200, 7, true));
  EXPECT_EQ(sentBytes(200, 1, true), 364u);  // captured: one reader, addressed to it (INFO_DST)
}

}  // namespace
}  // namespace sgraphs::dds
