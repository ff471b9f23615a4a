// The broker on simulated robots (sim/): each robot in its own odometry frame, room keyframes
// from ground-truth poses and simulated VLP-16 scans, rooms revealed in the order the robots
// walk into them, the two brokers talking through the test instead of DDS.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "broker/graph_broker.hpp"
#include "broker_scene.hpp"
#include "sim/scenario.hpp"
#include "sim_rooms.hpp"

namespace sgraphs {
namespace {

using broker::GraphBroker;

struct SimRun {
  test::SimAgent a, b;
  Isometry3 T_a_b;  // ground truth: T_world_a^-1 T_world_b (start poses)
};

// Robots robot_a and robot_b of the scenario play the roles "a" and "b".
SimRun simulate(const std::string& scenario, std::uint64_t seed, const std::string& robot_a = "a",
                const std::string& robot_b = "b") {
  const sim::Simulation sim(sim::loadScenario(scenario), seed);
  const sim::GroundTruth gt = sim::groundTruthOf(sim);
  SimRun run{test::simulateAgentRooms(sim, robot_a, seed),
             test::simulateAgentRooms(sim, robot_b, seed), Isometry3::Identity()};
  run.T_a_b = gt.findRobot(robot_a)->T_world_odom.inverse() * gt.findRobot(robot_b)->T_world_odom;
  return run;
}

broker::BrokerConfig configFor(const std::string& self) {
  broker::BrokerConfig config;
  config.self_agent = self;
  return config;
}

struct Outcome {
  std::optional<broker::Alignment> a_b, b_a;
  std::set<broker::RoomId> requested_by_a;  // peer (b) rooms
  int wrong_accepted = 0;                   // alignments published far from the truth
};

// Reveals the k-th room of each robot at step k (both walk at the same pace), exchanging
// descriptors, requests and geometry after each step; checks every published alignment.
Outcome play(const SimRun& run, GraphBroker& a, GraphBroker& b) {
  Outcome outcome;
  const std::size_t steps = std::max(run.a.rooms.size(), run.b.rooms.size());
  for (std::size_t k = 0; k < steps; ++k) {
    if (k < run.a.rooms.size()) {
      const auto& room = run.a.rooms[k].room;
      a.setOwnRoom(room);
      b.onPeerDescriptor(*a.ownDescriptor(room.room_id));
    }
    if (k < run.b.rooms.size()) {
      const auto& room = run.b.rooms[k].room;
      b.setOwnRoom(room);
      a.onPeerDescriptor(*b.ownDescriptor(room.room_id));
    }
    std::vector<broker::RoomId> requested;
    test::exchange(a, b, static_cast<double>(k), &requested);
    outcome.requested_by_a.insert(requested.begin(), requested.end());
    for (const auto& [alignment, truth] :
         {std::make_pair(a.alignment("b"), run.T_a_b), std::make_pair(b.alignment("a"), run.T_a_b.inverse())}) {
      if (alignment && (test::translationError(alignment->T_self_peer, truth) > 0.3 ||
                        test::rotationErrorDeg(alignment->T_self_peer, truth) > 3.0)) {
        ++outcome.wrong_accepted;
      }
    }
  }
  outcome.a_b = a.alignment("b");
  outcome.b_a = b.alignment("a");
  return outcome;
}

std::string nameOf(const test::SimAgent& agent, broker::RoomId id) {
  for (const auto& r : agent.rooms) {
    if (r.room.room_id == id) return r.name;
  }
  return "?";
}

// Descriptor distances between every pair of same-kind rooms of the two robots (for the
// report: same room vs different rooms).
void printDistances(const std::string& scenario, const SimRun& run, const GraphBroker& a,
                    const GraphBroker& b) {
  for (const auto& ra : run.a.rooms) {
    for (const auto& rb : run.b.rooms) {
      if (ra.room.kind != rb.room.kind) continue;
      const auto da = decodeScanContext(a.ownDescriptor(ra.room.room_id)->descriptor);
      const auto db = decodeScanContext(b.ownDescriptor(rb.room.room_id)->descriptor);
      std::printf("%s distance a:%-15s b:%-15s %.3f%s\n", scenario.c_str(), ra.name.c_str(),
                  rb.name.c_str(), distance(da.descriptor, db.descriptor).distance,
                  ra.name == rb.name ? "  (same room)" : "");
    }
  }
}

// b's rooms that pass the descriptor stage against some room of a (what may be requested).
std::set<broker::RoomId> candidatesOf(const SimRun& run, const GraphBroker& a,
                                      const GraphBroker& b) {
  const auto& config = a.config();
  std::set<broker::RoomId> ids;
  for (const auto& ra : run.a.rooms) {
    for (const auto& rb : run.b.rooms) {
      const auto da = a.ownDescriptor(ra.room.room_id), db = b.ownDescriptor(rb.room.room_id);
      const Eigen::Vector2d sa = da->size_m, sb = db->size_m;
      const bool sizes_ok =
          std::abs(sa.minCoeff() - sb.minCoeff()) <= config.max_size_difference_m &&
          std::abs(sa.maxCoeff() - sb.maxCoeff()) <= config.max_size_difference_m;
      const double d = distance(decodeScanContext(da->descriptor).descriptor,
                                decodeScanContext(db->descriptor).descriptor)
                           .distance;
      if (da->kind == db->kind && sizes_ok && d <= config.descriptor_threshold) {
        ids.insert(rb.room.room_id);
      }
    }
  }
  return ids;
}

class ConstructionSite : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(ConstructionSite, AlignsOnTheCentralRoom) {
  const SimRun run = simulate("construction_site", GetParam());
  ASSERT_FALSE(run.a.rooms.empty());
  ASSERT_FALSE(run.b.rooms.empty());
  GraphBroker a(configFor("a")), b(configFor("b"));
  const Outcome outcome = play(run, a, b);
  if (GetParam() == 1) printDistances("construction_site", run, a, b);

