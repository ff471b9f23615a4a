// The whole-map check on synthetic rooms: an accepted alignment is withdrawn when, under it, a
// room the peer maps later lands where we mapped something else (a room of another size, part
// of one of our rooms, our corridor), and kept when the new room lies beside ours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "broker/graph_broker.hpp"
#include "broker/room_content.hpp"
#include "broker_scene.hpp"
#include "two_agents.hpp"

namespace sgraphs {
namespace {

using broker::RoomId;
using test::place;
using test::shareDescriptors;

// a and b share a 6 m x 4 m room at the world origin and map one room each of their own; a also
// maps a corridor along x north of the shared room (y 2.2 to 4.2, x -10 to 10).
struct AcceptedPair {
  test::TwoAgents s;
  std::mt19937 rng{7};
  std::optional<broker::Alignment> accepted;

  AcceptedPair() {
    const auto shared = place(test::officeRoom(6.0, 4.0), 0.0, 0.0, 0.0);
    s.a.setOwnRoom(test::ownRoomFor(shared, s.T_world_a, 1, test::centreError(rng, 0.05)));
    s.b.setOwnRoom(test::ownRoomFor(shared, s.T_world_b, 11, test::centreError(rng, 0.05)));
    s.a.setOwnRoom(test::ownRoomFor(place(test::officeRoom(4.0, 3.0), 8.0, 0.0, 0.0), s.T_world_a, 2,
                                    test::centreError(rng, 0.05)));
    s.b.setOwnRoom(test::ownRoomFor(place(test::officeRoom(10.0, 2.5), 0.0, 8.0, 0.0), s.T_world_b, 12,
                                    test::centreError(rng, 0.05)));
    broker::OwnRoom corridor = test::ownRoomFor(place(test::officeRoom(20.0, 2.0), 0.0, 3.2, 0.0), s.T_world_a, 3,
                                                test::centreError(rng, 0.05));
    corridor.kind = broker::RoomKind::kTwoWall;
    s.a.setOwnRoom(corridor);
    shareDescriptors(s.a, s.b, {1, 2, 3});
    shareDescriptors(s.b, s.a, {11, 12});
    test::exchange(s.a, s.b, 1.0);
    accepted = s.a.alignment("b");
  }

  // b maps `room` and a runs a round: the alignment a publishes for b, if any.
  std::optional<broker::Alignment> afterPeerMaps(const test::PlacedRoom& room, RoomId id = 13) {
    s.b.setOwnRoom(test::ownRoomFor(room, s.T_world_b, id, test::centreError(rng, 0.05)));
    shareDescriptors(s.b, s.a, {id});
    const broker::BrokerOutput out = s.a.step(2.0);
    const auto it = std::find_if(out.alignments.begin(), out.alignments.end(),
                                 [](const broker::Alignment& x) { return x.peer == "b"; });
    return it == out.alignments.end() ? std::nullopt : std::optional<broker::Alignment>(*it);
  }
};

// A room b maps after the alignment, and where it lands on a's map under it.
struct Contradiction {
  const char* name;
  double size_x_m, size_y_m, x_m, y_m;
};

class MapCheckWithdrawal : public ::testing::TestWithParam<Contradiction> {};

// The withdrawal goes out as the next revision, and nothing is accepted again while the
// conflict stands.
TEST_P(MapCheckWithdrawal, ThePeersNewRoomWithdrawsTheAlignment) {
  const Contradiction c = GetParam();
  AcceptedPair p;
  ASSERT_TRUE(p.accepted.has_value()) << test::describeRejections(p.s.a);
  const auto published = p.afterPeerMaps(place(test::officeRoom(c.size_x_m, c.size_y_m), c.x_m, c.y_m, 0.0));
  ASSERT_TRUE(published.has_value());
  EXPECT_TRUE(published->withdrawn);
  EXPECT_EQ(published->revision, p.accepted->revision + 1);
  EXPECT_FALSE(p.s.a.alignment("b").has_value());
  EXPECT_EQ(p.s.a.stats().alignments_withdrawn, 1u);
  test::exchange(p.s.a, p.s.b, 3.0);
  EXPECT_FALSE(p.s.a.alignment("b").has_value());
  EXPECT_EQ(p.s.a.stats().alignments_withdrawn, 1u);
}

// Of another size on a's room 2; the same size as room 2 but 2.2 m off its centre (its west
// wall runs through a's room); on a's corridor.
INSTANTIATE_TEST_SUITE_P(Contradictions, MapCheckWithdrawal,
                         ::testing::Values(Contradiction{"OtherSizeOnOurRoom", 7.0, 5.0, 8.0, 0.2},
                                           Contradiction{"AcrossPartOfOurRoom", 4.0, 3.0, 10.2, 0.0},
                                           Contradiction{"OnOurCorridor", 4.0, 3.0, 5.0, 3.7}),
                         [](const auto& info) { return std::string(info.param.name); });

// Beside the corridor (its south wall 0.2 m from the corridor's north one) and beside a's room
// 2: the map agrees, the alignment stays.
TEST(MapCheck, APeerRoomBesideOursAndBesideOurCorridorKeepsTheAlignment) {
  AcceptedPair p;
  ASSERT_TRUE(p.accepted.has_value()) << test::describeRejections(p.s.a);
  const auto published = p.afterPeerMaps(place(test::officeRoom(4.0, 3.0), -7.5, 5.9, 0.0), 13);
  EXPECT_FALSE(published.has_value() && published->withdrawn);
  const auto beside = p.afterPeerMaps(place(test::officeRoom(4.0, 3.0), 12.2, 0.0, 0.0), 14);
  EXPECT_FALSE(beside.has_value() && beside->withdrawn);
  ASSERT_TRUE(p.s.a.alignment("b").has_value());
  EXPECT_LT(test::translationError(p.s.a.alignment("b")->T_self_peer, p.s.T_a_b()), 0.05);
  EXPECT_EQ(p.s.a.stats().alignments_withdrawn, 0u);
}

// A corridor's axis from its points, at any heading in its map: to a tenth of a degree.
TEST(MapCheck, ACorridorsAxisIsFoundFromItsPointsAtAnyHeading) {
  const test::RoomSpec corridor = test::officeRoom(20.0, 2.0);
  for (const double heading_deg : {0.0, 17.0, 44.5, 90.0, 133.0}) {
    const double yaw = heading_deg * M_PI / 180.0;
    const PointCloud points = test::transformCloud(makePose(0.0, 0.0, 0.0, yaw), test::sampleRoom(corridor));
    const Eigen::Vector2d axis = broker::longAxis(points);
    const double off_deg = std::acos(std::min(1.0, std::abs(axis.dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw)))))) * 180.0 / M_PI;
    EXPECT_LT(off_deg, 0.1) << heading_deg;
  }
}

}  // namespace
}  // namespace sgraphs
