// Twins (broker/look_alikes): by the matches a peer's rooms made, and by content among our own
// rooms (synthetic furnished rooms: same walls, the same box or another).
#include <gtest/gtest.h>

#include "broker/look_alikes.hpp"
#include "common/registration/voxel_grid.hpp"

namespace sgraphs {
namespace {

broker::MatchHypothesis match(broker::RoomId self, broker::RoomId peer) {
  broker::MatchHypothesis h;
  h.rooms = {self, peer};
  return h;
}

TEST(LookAlikes, APeerRoomMatchingTwoOfOursMakesBothMatchesTwins) {
  std::vector<broker::MatchHypothesis> hs{match(1, 10), match(2, 10), match(3, 11)};
  broker::markTwins(hs, {});
  EXPECT_TRUE(hs[0].has_twin);
  EXPECT_TRUE(hs[1].has_twin);
  EXPECT_FALSE(hs[2].has_twin);
  // Two of the peer's rooms matching one of ours, and one of ours known to have a twin.
  hs = {match(1, 10), match(1, 11), match(3, 12), match(4, 13)};
  broker::markTwins(hs, {4});
  EXPECT_TRUE(hs[0].has_twin);
  EXPECT_TRUE(hs[1].has_twin);
  EXPECT_FALSE(hs[2].has_twin);
  EXPECT_TRUE(hs[3].has_twin);
  // Two yaws of one pair are not twins of each other.
  hs = {match(1, 10), match(1, 10)};
  broker::markTwins(hs, {});
  EXPECT_FALSE(hs[0].has_twin);
  EXPECT_FALSE(hs[1].has_twin);
}

// Rooms too bare for their content to be compared are twins of every room of their size.
TEST(LookAlikes, ABareMatchIsATwinWhereItsSizeRepeats) {
  broker::BrokerConfig config;
  const std::set<broker::RoomId> own = broker::sizesRepeated(
      {{1, broker::RoomKind::kFourWall, {5.8, 5.0}}, {2, broker::RoomKind::kFourWall, {5.0, 5.8}},
       {3, broker::RoomKind::kFourWall, {4.0, 3.0}}, {4, broker::RoomKind::kTwoWall, {5.8, 5.0}}},
      config);
  EXPECT_EQ(own, (std::set<broker::RoomId>{1, 2}));  // the corridor is of another kind
  std::vector<broker::MatchHypothesis> hs{match(1, 10), match(3, 11), match(2, 12), match(5, 13)};
  hs[2].content_overlap = 0.95;  // furniture that registers vouches for the match
  hs[3].four_wall = false;       // a corridor: never decides, its size does not matter here
  broker::markTwins(hs, {}, own, {11});
  EXPECT_TRUE(hs[0].has_twin);   // bare, and our room 1 has the size of our room 2
  EXPECT_TRUE(hs[1].has_twin);   // bare, and the peer's room 11 has a look-alike on its map
  EXPECT_FALSE(hs[2].has_twin);  // room 2's size repeats, but its content was compared
  EXPECT_FALSE(hs[3].has_twin);
  broker::markTwins(hs, {}, own, {});
  EXPECT_FALSE(hs[1].has_twin);  // bare, of a size seen once on either map
}

// A 6 m x 5 m room sampled every 5 cm (walls 2.5 m high, floor), a box face at box_x.
PointCloud furnished(double box_x, double box_y) {
  PointCloud points;
  for (double a = -3.0; a <= 3.0; a += 0.05) {
    for (double z = 0.0; z <= 2.5; z += 0.05) {
      points.emplace_back(a, -2.5, z);
      points.emplace_back(a, 2.5, z);
    }
    for (double b = -2.5; b <= 2.5; b += 0.05) points.emplace_back(a, b, 0.0);
  }
  for (double b = -2.5; b <= 2.5; b += 0.05) {
    for (double z = 0.0; z <= 2.5; z += 0.05) {
      points.emplace_back(-3.0, b, z);
      points.emplace_back(3.0, b, z);
    }
  }
  // A box against the east wall (the west for negative box_x): its face and its top.
  const double wall = box_x > 0 ? 3.0 : -3.0;
  for (double y = box_y - 0.5; y <= box_y + 0.5; y += 0.05) {
    for (double z = 0.0; z <= 1.0; z += 0.05) points.emplace_back(box_x, y, z);
    for (double x = std::min(box_x, wall); x <= std::max(box_x, wall); x += 0.05) {
      points.emplace_back(x, y, 1.0);
    }
  }
  return points;
}

struct Room {
  broker::OwnRoom room;
  ScanContext descriptor;
  broker::PreparedRoom prepared;
};

Room ownRoom(broker::RoomId id, const PointCloud& points, const broker::BrokerConfig& config) {
  Room r;
  r.room.room_id = id;
  r.room.revision = 1;
  r.room.points_room = voxelDownsample(points, config.geometry_voxel_m);
  r.room.size_m = {6.0, 5.0};
  r.descriptor = ScanContext::fromPoints(points, config.descriptor);
  r.prepared = broker::prepareRoom(r.room.points_room, r.room.size_m, config);
  return r;
}

TEST(LookAlikes, OurRoomsAreTwinsWhenTheirFurnitureRegistersNotWhenItIsElsewhere) {
  broker::BrokerConfig config;
  const Room a = ownRoom(1, furnished(2.2, -1.0), config);
  const Room same = ownRoom(2, furnished(2.2, -1.0), config);
  // The box 2.3 m along the same wall: neither the identity nor the half turn (the room is
  // symmetric) brings it onto the first.
  const Room moved = ownRoom(3, furnished(2.2, 1.3), config);
  auto views = [](std::initializer_list<const Room*> rooms) {
    std::vector<broker::OwnRoomView> v;
    for (const Room* r : rooms) v.push_back({&r->room, &r->descriptor, &r->prepared});
    return v;
  };
  broker::OwnLookAlikes look_alikes;
  std::size_t registrations = 0;
  EXPECT_EQ(look_alikes.update(views({&a, &same}), config, registrations),
            (std::set<broker::RoomId>{1, 2}));
  EXPECT_GT(registrations, 0u);
  // Checked once per pair of revisions.
  const std::size_t before = registrations;
  look_alikes.update(views({&a, &same}), config, registrations);
  EXPECT_EQ(registrations, before);
  EXPECT_TRUE(look_alikes.update(views({&a, &moved}), config, registrations).empty());
}

}  // namespace
}  // namespace sgraphs
