#include "agent/daemon/peer_table.hpp"

#include <gtest/gtest.h>

namespace sgraphs::agent {
namespace {

TEST(PeerTable, JoinLeaveRejoin) {
  PeerTable table;
  auto e = table.onStatus("b", 1, "w1", 0.5);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->change, PeerChange::kJoined);
  EXPECT_FALSE(table.onStatus("b", 1, "w1", 1.5));  // a repeat is no change
  EXPECT_TRUE(table.isAlive("b"));

  e = table.onWriterLost("w1", 3.0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->change, PeerChange::kLeft);
  EXPECT_FALSE(table.isAlive("b"));
  EXPECT_TRUE(table.alive().empty());

  e = table.onStatus("b", 2, "w2", 5.0);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->change, PeerChange::kRejoined);
  EXPECT_EQ(table.history().size(), 3u);
}

TEST(PeerTable, OldWriterExpiringAfterRestartDoesNotRemoveThePeer) {
  PeerTable table;
  table.onStatus("b", 1, "w1", 0.0);
  auto e = table.onStatus("b", 2, "w2", 1.0);  // restarted before its old lease ran out
  ASSERT_TRUE(e);
  EXPECT_EQ(e->change, PeerChange::kRestarted);
  EXPECT_FALSE(table.onWriterLost("w1", 2.0));
  EXPECT_TRUE(table.isAlive("b"));
}

TEST(PeerTable, UnknownWriterIsIgnored) {
  PeerTable table;
  table.onStatus("b", 1, "w1", 0.0);
  EXPECT_FALSE(table.onWriterLost("w9", 1.0));
  EXPECT_EQ(table.alive(), std::vector<std::string>{"b"});
}

}  // namespace
}  // namespace sgraphs::agent