  ASSERT_TRUE(outcome.a_b.has_value()) << test::describeRejections(a);
  const double t_err = test::translationError(outcome.a_b->T_self_peer, run.T_a_b);
  const double r_err = test::rotationErrorDeg(outcome.a_b->T_self_peer, run.T_a_b);
  std::printf("construction_site seed %lu: T_a_b error %.3f m %.3f deg, score %.3f, rooms %zu\n",
              static_cast<unsigned long>(GetParam()), t_err, r_err, outcome.a_b->score,
              outcome.a_b->rooms.size());
  EXPECT_LT(t_err, 0.05);
  EXPECT_LT(r_err, 1.0);
  ASSERT_EQ(outcome.a_b->rooms.size(), 1u);
  EXPECT_EQ(nameOf(run.a, outcome.a_b->rooms[0].self_room), "central");
  EXPECT_EQ(nameOf(run.b, outcome.a_b->rooms[0].peer_room), "central");
  EXPECT_EQ(outcome.wrong_accepted, 0);

  ASSERT_TRUE(outcome.b_a.has_value());
  EXPECT_LT(test::translationError(outcome.b_a->T_self_peer, run.T_a_b.inverse()), 0.05);
  EXPECT_LT(test::rotationErrorDeg(outcome.b_a->T_self_peer, run.T_a_b.inverse()), 1.0);

