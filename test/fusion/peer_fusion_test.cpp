// PeerFusion end to end on the synthetic floor with ground truth: alpha holds R0, R1 and the
// corridor; bravo R1, the corridor and R3; charlie R3 and R4. Alpha's broker aligns it with
// bravo only; bravo publishes its estimate of charlie. Alpha must refine bravo's transform to
// the truth, reach charlie through bravo, hold every world room once, and keep a departed
// peer's rooms.
#include "agent/fusion/peer_fusion.hpp"

#include <gtest/gtest.h>

#include "test/fusion/synthetic_floor.hpp"

namespace sgraphs::fusion {
namespace {

using namespace testing;

class PeerFusionTest : public ::testing::Test, protected ThreeAgents {
 protected:
  Floor floor = makeFloor();
  FusionConfig config;
  MapLayer alpha = agentLayer(floor, "alpha", T_world_alpha, {kR0, kR1, kCorridor}, 1, localPlaneId, localRoomId);
  MapLayer bravo = agentLayer(floor, "bravo", T_world_bravo, {kR1, kCorridor, kR3}, 2, peerPlaneId, peerRoomId);
  MapLayer charlie = agentLayer(floor, "charlie", T_world_charlie, {kR3, kR4}, 3, peerPlaneId, peerRoomId);
  PeerFusion fusion{"alpha", config};
  Isometry3 truth(const Isometry3& T_world_a, const Isometry3& T_world_b) const {
    return T_world_a.inverse() * T_world_b;
  }
  void receive(const MapLayer& layer) {
    for (const auto& r : layer.rooms) fusion.addPeerRoom(r);
    for (const auto& p : layer.planes) fusion.addPeerPlane(p);
  }
  broker::Alignment alignment(const std::string& self, const std::string& peer, const Isometry3& T,
                              double sigma_m = 0.05) const {
    broker::Alignment a;
    a.self = self;
    a.peer = peer;
    a.T_self_peer = T;
    a.covariance = Matrix6::Identity() * sigma_m * sigma_m;
    a.covariance.bottomRightCorner<3, 3>() = Matrix3::Identity() * std::pow(1.0 * kDeg, 2);
    a.score = 0.8;
    a.rooms = {{localRoomId(kR1), peerRoomId(kR1)}};
    a.revision = 1;
    return a;
  }
  // Bravo aligned by the broker (5 cm and 0.4 deg off: within the scaled prior's sigmas), bravo's
  // estimate of charlie (true), all vertices received.
  FusionUpdate alignAll() {
    receive(bravo);
    receive(charlie);
    fusion.addBrokerAlignment(
        alignment("alpha", "bravo", makePose(0.04, -0.03, 0.0, 0.4 * kDeg) * truth(T_world_alpha, T_world_bravo)), 5.0);
    EXPECT_TRUE(fusion.addPublishedAlignment(
        alignment("bravo", "charlie", truth(T_world_bravo, T_world_charlie), 0.01)));
    return fusion.update(alpha.rooms, alpha.planes, 6.0);
  }
  slam::MapSnapshot ownMap() const {
    slam::MapSnapshot map;
    map.rooms = alpha.rooms;
    map.planes = alpha.planes;
    return map;
  }
  void expectEveryWorldRoomOnce(const slam::MapSnapshot& map) const {
    const std::vector<int> count = worldRoomCounts(floor, T_world_alpha, map.rooms);
    for (std::size_t r = 0; r < count.size(); ++r) EXPECT_EQ(count[r], r + 1 < count.size() ? 1 : 0) << "world room " << r;
  }
  void expectNear(const Isometry3& T, const Isometry3& truth, double tolerance_m, double tolerance_deg) const {
    const Isometry3 error = truth.inverse() * T;
    EXPECT_LT(error.translation().head<2>().norm(), tolerance_m);
    EXPECT_LT(std::abs(wrapAngle(yawOf(error))), tolerance_deg * kDeg);
  }
};

TEST_F(PeerFusionTest, RefinesTheBrokersAlignmentAndPublishesIt) {
  const FusionUpdate update = alignAll();
  ASSERT_FALSE(update.publish.empty());
  const broker::Alignment& own = update.publish.front();
  EXPECT_EQ(own.self, "alpha");
  EXPECT_EQ(own.peer, "bravo");
  EXPECT_EQ(own.revision, 1u);
  EXPECT_DOUBLE_EQ(own.score, 0.8);
  expectNear(own.T_self_peer, truth(T_world_alpha, T_world_bravo), 0.02, 0.15);  // the prior: 5 cm, 0.4 deg
  const PeerLink& link = fusion.peers().at("bravo");
  EXPECT_EQ(link.own_rooms_associated, 2u);  // R1 and the corridor
  EXPECT_DOUBLE_EQ(link.broker_found_s, 5.0);
  ASSERT_TRUE(link.chain);
  EXPECT_TRUE(link.chain->direct());
}

TEST_F(PeerFusionTest, ReachesAPeerThroughAnotherAndHoldsEveryRoomOnce) {
  const FusionUpdate update = alignAll();
  EXPECT_EQ(update.linked, (std::vector<std::string>{"bravo", "charlie"}));
  const PeerLink& charlie_link = fusion.peers().at("charlie");
  ASSERT_TRUE(charlie_link.chain);
  EXPECT_EQ(charlie_link.chain->agents, (std::vector<std::string>{"alpha", "bravo", "charlie"}));
  expectNear(charlie_link.chain->T_self_target.T, truth(T_world_alpha, T_world_charlie), 0.04, 0.15);
  EXPECT_FALSE(charlie_link.own);  // our maps share no room with charlie's: nothing to check it with
  expectEveryWorldRoomOnce(fusion.withImports(ownMap()));
  EXPECT_EQ(fusion.linkedPeers(), (std::vector<std::string>{"bravo", "charlie"}));
}

TEST_F(PeerFusionTest, NothingIsRedoneWhileNothingChanged) {
  alignAll();
  const FusionUpdate again = fusion.update(alpha.rooms, alpha.planes, 7.0);
  EXPECT_TRUE(again.publish.empty());
  EXPECT_TRUE(again.linked.empty());
  EXPECT_TRUE(again.imported.empty());
  // Our map changed but not by enough to move the estimate beyond republish_m.
  fusion.mapChanged();
  EXPECT_TRUE(fusion.update(alpha.rooms, alpha.planes, 8.0).publish.empty());
}

TEST_F(PeerFusionTest, APeerThatLeftKeepsItsLinkAndItsRoomsUntilHeardAgain) {
  alignAll();
  const auto rooms_before = fusion.withImports(ownMap()).rooms.size();
  fusion.peerLeft("charlie", 42.0);
  fusion.peerLeft("charlie", 50.0);  // once gone, the first time stays
  const PeerLink& link = fusion.peers().at("charlie");
  EXPECT_FALSE(link.alive);
  EXPECT_DOUBLE_EQ(link.left_s, 42.0);
  fusion.mapChanged();
  fusion.update(alpha.rooms, alpha.planes, 60.0);
  EXPECT_EQ(fusion.withImports(ownMap()).rooms.size(), rooms_before);
  expectEveryWorldRoomOnce(fusion.withImports(ownMap()));
  EXPECT_TRUE(link.chain);
  EXPECT_TRUE(fusion.peers().at("bravo").alive);
  fusion.addPeerRoom(charlie.rooms.front());  // it is back
  EXPECT_TRUE(fusion.peers().at("charlie").alive);
}

TEST_F(PeerFusionTest, APeerThatLeftKeepsItsRoomsWhereTheyWere) {
  alignAll();
  std::map<PeerRoomKey, Vector3> before;
  for (const auto& [key, imported] : fusion.imports().rooms()) before[key] = imported.room.centre_map;
  ASSERT_FALSE(before.empty());
  fusion.peerLeft("bravo", 42.0);
  fusion.peerLeft("charlie", 42.0);
  // Our map goes on changing; theirs are frozen at their last vertices and alignment.
  for (double t = 43.0; t < 46.0; t += 1.0) {
    fusion.mapChanged();
    fusion.update(alpha.rooms, alpha.planes, t);
  }
  ASSERT_EQ(fusion.imports().rooms().size(), before.size());
  for (const auto& [key, imported] : fusion.imports().rooms()) {
    EXPECT_LT((imported.room.centre_map - before.at(key)).norm(), 1e-9) << key.first << " room " << key.second;
  }
  expectEveryWorldRoomOnce(fusion.withImports(ownMap()));
}

TEST_F(PeerFusionTest, AWithdrawnAlignmentUnlinksThePeerAndWhatChainsThroughIt) {
  alignAll();
  // Bravo publishes its estimate of us too: after the withdrawal it must not keep the link.
  EXPECT_TRUE(fusion.addPublishedAlignment(alignment("bravo", "alpha", truth(T_world_bravo, T_world_alpha))));
  const auto own_rooms = alpha.rooms.size();
  ASSERT_GT(fusion.withImports(ownMap()).rooms.size(), own_rooms);
  broker::Alignment withdrawal = *fusion.peers().at("bravo").broker;
  withdrawal.withdrawn = true;
  withdrawal.revision += 1;
  fusion.addBrokerAlignment(withdrawal, 20.0);
  const FusionUpdate update = fusion.update(alpha.rooms, alpha.planes, 21.0);

  // Peers are told: our refined estimate of bravo goes out again, withdrawn.
  ASSERT_EQ(update.publish.size(), 1u);
  EXPECT_TRUE(update.publish.front().withdrawn);
  EXPECT_EQ(update.publish.front().peer, "bravo");
  EXPECT_EQ(update.publish.front().revision, 2u);
  // Charlie was reached through bravo only: both are unlinked and their rooms and walls left.
  EXPECT_EQ(update.unlinked, (std::vector<std::string>{"bravo", "charlie"}));
  EXPECT_TRUE(fusion.linkedPeers().empty());
  const slam::MapSnapshot map = fusion.withImports(ownMap());
  EXPECT_EQ(map.rooms.size(), own_rooms);
  EXPECT_EQ(map.planes.size(), alpha.planes.size());
  EXPECT_FALSE(fusion.graph().estimate("alpha", "bravo"));
  EXPECT_FALSE(fusion.graph().estimate("bravo", "alpha"));

  // Bravo's estimate of us refreshed stays out while our broker refuses it ...
  EXPECT_TRUE(fusion.addPublishedAlignment(alignment("bravo", "alpha", truth(T_world_bravo, T_world_alpha))));
  EXPECT_TRUE(fusion.update(alpha.rooms, alpha.planes, 22.0).linked.empty());
  // ... and a new acceptance links both again, with every world room once.
  fusion.addBrokerAlignment(alignment("alpha", "bravo", truth(T_world_alpha, T_world_bravo)), 30.0);
  const FusionUpdate again = fusion.update(alpha.rooms, alpha.planes, 31.0);
  EXPECT_EQ(again.linked, (std::vector<std::string>{"bravo", "charlie"}));
  expectEveryWorldRoomOnce(fusion.withImports(ownMap()));
}

// Another agent taking back its estimate removes that edge: what chained through it goes.
TEST_F(PeerFusionTest, AWithdrawalPublishedByAnotherAgentRemovesItsEdge) {
  alignAll();
  ASSERT_TRUE(fusion.peers().at("charlie").chain);
  broker::Alignment withdrawal = alignment("bravo", "charlie", truth(T_world_bravo, T_world_charlie), 0.01);
  withdrawal.withdrawn = true;
  withdrawal.revision = 2;
  EXPECT_TRUE(fusion.addPublishedAlignment(withdrawal));
  const FusionUpdate update = fusion.update(alpha.rooms, alpha.planes, 21.0);
  EXPECT_EQ(update.unlinked, (std::vector<std::string>{"charlie"}));
  EXPECT_EQ(fusion.linkedPeers(), (std::vector<std::string>{"bravo"}));
  for (const auto& [key, imported] : fusion.imports().rooms()) EXPECT_NE(key.first, "charlie");
}

TEST_F(PeerFusionTest, AnEstimateWithABadCovarianceIsDroppedAndCounted) {
  broker::Alignment bad = alignment("bravo", "charlie", truth(T_world_bravo, T_world_charlie));
  bad.covariance(2, 2) = -1.0;
  EXPECT_FALSE(fusion.addPublishedAlignment(bad));
  EXPECT_EQ(fusion.droppedAlignments(), 1u);
  EXPECT_FALSE(fusion.graph().estimate("bravo", "charlie"));
  EXPECT_TRUE(fusion.addPublishedAlignment(alignment("alpha", "bravo", Isometry3::Identity())));  // ours: ignored
  EXPECT_FALSE(fusion.graph().estimate("alpha", "bravo"));
}

}  // namespace
}  // namespace sgraphs::fusion
