// The wire-size estimate of common/dds/traffic: payload plus per-datagram headers, with the
// number of datagrams following Fast DDS' fragmentation.
#include <gtest/gtest.h>

#include "common/dds/traffic.hpp"

namespace sgraphs::dds {
namespace {

TEST(WireBytes, SmallSampleIsOneDatagram) {
  const auto small = wireBytes(100);
  EXPECT_GT(small, 100u + 4u);
  EXPECT_LT(small, 100u + 200u);
  // Linear in the payload while it fits one datagram.
  EXPECT_EQ(wireBytes(1100) - small, 1000u);
}

TEST(WireBytes, LargeSampleIsFragmented) {
  // Each extra datagram costs its headers again: more than the payload alone.
  const std::uint64_t big = 300000;
  const auto bytes = wireBytes(big);
  EXPECT_GT(bytes - big, 4u * (wireBytes(100) - 100u));
  EXPECT_LT(bytes, big + big / 10);
}

}  // namespace
}  // namespace sgraphs::dds
