// RoomMapper persistence: a room confirmed by min_updates_to_keep updates stays in
// the map when later updates miss it, unless a detected room takes its place; rooms seen
// fewer times disappear; ids stay stable.
#include "agent/slam/room_mapper.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace sgraphs::slam {
namespace {

Room fourWall(double x, double y, std::array<int, 4> planes) {
  Room room;
  room.kind = RoomKind::kFourWall;
  room.centre_map = Vector3(x, y, 0.0);
  room.planes = planes;
  room.length_m = room.width_m = 4.0;
  return room;
}

Room corridor(double x, double y, int p0, int p1, double length_m) {
  Room room;
  room.kind = RoomKind::kTwoWall;
  room.centre_map = Vector3(x, y, 0.0);
  room.planes = {p0, p1, -1, -1};
  room.axis_map = Vector3::UnitX();
  room.length_m = length_m;
  room.width_m = 2.0;
  return room;
}

std::vector<int> ids(const RoomMapper& mapper) {
  std::vector<int> out;
  for (const Room& r : mapper.rooms()) out.push_back(r.id);
  return out;
}

const Room* byId(const RoomMapper& mapper, int id) {
  for (const Room& r : mapper.rooms())
    if (r.id == id) return &r;
  return nullptr;
}

// Detects `room` (alone, or with `others`) `times` times; returns its id.
int detect(RoomMapper& mapper, const Room& room, int times, const std::vector<Room>& others = {}) {
  int id = -1;
  for (int i = 0; i < times; ++i) {
    std::vector<Room> detections = others;
    detections.push_back(room);
    mapper.update(detections);
    const auto it = std::find_if(mapper.rooms().begin(), mapper.rooms().end(), [&](const Room& r) {
      return (r.centre_map - room.centre_map).norm() < 1e-9 && r.planes == room.planes;
    });
    EXPECT_NE(it, mapper.rooms().end());
    if (it == mapper.rooms().end()) return -1;
    if (id >= 0) {
      EXPECT_EQ(it->id, id) << "update " << i;
    }
    id = it->id;
  }
  return id;
}

TEST(RoomPersistence, AConfirmedRoomStaysWhenLaterUpdatesMissIt) {
  RoomMapper mapper{RoomMapperConfig{}};
  const Room a = fourWall(2.0, 2.0, {0, 1, 2, 3});
  const int id = detect(mapper, a, 3);
  mapper.update({});
  mapper.update({});
  ASSERT_EQ(ids(mapper), std::vector<int>{id});
  EXPECT_TRUE(byId(mapper, id)->centre_map.isApprox(a.centre_map));
  EXPECT_EQ(byId(mapper, id)->planes, a.planes);
  // A room elsewhere does not replace it.
  const int other = detect(mapper, fourWall(9.0, 2.0, {4, 5, 6, 7}), 1);
  EXPECT_NE(other, id);
  EXPECT_EQ(ids(mapper), (std::vector<int>{id, other}));
}

TEST(RoomPersistence, ARoomSeenFewerTimesDisappearsAndGetsItsIdBack) {
  RoomMapperConfig config;
  config.min_updates_to_keep = 3;
  RoomMapper mapper{config};
  const Room a = fourWall(2.0, 2.0, {0, 1, 2, 3});
  const int id = detect(mapper, a, 2);
  mapper.update({});
  EXPECT_TRUE(mapper.rooms().empty());
  const int again = detect(mapper, a, 1);
  EXPECT_EQ(again, id);
}

TEST(RoomPersistence, MinUpdatesToKeepIsTheThreshold) {
  RoomMapperConfig config;
  config.min_updates_to_keep = 5;
  RoomMapper mapper{config};
  const Room a = fourWall(2.0, 2.0, {0, 1, 2, 3});
  detect(mapper, a, 4);
  mapper.update({});
  EXPECT_TRUE(mapper.rooms().empty());
  const int id = detect(mapper, a, 1);  // fifth update: now confirmed
  mapper.update({});
  EXPECT_EQ(ids(mapper), std::vector<int>{id});
}

TEST(RoomPersistence, AKeptRoomKeepsItsIdWhenDetectedAgain) {
  RoomMapper mapper{RoomMapperConfig{}};
  Room a = fourWall(2.0, 2.0, {0, 1, 2, 3});
  const int id = detect(mapper, a, 3);
  const int other = detect(mapper, fourWall(9.0, 2.0, {4, 5, 6, 7}), 1);
  mapper.update({});
  a.centre_map.x() += 0.3;  // re-detected, slightly moved by the optimisation
  mapper.update({a});
  ASSERT_EQ(ids(mapper), std::vector<int>{id});  // `other` was seen once: gone
  EXPECT_NE(other, id);
  EXPECT_NEAR(byId(mapper, id)->centre_map.x(), 2.3, 1e-12);
  EXPECT_GT(byId(mapper, id)->revision, 0);
}

TEST(RoomPersistence, AKeptRoomIsDroppedWhenADetectedRoomTakesItsPlaceNearby) {
  RoomMapper mapper{RoomMapperConfig{}};
  const int id = detect(mapper, fourWall(2.0, 2.0, {0, 1, 2, 3}), 3);
  // Re-segmented: new planes, centre 0.6 m away (within max_centre_distance_m = 1 m).
  const Room replacement = fourWall(2.6, 2.0, {10, 11, 12, 13});
  const int new_id = detect(mapper, replacement, 1);
  EXPECT_NE(new_id, id);
  EXPECT_EQ(ids(mapper), std::vector<int>{new_id});
}

TEST(RoomPersistence, AKeptRoomIsDroppedWhenADetectedRoomSharesTwoOfItsPlanes) {
  RoomMapper mapper{RoomMapperConfig{}};
  const int id = detect(mapper, fourWall(2.0, 2.0, {0, 1, 2, 3}), 3);
  // Two of its walls, paired with others: a different room 1.5 m away.
  const int new_id = detect(mapper, fourWall(3.5, 2.0, {0, 1, 20, 21}), 1);
  EXPECT_NE(new_id, id);
  EXPECT_EQ(ids(mapper), std::vector<int>{new_id});
  // One shared wall and a far centre is a neighbour, not a replacement.
  RoomMapper neighbours{RoomMapperConfig{}};
  const int kept = detect(neighbours, fourWall(2.0, 2.0, {0, 1, 2, 3}), 3);
  const int next_door = detect(neighbours, fourWall(6.0, 2.0, {1, 30, 31, 32}), 1);
  EXPECT_EQ(ids(neighbours), (std::vector<int>{kept, next_door}));
}

TEST(RoomPersistence, AKeptCorridorIsDroppedByARoomOnItsMidLine) {
  RoomMapper mapper{RoomMapperConfig{}};
  const int id = detect(mapper, corridor(5.0, 5.0, 0, 1, 10.0), 3);
  // Along the axis within the corridor, across it within 1 m: it took the corridor's place.
  const int room = detect(mapper, fourWall(8.0, 5.4, {10, 11, 12, 13}), 1);
  EXPECT_EQ(ids(mapper), std::vector<int>{room});
  EXPECT_NE(room, id);
}

// Along a corridor only its own length is the same place: a room beyond its end (one the
// corridor leads into) does not replace a kept corridor.
TEST(RoomPersistence, ARoomBeyondACorridorsEndDoesNotReplaceIt) {
  RoomMapper mapper{RoomMapperConfig{}};
  const int id = detect(mapper, corridor(5.0, 5.0, 0, 1, 10.0), 3);  // x in [0, 10]
  const int room = detect(mapper, fourWall(14.0, 5.0, {10, 11, 12, 13}), 1);  // x in [12, 16]
  EXPECT_EQ(ids(mapper), (std::vector<int>{id, room}));
}

// When an update misses both a room and the newer confirmed room that replaced it, the
// replacement comes back (most recently seen first), not the room it replaced.
TEST(RoomPersistence, TheReplacementWinsWhenBothAreMissed) {
  RoomMapper mapper{RoomMapperConfig{}};
  detect(mapper, fourWall(2.0, 2.0, {0, 1, 2, 3}), 3);
  const int new_id = detect(mapper, fourWall(2.6, 2.0, {10, 11, 12, 13}), 3);
  mapper.update({});
  EXPECT_EQ(ids(mapper), std::vector<int>{new_id});
}

}  // namespace
}  // namespace sgraphs::slam
