// Peers' vertices: the latest revision per key, one change counter per peer.
#include "agent/fusion/peer_store.hpp"

#include <gtest/gtest.h>

namespace sgraphs::fusion {
namespace {

slam::Room room(const std::string& peer, int id, int revision, double x) {
  slam::Room r;
  r.id = id;
  r.revision = revision;
  r.source_agent = peer;
  r.centre_map = Vector3(x, 0.0, 0.0);
  return r;
}

slam::PlaneLandmark plane(const std::string& peer, int id, int revision, double d) {
  slam::PlaneLandmark p;
  p.id = id;
  p.revision = revision;
  p.source_agent = peer;
  p.plane_map = Plane{Vector3::UnitX(), d};
  return p;
}

TEST(PeerStore, KeepsTheLatestRevisionPerKey) {
  PeerStore store;
  EXPECT_TRUE(store.add(room("bravo", 3, 1, 1.0)));
  EXPECT_TRUE(store.add(room("bravo", 3, 4, 2.0)));
  EXPECT_FALSE(store.add(room("bravo", 3, 2, 3.0)));  // late, older revision: dropped
  EXPECT_TRUE(store.add(room("bravo", 3, 4, 2.5)));   // the same revision again replaces
  const PeerMapLayer layer = store.layer("bravo");
  ASSERT_EQ(layer.rooms.size(), 1u);
  EXPECT_EQ(layer.rooms[0].revision, 4);
  EXPECT_DOUBLE_EQ(layer.rooms[0].centre_map.x(), 2.5);
}

TEST(PeerStore, CountsKeptVerticesPerPeer) {
  PeerStore store;
  EXPECT_EQ(store.changes("bravo"), 0u);
  store.add(room("bravo", 1, 1, 0.0));
  store.add(plane("bravo", 7, 1, 1.0));
  store.add(plane("bravo", 7, 0, 2.0));  // dropped: not a change
  store.add(plane("charlie", 7, 5, 3.0));
  EXPECT_EQ(store.changes("bravo"), 2u);
  EXPECT_EQ(store.changes("charlie"), 1u);
  // Peers number their vertices independently: the same id is another vertex.
  EXPECT_DOUBLE_EQ(store.layer("bravo").planes.at(0).plane_map.d, 1.0);
  EXPECT_DOUBLE_EQ(store.layer("charlie").planes.at(0).plane_map.d, 3.0);
}

TEST(PeerStore, LayerListsVerticesByIdAndIsEmptyForAnUnknownPeer) {
  PeerStore store;
  for (const int id : {5, 1, 3}) store.add(plane("bravo", id, 1, id));
  const PeerMapLayer layer = store.layer("bravo");
  ASSERT_EQ(layer.planes.size(), 3u);
  EXPECT_EQ(layer.planes[0].id, 1);
  EXPECT_EQ(layer.planes[2].id, 5);
  EXPECT_TRUE(store.layer("delta").rooms.empty());
  EXPECT_TRUE(store.layer("delta").planes.empty());
}

}  // namespace
}  // namespace sgraphs::fusion
