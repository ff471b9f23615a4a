// The broker on synthetic rooms with exact ground truth: two agents with unrelated map frames.
#include "broker/graph_broker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "broker_scene.hpp"
#include "two_agents.hpp"

namespace sgraphs {
namespace {

using broker::GraphBroker;
using broker::RoomId;
using test::place;
using test::shareDescriptors;
using test::TwoAgents;

// a sees rooms `of_a` (ids 1, 2) and b rooms `of_b` (ids 11, 12), their centres off by
// centre_sigma_m; each hears the other's descriptors, and one round of exchange follows.
void seeTwoRoomsEach(TwoAgents& s, std::mt19937& rng, double centre_sigma_m,
                     const std::array<test::PlacedRoom, 2>& of_a, const std::array<test::PlacedRoom, 2>& of_b) {
  for (int i = 0; i < 2; ++i) {
    s.a.setOwnRoom(test::ownRoomFor(of_a[i], s.T_world_a, 1 + i, test::centreError(rng, centre_sigma_m)));
    s.b.setOwnRoom(test::ownRoomFor(of_b[i], s.T_world_b, 11 + i, test::centreError(rng, centre_sigma_m)));
  }
  shareDescriptors(s.a, s.b, {1, 2});
  shareDescriptors(s.b, s.a, {11, 12});
  test::exchange(s.a, s.b, 1.0);
}

TEST(GraphBroker, OneSharedRoomAlignsTwoAgents) {
  TwoAgents s;
  std::mt19937 rng(7);
  const auto shared = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
  const std::vector<test::PlacedRoom> only_a = {place(test::officeRoom(4.0, 3.0), 8.0, 0.0, 0.0),
                                                place(test::officeRoom(9.0, 6.0), -10.0, 2.0, 0.0)};
  const std::vector<test::PlacedRoom> only_b = {place(test::officeRoom(10.0, 2.5), 0.0, 8.0, 0.0),
                                                place(test::officeRoom(5.0, 5.0), 0.0, -8.0, 0.0)};
  ASSERT_TRUE(s.a.setOwnRoom(test::ownRoomFor(shared, s.T_world_a, 1, test::centreError(rng, 0.05))));
  ASSERT_TRUE(s.b.setOwnRoom(test::ownRoomFor(shared, s.T_world_b, 11, test::centreError(rng, 0.05))));
  for (int i = 0; i < 2; ++i) {
    s.a.setOwnRoom(test::ownRoomFor(only_a[i], s.T_world_a, 2 + i, test::centreError(rng, 0.05)));
    s.b.setOwnRoom(test::ownRoomFor(only_b[i], s.T_world_b, 12 + i, test::centreError(rng, 0.05)));
  }
  shareDescriptors(s.a, s.b, {1, 2, 3});
  shareDescriptors(s.b, s.a, {11, 12, 13});

  std::vector<RoomId> requested;
  test::exchange(s.a, s.b, 1.0, &requested);
  // Geometry only for the candidate: the shared room.
  EXPECT_EQ(requested, std::vector<RoomId>{11});

  const auto a_b = s.a.alignment("b");
  ASSERT_TRUE(a_b.has_value()) << test::describeRejections(s.a);
  EXPECT_LT(test::translationError(a_b->T_self_peer, s.T_a_b()), 0.05);
  EXPECT_LT(test::rotationErrorDeg(a_b->T_self_peer, s.T_a_b()), 1.0);
  ASSERT_EQ(a_b->rooms.size(), 1u);
  EXPECT_EQ(a_b->rooms[0].self_room, 1);
  EXPECT_EQ(a_b->rooms[0].peer_room, 11);
  EXPECT_TRUE(a_b->covariance.allFinite());

  // And the other way round: b's estimate is the inverse.
  const auto b_a = s.b.alignment("a");
  ASSERT_TRUE(b_a.has_value());
  EXPECT_LT(test::translationError(b_a->T_self_peer, s.T_a_b().inverse()), 0.05);
  EXPECT_LT(test::rotationErrorDeg(b_a->T_self_peer, s.T_a_b().inverse()), 1.0);
}

TEST(GraphBroker, SecondSharedRoomRefinesTheAlignment) {
  TwoAgents s;
  std::mt19937 rng(3);
  const auto first = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
  const auto second = place(test::officeRoom(7.0, 3.5), 9.0, 1.0, M_PI / 2);
  const auto only_a = place(test::officeRoom(4.0, 3.0), -8.0, 0.0, 0.0);
  const auto only_b = place(test::officeRoom(10.0, 2.5), 0.0, 8.0, 0.0);
  s.a.setOwnRoom(test::ownRoomFor(first, s.T_world_a, 1, test::centreError(rng, 0.05)));
  s.b.setOwnRoom(test::ownRoomFor(first, s.T_world_b, 11, test::centreError(rng, 0.05)));
  s.a.setOwnRoom(test::ownRoomFor(only_a, s.T_world_a, 3, test::centreError(rng, 0.05)));
  s.b.setOwnRoom(test::ownRoomFor(only_b, s.T_world_b, 13, test::centreError(rng, 0.05)));
  shareDescriptors(s.b, s.a, {11, 13});
  shareDescriptors(s.a, s.b, {1, 3});
  test::exchange(s.a, s.b, 1.0);
  ASSERT_TRUE(s.a.alignment("b").has_value()) << test::describeRejections(s.a);
  EXPECT_EQ(s.a.alignment("b")->revision, 1u);

  s.a.setOwnRoom(test::ownRoomFor(second, s.T_world_a, 2, test::centreError(rng, 0.05)));
  s.b.setOwnRoom(test::ownRoomFor(second, s.T_world_b, 12, test::centreError(rng, 0.05)));
  shareDescriptors(s.b, s.a, {12});
  test::exchange(s.a, s.b, 2.0);
  const auto refined = s.a.alignment("b");
  ASSERT_TRUE(refined.has_value());
  EXPECT_EQ(refined->revision, 2u);
  EXPECT_EQ(refined->rooms.size(), 2u);
  EXPECT_LT(test::translationError(refined->T_self_peer, s.T_a_b()), 0.05);
  EXPECT_LT(test::rotationErrorDeg(refined->T_self_peer, s.T_a_b()), 1.0);
}

// Three identical rooms in a row; a saw the first two, b the last two. Room pairs (1, 2),
// (2, 3) and (1, 3)... all match; the true overlap (room 2) has support 1, the shifted
// hypothesis a1-b2, a2-b3 has support 2. No alignment is better than the wrong one.
TEST(GraphBroker, IdenticalRoomsInARowAreNeverAligned) {
  TwoAgents s;
  std::mt19937 rng(11);
  const test::RoomSpec spec = test::officeRoom(6.0, 4.0);
  const std::vector<test::PlacedRoom> row = {place(spec, 0.0, 0.0, 0.0), place(spec, 7.0, 0.0, 0.0),
                                             place(spec, 14.0, 0.0, 0.0)};
  seeTwoRoomsEach(s, rng, 0.05, {row[0], row[1]}, {row[1], row[2]});
  EXPECT_FALSE(s.a.alignment("b").has_value());
  EXPECT_FALSE(s.b.alignment("a").has_value());
  const auto& rejected = s.a.rejected();
  EXPECT_TRUE(std::any_of(rejected.begin(), rejected.end(), [](const auto& r) {
    return r.reason == "ambiguous" || r.reason == "repetitive";
  }));
  EXPECT_GE(s.a.stats().hypotheses, 3u);  // the matches were found, then refused
}

// Two robots' first rooms in a corridor of identical rooms: a perfect match, and nothing yet
// says the building repeats. Nothing is accepted before each agent has a second room.
TEST(GraphBroker, FirstRoomsWaitForASecondRoomEach) {
  TwoAgents s;
  std::mt19937 rng(2);
  const test::RoomSpec spec = test::officeRoom(6.0, 4.0);
  s.a.setOwnRoom(test::ownRoomFor(place(spec, 0.0, 0.0, 0.0), s.T_world_a, 1, test::centreError(rng, 0.05)));
  s.b.setOwnRoom(test::ownRoomFor(place(spec, 7.0, 0.0, 0.0), s.T_world_b, 11, test::centreError(rng, 0.05)));
  shareDescriptors(s.a, s.b, {1});
  shareDescriptors(s.b, s.a, {11});
  test::exchange(s.a, s.b, 1.0);
  EXPECT_FALSE(s.a.alignment("b").has_value());
  EXPECT_EQ(s.a.rejected().back().reason, "too_few_rooms");
  // Their second rooms are the same kind of room again: a twin on each side, never accepted.
  s.a.setOwnRoom(test::ownRoomFor(place(spec, 14.0, 0.0, 0.0), s.T_world_a, 2, test::centreError(rng, 0.05)));
  s.b.setOwnRoom(test::ownRoomFor(place(spec, 21.0, 0.0, 0.0), s.T_world_b, 12, test::centreError(rng, 0.05)));
  shareDescriptors(s.a, s.b, {2});
  shareDescriptors(s.b, s.a, {12});
  test::exchange(s.a, s.b, 2.0);
  EXPECT_FALSE(s.a.alignment("b").has_value());
  EXPECT_FALSE(s.b.alignment("a").has_value());
}

// Two bare rooms of one size match as if they were one room: content cannot tell them apart.
// a saw bare room 0 and a furnished one, b bare room 1 and another furnished one; they share
// nothing, and the bare match puts b's furnished room on no room of a's. Since a's two rooms
// are of one size, the bare room may be any room of that size: no alignment.
TEST(GraphBroker, ABareRoomOfARepeatedSizeDoesNotAlignAlone) {
  TwoAgents s;
  std::mt19937 rng(5);
  test::RoomSpec bare = test::officeRoom(6.0, 4.0);
  bare.clutter.clear();
  bare.doors[0].width_m = 2.0;  // a wide door: the half turn leaves its wall unmatched
  test::RoomSpec other = test::officeRoom(6.0, 4.0);
  other.clutter[0].min_room.x() -= 2.5;
  other.clutter[0].max_room.x() -= 2.5;
  const std::vector<test::PlacedRoom> row = {place(bare, 0.0, 0.0, 0.0), place(bare, 7.0, 0.0, 0.0),
                                             place(test::officeRoom(6.0, 4.0), 14.0, 0.0, 0.0),
                                             place(other, 35.0, 0.0, 0.0)};
  seeTwoRoomsEach(s, rng, 0.03, {row[0], row[2]}, {row[1], row[3]});
  const auto hypotheses = s.a.hypotheses("b");
  ASSERT_TRUE(std::any_of(hypotheses.begin(), hypotheses.end(), [](const auto& h) {
    return h.rooms.self_room == 1 && h.rooms.peer_room == 11 && h.content_overlap < 0.0 && h.has_twin;
  })) << test::describeHypotheses(s.a, "b");
  EXPECT_FALSE(s.a.alignment("b").has_value());
  EXPECT_FALSE(s.b.alignment("a").has_value());
}

TEST(GraphBroker, BadSamplesAreRejectedAndCounted) {
  TwoAgents s(1);  // one room each is all this test needs
  std::mt19937 rng(5);
  const auto room = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
  s.a.setOwnRoom(test::ownRoomFor(room, s.T_world_a, 1, Vector3::Zero()));
  s.b.setOwnRoom(test::ownRoomFor(room, s.T_world_b, 11, Vector3::Zero()));
  const broker::PeerRoomDescriptor good = *s.b.ownDescriptor(11);

  auto wrong_size = good;
  wrong_size.descriptor.cells.resize(100);
  EXPECT_FALSE(s.a.onPeerDescriptor(wrong_size));
  auto wrong_grid = good;
  wrong_grid.descriptor.rings = 10;
  wrong_grid.descriptor.cells.resize(600);
  EXPECT_FALSE(s.a.onPeerDescriptor(wrong_grid));
  auto nan_scale = good;
  nan_scale.descriptor.scale_m = std::nanf("");
  EXPECT_FALSE(s.a.onPeerDescriptor(nan_scale));
  auto nan_pose = good;
  nan_pose.T_map_room.translation().x() = NAN;
  EXPECT_FALSE(s.a.onPeerDescriptor(nan_pose));
  auto own = good;
  own.agent = "a";
  EXPECT_FALSE(s.a.onPeerDescriptor(own));
  auto bad_id = good;
  bad_id.room_id = -4;
  EXPECT_FALSE(s.a.onPeerDescriptor(bad_id));
  EXPECT_EQ(s.a.counters().at("descriptor_id"), 1u);
  EXPECT_EQ(s.a.counters().at("descriptor_size"), 2u);
  EXPECT_EQ(s.a.counters().at("descriptor_non_finite"), 1u);
  EXPECT_EQ(s.a.counters().at("descriptor_pose"), 1u);
  EXPECT_EQ(s.a.counters().at("descriptor_own_agent"), 1u);
  EXPECT_EQ(s.a.stats().descriptors_received, 0u);

  // Geometry of a room we know nothing of, then geometry over the bound.
  EXPECT_FALSE(s.a.onPeerGeometry(*s.b.geometryFor(11)));
  EXPECT_EQ(s.a.counters().at("geometry_unknown_room"), 1u);
  ASSERT_TRUE(s.a.onPeerDescriptor(good));
  const broker::BrokerOutput out = s.a.step(1.0);
  ASSERT_EQ(out.geometry_requests.size(), 1u);
  auto huge = *s.b.onGeometryRequest(out.geometry_requests[0], 1.0);
  huge.geometry.xyz.resize(s.a.config().max_geometry_bytes, 0);
  EXPECT_FALSE(s.a.onPeerGeometry(huge));
  EXPECT_EQ(s.a.counters().at("geometry_too_large"), 1u);
  auto ragged = *s.b.geometryFor(11);
  ragged.geometry.xyz.pop_back();
  EXPECT_FALSE(s.a.onPeerGeometry(ragged));
  EXPECT_EQ(s.a.counters().at("geometry_size"), 1u);
  EXPECT_FALSE(s.a.alignment("b").has_value());

  // The good answer still goes through afterwards.
  EXPECT_TRUE(s.a.onPeerGeometry(*s.b.geometryFor(11)));
  s.a.step(2.0);
  EXPECT_TRUE(s.a.alignment("b").has_value());

  // Requests for rooms we do not have are counted, requests for others ignored.
  EXPECT_FALSE(s.a.onGeometryRequest({"b", "a", 99, 1}, 3.0).has_value());
  EXPECT_EQ(s.a.counters().at("request_unknown_room"), 1u);
  EXPECT_FALSE(s.a.onGeometryRequest({"b", "c", 1, 1}, 3.0).has_value());
}

// a aligns with b on one shared room; then b's room changes (revision 2, centre re-estimated)
// at robot time revision_stamp_s.
void alignThenRevise(TwoAgents& s, double revision_stamp_s) {
  const auto room = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
  s.a.setOwnRoom(test::ownRoomFor(room, s.T_world_a, 1, Vector3::Zero()));
  s.b.setOwnRoom(test::ownRoomFor(room, s.T_world_b, 11, Vector3(0.02, 0.0, 0.0)));
  s.a.onPeerDescriptor(*s.b.ownDescriptor(11));
  EXPECT_EQ(test::exchange(s.a, s.b, 1.0), 1);
  ASSERT_TRUE(s.a.alignment("b").has_value());
  broker::OwnRoom revised = test::ownRoomFor(room, s.T_world_b, 11, Vector3(-0.03, 0.02, 0.0));
  revised.revision = 2;
  revised.stamp_s = revision_stamp_s;
  s.b.setOwnRoom(revised);
}

void expectAlignedWithB(const TwoAgents& s) {
  const auto a_b = s.a.alignment("b");
  ASSERT_TRUE(a_b.has_value());
  EXPECT_LT(test::translationError(a_b->T_self_peer, s.T_a_b()), 0.05);
}

// One answer per room revision serves every peer that asks within geometry_share_s, and an
// agent that hears an answer to another's request keeps it: it need not ask.
TEST(GraphBroker, OneAnswerServesEveryAskerAndOverhearersKeepIt) {
  TwoAgents s(1);
  const auto room = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
  s.a.setOwnRoom(test::ownRoomFor(room, s.T_world_a, 1, Vector3::Zero()));
  s.b.setOwnRoom(test::ownRoomFor(room, s.T_world_b, 11, Vector3(0.02, 0.0, 0.0)));
  const double share = s.b.config().geometry_share_s;
  ASSERT_TRUE(s.b.onGeometryRequest({"a", "b", 11, 1}, 10.0).has_value());
  EXPECT_FALSE(s.b.onGeometryRequest({"c", "b", 11, 1}, 10.0 + 0.5 * share).has_value());
  EXPECT_EQ(s.b.stats().geometry_shared, 1u);
  EXPECT_TRUE(s.b.onGeometryRequest({"c", "b", 11, 1}, 10.0 + 1.5 * share).has_value());

  // a never asked: the answer to c's request reaches it all the same and is kept.
  ASSERT_TRUE(s.a.onPeerDescriptor(*s.b.ownDescriptor(11)));
  EXPECT_TRUE(s.a.onPeerGeometry(*s.b.geometryFor(11)));
  EXPECT_EQ(s.a.stats().geometry_overheard, 1u);
  EXPECT_TRUE(s.a.step(1.0).geometry_requests.empty());
  s.a.step(2.0);
  expectAlignedWithB(s);
}

// A revision later than broker.geometry_refresh_s: a asks again, once.
TEST(GraphBroker, ANewPeerRevisionIsRequestedAndValidatedAgain) {
  TwoAgents s(1);
  alignThenRevise(s, s.a.config().geometry_refresh_s + 1.0);
  auto stale = *s.b.ownDescriptor(11);
  stale.revision = 1;
  EXPECT_TRUE(s.a.onPeerDescriptor(*s.b.ownDescriptor(11)));
  EXPECT_FALSE(s.a.onPeerDescriptor(stale));
  EXPECT_EQ(s.a.counters().at("descriptor_stale"), 1u);
  EXPECT_EQ(test::exchange(s.a, s.b, 2.0), 1);
  EXPECT_EQ(s.a.stats().geometry_received, 2u);
  expectAlignedWithB(s);
}

// A revision soon after the geometry we hold is validated on that geometry: no new request.
TEST(GraphBroker, ARevisionSoonAfterIsServedByTheHeldGeometry) {
  TwoAgents s(1);
  alignThenRevise(s, 0.5 * s.a.config().geometry_refresh_s);
  EXPECT_TRUE(s.a.onPeerDescriptor(*s.b.ownDescriptor(11)));
  EXPECT_EQ(test::exchange(s.a, s.b, 2.0), 0) << "no geometry request for the new revision";
  EXPECT_EQ(s.a.stats().geometry_received, 1u);
  EXPECT_EQ(s.a.stats().geometry_reused, 1u);
  expectAlignedWithB(s);
}

TEST(GraphBroker, GeometryRequestsAreRetriedThenGivenUp) {
  TwoAgents s;
  const auto room = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
  s.a.setOwnRoom(test::ownRoomFor(room, s.T_world_a, 1, Vector3::Zero()));
  s.b.setOwnRoom(test::ownRoomFor(room, s.T_world_b, 11, Vector3::Zero()));
  s.a.onPeerDescriptor(*s.b.ownDescriptor(11));
  int sent = 0;
  for (double t = 0.0; t < 60.0; t += 1.0) sent += s.a.step(t).geometry_requests.size();
  EXPECT_EQ(sent, s.a.config().max_geometry_requests);
}

}  // namespace
}  // namespace sgraphs
