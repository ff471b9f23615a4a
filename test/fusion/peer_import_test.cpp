// Import and cross-peer de-duplication (paper §III-D) on the synthetic floor with ground truth:
// alpha holds R0 and R1, bravo R1, the corridor and R3, charlie R3 and R4. Through the true
// transforms every world room must end up in alpha's map exactly once, where it truly is.
#include "agent/fusion/peer_import.hpp"

#include <gtest/gtest.h>

#include "test/fusion/synthetic_floor.hpp"

namespace sgraphs::fusion {
namespace {

using namespace testing;

class PeerImportTest : public ::testing::Test, protected ThreeAgents {
 protected:
  Floor floor = makeFloor();
  FusionConfig config;
  MapLayer alpha = agentLayer(floor, "alpha", T_world_alpha, {kR0, kR1}, 1, localPlaneId, localRoomId);
  MapLayer bravo = agentLayer(floor, "bravo", T_world_bravo, {kR1, kCorridor, kR3}, 2, peerPlaneId, peerRoomId);
  // Charlie numbers its vertices as bravo does: the same ids from two peers are different rooms.
  MapLayer charlie = agentLayer(floor, "charlie", T_world_charlie, {kR3, kR4}, 3, peerPlaneId, peerRoomId);

  Isometry3 T_alpha(const Isometry3& T_world_peer) const { return T_world_alpha.inverse() * T_world_peer; }
  slam::MapSnapshot ownMap() const {
    slam::MapSnapshot map;
    map.agent = "alpha";
    map.rooms = alpha.rooms;
    map.planes = alpha.planes;
    return map;
  }
  void expectEveryWorldRoomOnce(const slam::MapSnapshot& map) const {
    const std::vector<int> count = worldRoomCounts(floor, T_world_alpha, map.rooms);
    for (std::size_t r = 0; r < count.size(); ++r) EXPECT_EQ(count[r], r + 1 < count.size() ? 1 : 0) << "world room " << r;
  }
};

TEST_F(PeerImportTest, TwoPeersAddEveryRoomOnceAtItsTruePlace) {
  PeerImports imports(config);
  const auto from_bravo = imports.update("bravo", T_alpha(T_world_bravo), bravo.peer(), alpha.rooms, alpha.planes, 10.0);
  const auto from_charlie =
      imports.update("charlie", T_alpha(T_world_charlie), charlie.peer(), alpha.rooms, alpha.planes, 20.0);
  EXPECT_EQ(from_bravo.size(), 3u);
  EXPECT_EQ(from_charlie.size(), 2u);
  expectEveryWorldRoomOnce(imports.withImports(ownMap()));

  // Bravo's R1 is our R1; charlie's R3 is bravo's (imported first); the rest is new to us.
  const auto& rooms = imports.rooms();
  EXPECT_EQ(rooms.at({"bravo", peerRoomId(kR1)}).local_room, localRoomId(kR1));
  EXPECT_TRUE(rooms.at({"bravo", peerRoomId(kR3)}).inMap());
  EXPECT_EQ(rooms.at({"charlie", peerRoomId(kR3)}).same_as, (PeerRoomKey{"bravo", peerRoomId(kR3)}));
  EXPECT_TRUE(rooms.at({"charlie", peerRoomId(kR4)}).inMap());
  EXPECT_DOUBLE_EQ(rooms.at({"charlie", peerRoomId(kR4)}).imported_s, 20.0);
  EXPECT_EQ(rooms.at({"charlie", peerRoomId(kR4)}).room.source_agent, "charlie");
}

TEST_F(PeerImportTest, TheFirstImportOfASharedRoomIsTheOneKept) {
  PeerImports imports(config);
  imports.update("charlie", T_alpha(T_world_charlie), charlie.peer(), alpha.rooms, alpha.planes, 10.0);
  imports.update("bravo", T_alpha(T_world_bravo), bravo.peer(), alpha.rooms, alpha.planes, 20.0);
  EXPECT_EQ(imports.rooms().at({"bravo", peerRoomId(kR3)}).same_as, (PeerRoomKey{"charlie", peerRoomId(kR3)}));
  // Re-importing charlie (its transform moved a little) does not flip the decision.
  imports.update("charlie", makePose(0.02, 0.0, 0.0, 0.0) * T_alpha(T_world_charlie), charlie.peer(), alpha.rooms,
                 alpha.planes, 30.0);
  imports.update("bravo", T_alpha(T_world_bravo), bravo.peer(), alpha.rooms, alpha.planes, 40.0);
  EXPECT_EQ(imports.rooms().at({"bravo", peerRoomId(kR3)}).same_as, (PeerRoomKey{"charlie", peerRoomId(kR3)}));
  EXPECT_DOUBLE_EQ(imports.rooms().at({"bravo", peerRoomId(kR3)}).imported_s, 20.0);  // first import's time
  expectEveryWorldRoomOnce(imports.withImports(ownMap()));
}

TEST_F(PeerImportTest, WallsAssociatedWithOursAreNotAddedTwice) {
  PeerImports imports(config);
  imports.update("bravo", T_alpha(T_world_bravo), bravo.peer(), alpha.rooms, alpha.planes, 10.0);
  const PeerAssociations& a = imports.associations("bravo");
  // R1's four walls are shared (R0 and R1 share none with the corridor: 10 cm walls, two faces).
  EXPECT_EQ(a.planes.size(), 4u);
  const slam::MapSnapshot map = imports.withImports(ownMap());
  EXPECT_EQ(map.planes.size(), alpha.planes.size() + bravo.planes.size() - a.planes.size());
  // Every added wall lies on its world wall in our frame.
  for (std::size_t i = alpha.planes.size(); i < map.planes.size(); ++i) {
    const auto& p = map.planes[i];
    EXPECT_EQ(p.source_agent, "bravo");
    bool on_a_wall = false;
    for (const auto& wall : floor.walls) {
      const Plane truth = transformPlane(T_world_alpha.inverse(), worldPlane(wall));
      on_a_wall |= truth.n.dot(p.plane_map.n) > std::cos(0.5 * kDeg) && std::abs(truth.d - p.plane_map.d) < 0.05;
    }
    EXPECT_TRUE(on_a_wall) << "plane " << p.id;
  }
}

TEST_F(PeerImportTest, AWrongTransformImportsNothingAsOurs) {
  PeerImports imports(config);
  imports.update("bravo", makePose(3.0, 0.0, 0.0, 0.0) * T_alpha(T_world_bravo), bravo.peer(), alpha.rooms,
                 alpha.planes, 10.0);
  EXPECT_TRUE(imports.associations("bravo").rooms.empty());
  EXPECT_TRUE(imports.associations("bravo").planes.empty());
  EXPECT_TRUE(imports.associations("nobody").rooms.empty());
}

}  // namespace
}  // namespace sgraphs::fusion