  // Geometry was asked for candidates only: b's rooms whose descriptor is within the
  // threshold of one of a's rooms of the same kind and size. Here the central room (the two
  // wings' corridors, 0.143 apart, may join it), never one of b's wing rooms.
  const std::set<broker::RoomId> candidates = candidatesOf(run, a, b);
  for (const broker::RoomId id : outcome.requested_by_a) {
    const std::string name = nameOf(run.b, id);
    std::printf("a requested b's %s\n", name.c_str());
    EXPECT_EQ(candidates.count(id), 1u) << name;
    EXPECT_TRUE(name == "central" || name == "left_corridor") << name;
  }
  EXPECT_LT(outcome.requested_by_a.size(), run.b.rooms.size());
  EXPECT_EQ(a.stats().geometry_requests_sent, outcome.requested_by_a.size());
}

INSTANTIATE_TEST_SUITE_P(Seeds, ConstructionSite, ::testing::Values(1, 2, 3));

// office_4, robots a and b: they share south_3 only; b's south_1 and a's north_2 are the same
// size with the same number of boxes, close in descriptor space (see ScenarioDescriptors).
TEST(SimulatedBroker, OfficeFloorAlignsOnTheSharedRoomOnly) {
  const SimRun run = simulate("office_4", 1);
  GraphBroker a(configFor("a")), b(configFor("b"));
  const Outcome outcome = play(run, a, b);
  std::printf("%s", test::describeHypotheses(a, "b").c_str());
  EXPECT_EQ(outcome.wrong_accepted, 0) << test::describeRejections(a);
  ASSERT_TRUE(outcome.a_b.has_value());
  const double t_err = test::translationError(outcome.a_b->T_self_peer, run.T_a_b);
  const double r_err = test::rotationErrorDeg(outcome.a_b->T_self_peer, run.T_a_b);
  std::printf("office_4 a-b: T_a_b error %.3f m %.3f deg, rooms %zu, requests %lu\n", t_err, r_err,
              outcome.a_b->rooms.size(), static_cast<unsigned long>(a.stats().geometry_requests_sent));
  EXPECT_LT(t_err, 0.05);
  EXPECT_LT(r_err, 1.0);
  for (const auto& pair : outcome.a_b->rooms) {
    EXPECT_EQ(nameOf(run.a, pair.self_room), nameOf(run.b, pair.peer_room));
  }
}

// office_4 is nearly symmetric under a half turn about the corridor's centre: north_4 lands on
// south_3 (both 5.8 m x 4 m), north_6 close to south_5, and robots starting at opposite ends
// see the corridor the same way. Pairs that share a room only (a-c: north_3) or none but
// look-alikes (c-d: north_6 is shared, south_5 looks like it) must never align wrongly.
class OfficeLookAlikes : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(OfficeLookAlikes, AWrongAlignmentIsNeverAccepted) {
  const auto [robot_a, robot_b] = GetParam();
  const SimRun run = simulate("office_4", 1, robot_a, robot_b);
  GraphBroker a(configFor("a")), b(configFor("b"));
  const Outcome outcome = play(run, a, b);
  std::printf("%s", test::describeHypotheses(a, "b").c_str());
  // Look-alike pairs refused because neither room keyframe contains the other.
  int containment = 0;
  for (const auto& r : a.rejected()) {
    if (r.reason != "containment") continue;
    ++containment;
    std::printf("  a refused %s <-> %s:", nameOf(run.a, r.self_room).c_str(),
                nameOf(run.b, r.peer_room).c_str());
    for (const auto& [key, value] : r.values) {
      if (key == "inlier_ratio" || key == "reverse_inlier_ratio" || key == "yaw_guess_deg") {
        std::printf(" %s %.3f", key.c_str(), value);
      }
    }
    std::printf("\n");
  }
  std::printf("office_4 %s-%s: %s, %s\n", robot_a, robot_b,
              outcome.a_b ? "aligned" : "none", outcome.b_a ? "aligned" : "none");
  for (const auto* alignment : {&outcome.a_b, &outcome.b_a}) {
    if (!*alignment) continue;
    for (const auto& pair : (*alignment)->rooms) {
      const bool ab = alignment == &outcome.a_b;
      std::printf("  %s room %s <-> %s\n", ab ? "a-b" : "b-a",
                  nameOf(ab ? run.a : run.b, pair.self_room).c_str(),
                  nameOf(ab ? run.b : run.a, pair.peer_room).c_str());
    }
  }
  EXPECT_EQ(outcome.wrong_accepted, 0) << test::describeRejections(a);
  // south_3 and north_4 are half-turn images of each other: a and b (a-c, b-c) see one each,
  // and the match between them passes every single-direction check.
  if (std::string(robot_b) == "c") {
    EXPECT_GE(containment, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(Pairs, OfficeLookAlikes,
                         ::testing::Values(std::make_pair("a", "c"), std::make_pair("c", "d"),
                                           std::make_pair("b", "c"), std::make_pair("b", "d")),
                         [](const auto& info) {
                           return std::string(info.param.first) + "_" + info.param.second;
                         });

class SymmetricCorridor : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(SymmetricCorridor, AWrongAlignmentIsNeverAccepted) {
  const SimRun run = simulate("symmetric_corridor", GetParam());
  GraphBroker a(configFor("a")), b(configFor("b"));
  const Outcome outcome = play(run, a, b);
  if (GetParam() == 1) printDistances("symmetric_corridor", run, a, b);
  std::map<std::string, int> reasons;
  for (const auto& r : a.rejected()) ++reasons[r.reason];
  for (const auto& [reason, count] : reasons) std::printf("  a rejected %s: %d\n", reason.c_str(), count);
  double best_inliers = 0.0;
  for (const auto& h : a.hypotheses("b")) best_inliers = std::max(best_inliers, h.inlier_ratio);
  std::printf("symmetric_corridor seed %lu: a-b %s, b-a %s, %lu hypotheses (best inlier ratio "
              "%.4f), %lu requests\n",
              static_cast<unsigned long>(GetParam()), outcome.a_b ? "aligned" : "none",
              outcome.b_a ? "aligned" : "none", static_cast<unsigned long>(a.stats().hypotheses),
              best_inliers, static_cast<unsigned long>(a.stats().geometry_requests_sent));
  EXPECT_EQ(outcome.wrong_accepted, 0);
  // The rooms really are look-alikes: matches were found (and refused), not missed.
  EXPECT_GE(a.stats().hypotheses, 2u);
}

INSTANTIATE_TEST_SUITE_P(FiveSeeds, SymmetricCorridor, ::testing::Values(1, 2, 3, 4, 5));

}  // namespace
}  // namespace sgraphs

namespace sgraphs {
namespace {

// Descriptor separation on the built-in scenarios' rooms (room keyframes from the sim, each
// robot's own frame): the same room seen by two robots is below the broker's threshold, two
// different four-wall rooms of different sizes above it. Rooms of the same size that differ
// only in furniture and door offset (office_4: north_2 and south_1, 4.8 m x 4.5 m, two boxes
// and a pillar each) can come closer: the descriptor sees shape, VGICP's inlier ratio tells
// them apart (OfficeFloorAlignsOnTheSharedRoomOnly). symmetric_corridor's rooms are
// identical by design.
class ScenarioDescriptors : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioDescriptors, SameRoomBelowDistinctRoomsAboveTheThreshold) {
  const SimRun run = simulate(GetParam(), 1);
  broker::BrokerConfig config;
  struct Described {
    std::string name;  // robot:room
    Eigen::Vector2d size;
    ScanContext descriptor;
  };
  std::vector<Described> rooms;
  for (const auto* agent : {&run.a, &run.b}) {
    for (const auto& r : agent->rooms) {
      if (r.room.kind != broker::RoomKind::kFourWall) continue;
      rooms.push_back({agent->robot + ":" + r.name, r.room.size_m,
                       ScanContext::fromPoints(r.room.points_room, config.descriptor)});
    }
  }
  double max_same = 0.0, min_distinct = 1.0;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    for (std::size_t j = i + 1; j < rooms.size(); ++j) {
      const double d = distance(rooms[i].descriptor, rooms[j].descriptor).distance;
      if (rooms[i].name.substr(2) == rooms[j].name.substr(2)) {
        max_same = std::max(max_same, d);
        EXPECT_LT(d, config.descriptor_threshold) << rooms[i].name << " " << rooms[j].name;
        continue;
      }
      const Eigen::Vector2d a = rooms[i].size, b = rooms[j].size;
      const bool same_size = std::abs(a.minCoeff() - b.minCoeff()) < 0.3 &&
                             std::abs(a.maxCoeff() - b.maxCoeff()) < 0.3;
      if (same_size) {
        std::printf("%s: same-size look-alikes %s %s: %.3f\n", GetParam(), rooms[i].name.c_str(),
                    rooms[j].name.c_str(), d);
        continue;
      }
      min_distinct = std::min(min_distinct, d);
      EXPECT_GT(d, config.descriptor_threshold) << rooms[i].name << " " << rooms[j].name;
    }
  }
  std::printf("%s: %zu four-wall room keyframes, same room max %.3f, distinct sizes min %.3f\n",
              GetParam(), rooms.size(), max_same, min_distinct);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, ScenarioDescriptors,
                         ::testing::Values("construction_site", "office_4"));

}  // namespace
}  // namespace sgraphs
