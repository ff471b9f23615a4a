// The broker in buildings whose rooms look alike (sim/): large_floor's 64 rooms share one size
// and differ by their furniture; neighbouring robots share one or two rooms. two_shared_far_apart
// (ten such rooms, two robots sharing the two at the corridor's ends) likewise. Each pair must
// align on what it shares and nothing else.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "broker/graph_broker.hpp"
#include "broker_scene.hpp"
#include "sim/scenario.hpp"
#include "sim_rooms.hpp"

namespace sgraphs {
namespace {

using broker::GraphBroker;

struct Pair {
  test::SimAgent a, b;
  Isometry3 T_a_b;
};

const sim::Simulation& simulation(const std::string& scenario) {
  static std::map<std::string, std::unique_ptr<sim::Simulation>> held;
  auto& sim = held[scenario];
  if (!sim) sim = std::make_unique<sim::Simulation>(sim::loadScenario(scenario), 1);
  return *sim;
}

Pair simulatePair(const std::string& scenario, const std::string& robot_a, const std::string& robot_b,
                  std::size_t max_keyframes) {
  const sim::Simulation& sim = simulation(scenario);
  Pair pair{test::simulateAgentRooms(sim, robot_a, 1, 0.03, max_keyframes),
            test::simulateAgentRooms(sim, robot_b, 1, 0.03, max_keyframes), Isometry3::Identity()};
  pair.T_a_b = pair.a.T_world_odom.inverse() * pair.b.T_world_odom;
  return pair;
}

std::string nameOf(const test::SimAgent& agent, broker::RoomId id) {
  for (const auto& r : agent.rooms) {
    if (r.room.room_id == id) return r.name;
  }
  return "?";
}

std::set<std::string> shared(const Pair& p) {
  std::set<std::string> a, both;
  for (const auto& r : p.a.rooms) a.insert(r.name);
  for (const auto& r : p.b.rooms) {
    if (a.count(r.name) != 0 && r.room.kind == broker::RoomKind::kFourWall) both.insert(r.name);
  }
  return both;
}

struct Robots {
  const char* scenario;
  const char* a;
  const char* b;
  std::size_t max_keyframes = 0;  // rooms from their first keyframes only (0: all of them)
};

class LookAlikeFloor : public ::testing::TestWithParam<Robots> {};

TEST_P(LookAlikeFloor, AlignsOnTheSharedRoomsOnly) {
  const Robots robots = GetParam();
  const Pair run = simulatePair(robots.scenario, robots.a, robots.b, robots.max_keyframes);
  broker::BrokerConfig ca, cb;
  ca.self_agent = "a";
  cb.self_agent = "b";
  GraphBroker a(ca), b(cb);
  const std::size_t steps = std::max(run.a.rooms.size(), run.b.rooms.size());
  int wrong = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    if (k < run.a.rooms.size()) {
      a.setOwnRoom(run.a.rooms[k].room);
      b.onPeerDescriptor(*a.ownDescriptor(run.a.rooms[k].room.room_id));
    }
    if (k < run.b.rooms.size()) {
      b.setOwnRoom(run.b.rooms[k].room);
      a.onPeerDescriptor(*b.ownDescriptor(run.b.rooms[k].room.room_id));
    }
    test::exchange(a, b, static_cast<double>(k));
    const auto ab = a.alignment("b");
    if (ab && (test::translationError(ab->T_self_peer, run.T_a_b) > 0.3 ||
               test::rotationErrorDeg(ab->T_self_peer, run.T_a_b) > 3.0)) {
      ++wrong;
    }
  }
  std::map<std::string, int> reasons;
  for (const auto& r : a.rejected()) ++reasons[r.reason];
  for (const auto& [reason, count] : reasons) std::printf("  a rejected %s: %d\n", reason.c_str(), count);
  std::printf("%s", test::describeHypotheses(a, "b").c_str());
  for (const auto& h : a.hypotheses("b")) {
    std::printf("  hyp %s <-> %s inliers %.3f content %.3f twin %d\n",
                nameOf(run.a, h.rooms.self_room).c_str(), nameOf(run.b, h.rooms.peer_room).c_str(),
                h.inlier_ratio, h.content_overlap, h.has_twin ? 1 : 0);
  }
  for (const auto& r : a.rejected()) {
    if (r.reason != "content") continue;
    for (const auto& [key, value] : r.values) {
      if (key == "content_overlap") {
        std::printf("  content-rejected %s <-> %s %.3f\n", nameOf(run.a, r.self_room).c_str(),
                    nameOf(run.b, r.peer_room).c_str(), value);
      }
    }
  }
  std::printf("shared:");
  for (const auto& s : shared(run)) std::printf(" %s", s.c_str());
  std::printf("\n");
  EXPECT_EQ(wrong, 0);
  const auto ab = a.alignment("b");
  if (shared(run).empty()) {
    EXPECT_FALSE(ab.has_value());
    return;
  }
  ASSERT_TRUE(ab.has_value());
  EXPECT_LT(test::translationError(ab->T_self_peer, run.T_a_b), 0.05);
  EXPECT_LT(test::rotationErrorDeg(ab->T_self_peer, run.T_a_b), 0.3);
  for (const auto& pair : ab->rooms) {
    EXPECT_EQ(nameOf(run.a, pair.self_room), nameOf(run.b, pair.peer_room));
  }
}

std::string robotsName(const ::testing::TestParamInfo<Robots>& info) {
  return std::string(info.param.a) + "_" + info.param.b +
         (info.param.max_keyframes > 0 ? "_first_" + std::to_string(info.param.max_keyframes) : "");
}

INSTANTIATE_TEST_SUITE_P(LargeFloor, LookAlikeFloor,
                         ::testing::Values(Robots{"large_floor", "w0", "e0"}, Robots{"large_floor", "w0", "w1"},
                                           Robots{"large_floor", "w1", "e1"}, Robots{"large_floor", "w3", "e3"},
                                           Robots{"large_floor", "e2", "e3"}, Robots{"large_floor", "e1", "e2"},
                                           Robots{"large_floor", "e0", "e3"}),
                         robotsName);
// Each room as the robot first sees it, from one keyframe at its door: partial views, some
// (r0_south_3, r1_south_4: one box each) with no content in view.
INSTANTIATE_TEST_SUITE_P(FirstViews, LookAlikeFloor,
                         ::testing::Values(Robots{"large_floor", "w0", "e1", 1}, Robots{"large_floor", "w0", "e0", 1},
                                           Robots{"large_floor", "w1", "e2", 1}),
                         robotsName);
INSTANTIATE_TEST_SUITE_P(TwoSharedFarApart, LookAlikeFloor,
                         ::testing::Values(Robots{"two_shared_far_apart", "a", "b"}), robotsName);

}  // namespace
}  // namespace sgraphs
