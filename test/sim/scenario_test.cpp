// Scenario files: each kind of mistake fails with its message; built-in scenarios have the
// shape the issue asks for.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "sim/ground_truth.hpp"
#include "sim/sensor_sources.hpp"
#include "sim/simulation.hpp"
#include "sim_test_util.hpp"

namespace sgraphs::sim {
namespace {

// Two rooms joined by a door, one robot walking both.
const char* kGood = R"(
name: two_rooms
building: {seed: 3, ceiling_height: 2.8, wall_thickness: 0.2}
rooms:
  - {name: A, min: [0, 0], max: [5, 4], doors: [east]}
  - {name: B, min: [5.2, 0], max: [10, 4]}
robots:
  - {name: r, start: {position: [2.5, 2.0], yaw_deg: 0}, rooms: [A, B]}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Parses and builds (building, routes): where every check happens.
std::string errorOf(const std::string& yaml) {
  try {
    Simulation sim(parseScenario(yaml, "bad.yaml"), 1);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, TheGoodOneBuildsAndWalksBothRooms) {
  ASSERT_EQ(errorOf(kGood), "");
  const Simulation sim(parseScenario(kGood, "good.yaml"), 1);
  const RobotRun& run = *sim.robot("r");
  EXPECT_EQ(run.route.rooms_visited, (std::vector<std::string>{"A", "B"}));
  ASSERT_EQ(sim.building().doors.size(), 1u);
  // Walking speed and 10 Hz frames.
  for (std::size_t k = 1; k < run.frames(); ++k) {
    const double step = (run.T_world_sensor[k].translation() - run.T_world_sensor[k - 1].translation()).norm();
    ASSERT_LE(step, 0.8 * 0.1 + 1e-9);
    EXPECT_NEAR(run.T_world_sensor[k].translation().z(), 0.6, 1e-12);
  }
}

TEST(Scenario, ADoorDeclaredFromBothSidesIsOneDoorAndTransitRoomsCountAsVisited) {
  const std::string both = replaced(kGood, "max: [10, 4]}", "max: [10, 4], doors: [west]}");
  const Simulation sim(parseScenario(both, "both.yaml"), 1);
  EXPECT_EQ(sim.building().doors.size(), 1u);
  // A - B - C in a row; a robot assigned A and C walks through B.
  const std::string chain = replaced(replaced(both, "max: [10, 4], doors: [west]}",
                                              "max: [10, 4], doors: [west, east]}\n  - {name: C, min: [10.2, 0], max: [14, 4]}"),
                                     "rooms: [A, B]", "rooms: [A, C]");
  const Simulation chained(parseScenario(chain, "chain.yaml"), 1);
  EXPECT_EQ(chained.robot("r")->route.rooms_visited, (std::vector<std::string>{"A", "B", "C"}));
}

struct BadCase {
  const char* what;
  std::string yaml;
  const char* message;
};

TEST(Scenario, EachKindOfMistakeFailsWithItsMessage) {
  const std::vector<BadCase> cases = {
      {"missing key", replaced(kGood, "min: [0, 0], max: [5, 4], ", ""), "rooms[0] (A): missing key 'centre'"},
      {"missing robots", replaced(kGood, "robots:", "robotz:"), "unknown key 'robotz'"},
      {"overlapping rooms", replaced(kGood, "min: [5.2, 0]", "min: [4.0, 0]"), "'A' and 'B' overlap"},
      {"walls too close", replaced(kGood, "min: [5.2, 0]", "min: [5.1, 0]"), "'A' and 'B' overlap"},
      {"start inside a wall", replaced(kGood, "position: [2.5, 2.0]", "position: [5.1, 2.0]"),
       "robots (r).start: waypoint (5.1, 2) is not inside any room or corridor"},
      {"start in clutter-free zone but against a wall", replaced(kGood, "position: [2.5, 2.0]", "position: [0.1, 2.0]"),
       "robots (r).start: waypoint (0.1, 2) is inside a wall or clutter"},
      {"unreachable room", replaced(kGood, "doors: [east]", "doors: []"), "robots (r) cannot reach room 'B' from 'A'"},
      {"door to the outside", replaced(kGood, "doors: [east]", "doors: [east, north]"), "door on the north wall of 'A' leads outside"},
      {"door too wide", replaced(kGood, "doors: [east]", "doors: [{side: east, width: 4.5}]"), "does not fit on that wall"},
      {"unknown room", replaced(kGood, "rooms: [A, B]", "rooms: [A, C]"), "unknown room 'C'"},
      {"bad side", replaced(kGood, "doors: [east]", "doors: [up]"), "side 'up' is not one of"},
      {"bad type", replaced(kGood, "max: [5, 4]", "max: [5, four]"), "rooms[0] (A).max: has the wrong type"},
      {"bad lidar", replaced(kGood, "rooms: [A, B]}", "rooms: [A, B], lidar: vlp32}"), "'vlp32' is not one of vlp16, hdl64"},
      {"waypoint inside a wall", replaced(kGood, "rooms: [A, B]", "waypoints: [[3.5, 2.9], [5.1, 3.5]]"),
       "robots (r).waypoints[1]: waypoint (5.1, 3.5) is inside a wall or obstacle"},
      {"path through a wall", replaced(kGood, "rooms: [A, B]", "waypoints: [[3.5, 2.9], [6.5, 2.9]]"),
       "robots (r): path passes through a wall or obstacle at"},
      {"rooms and waypoints", replaced(kGood, "rooms: [A, B]", "rooms: [A], waypoints: [[4.0, 2.0]]"),
       "give either 'rooms' or 'waypoints'"},
      {"negative speed", replaced(kGood, "rooms: [A, B]}", "rooms: [A, B], speed: -1}"), "speed: must be positive"},
  };
  for (const auto& c : cases) {
    const std::string error = errorOf(c.yaml);
    EXPECT_NE(error.find(c.message), std::string::npos) << c.what << ": got '" << error << "'";
    EXPECT_EQ(error.rfind("bad.yaml: ", 0), 0u) << c.what << ": message should start with the file: " << error;
  }
}

TEST(Scenario, StartOnClutterIsReported) {
  // A start on top of a piece of clutter (a waypoint inside an obstacle) is refused.
  const Simulation sim(parseScenario(kGood, "good.yaml"), 1);
  const auto& boxes = sim.building().boxes;
  const Box* clutter = nullptr;
  for (const auto& b : boxes)
    if (b.surface == Surface::Clutter) clutter = &b;
  ASSERT_NE(clutter, nullptr);
  const Eigen::Vector2d c = 0.5 * (clutter->min + clutter->max).head<2>();
  std::ostringstream pos;
  pos << "position: [" << c.x() << ", " << c.y() << "]";
  const std::string error = errorOf(replaced(kGood, "position: [2.5, 2.0]", pos.str()));
  EXPECT_NE(error.find("is inside a wall or clutter"), std::string::npos) << error;
}

TEST(Scenario, NamesResolveUnderTheSourceTreeAndUnknownNamesAreExplained) {
  EXPECT_EQ(resolveScenarioPath("construction_site"), test::scenarioPath("construction_site"));
  try {
    resolveScenarioPath("no_such_scenario");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_scenario' not found"), std::string::npos) << e.what();
  }
  EXPECT_THROW(makeSimSource("construction_site", 1, "zed"), std::runtime_error);
}

TEST(Scenario, ConstructionSiteIsThePapersExperiment) {
  const Simulation sim(loadScenario("construction_site"), 1);
  const GroundTruth gt = groundTruthOf(sim);
  ASSERT_EQ(gt.robots.size(), 2u);
  const GtRobot& a = *gt.findRobot("a");
  const GtRobot& b = *gt.findRobot("b");
  // Each robot walks its wing and the shared central room; the central room comes first, so
  // that the two maps can be aligned while the wings are still being mapped (paper Table I).
  EXPECT_EQ(a.rooms_visited, (std::vector<std::string>{"central", "right_2", "right_1", "right_3"}));
  EXPECT_EQ(b.rooms_visited, (std::vector<std::string>{"central", "left_2", "left_3", "left_1"}));
  for (const auto* r : {&a, &b}) {
    EXPECT_GT(r->duration_s, 100.0);
    EXPECT_LT(r->duration_s, 160.0);
  }
  EXPECT_GT((a.T_world_odom.translation() - b.T_world_odom.translation()).norm(), 5.0);
  EXPECT_GT(std::abs(wrapAngle(yawOf(a.T_world_odom) - yawOf(b.T_world_odom))), 0.5);
  // One robot covering the same floor takes about 1.6x as long (paper, Table I: 203 s vs 123 s).
  const Simulation single(loadScenario("construction_site_single"), 1);
  ASSERT_EQ(single.robots().size(), 1u);
  const double ratio = single.robots()[0].duration_s() / std::max(a.duration_s, b.duration_s);
  EXPECT_GT(ratio, 1.45);
  EXPECT_LT(ratio, 1.8);
  EXPECT_EQ(single.robots()[0].route.rooms_visited.size(), 7u);
  // Same floor in both files.
  ASSERT_EQ(single.building().boxes.size(), sim.building().boxes.size());
  for (std::size_t i = 0; i < sim.building().boxes.size(); ++i) {
    EXPECT_EQ(single.building().boxes[i].min, sim.building().boxes[i].min);
    EXPECT_EQ(single.building().boxes[i].max, sim.building().boxes[i].max);
  }
}

// Clutter of a room in its canonical frame (first door on the south wall), sorted.
std::vector<std::array<double, 6>> canonicalClutter(const Building& b, const std::string& room) {
  const Space& s = b.spaces[b.findSpace(room)];
  Side first = Side::South;
  for (const auto& d : b.doors)
    if (b.spaces[d.space_a].spec.name == room) first = d.side_a;
    else if (b.spaces[d.space_b].spec.name == room) first = static_cast<Side>((static_cast<int>(d.side_a) + 2) % 4);
  const int turns = static_cast<int>(first);
  std::vector<std::array<double, 6>> out;
  for (const auto& box : b.boxes) {
    if (box.surface == Surface::Wall) continue;
    const Eigen::Vector2d c = 0.5 * (box.min + box.max).head<2>();
    if (!s.contains(c)) continue;
    Eigen::Vector2d q = c - s.centre(), e = (box.max - box.min).head<2>();
    for (int i = 0; i < turns; ++i) {
      q = Eigen::Vector2d(q.y(), -q.x());
      e = Eigen::Vector2d(e.y(), e.x());
    }
    auto r = [](double v) { return std::round(v * 1e6) / 1e6; };
    out.push_back({r(q.x()), r(q.y()), r(e.x()), r(e.y()), r(box.max.z()), static_cast<double>(box.surface)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Scenario, SymmetricCorridorRoomsAreIdenticalUpToRotation) {
  const Simulation sim(loadScenario("symmetric_corridor"), 1);
  const Building& b = sim.building();
  EXPECT_EQ(sim.robots().size(), 2u);
  std::vector<std::string> rooms;
  for (const auto& s : b.spaces)
    if (s.spec.kind == SpaceKind::Room) rooms.push_back(s.spec.name);
  ASSERT_GE(rooms.size(), 6u);
  const auto reference = canonicalClutter(b, rooms[0]);
  ASSERT_GE(reference.size(), 3u);
  for (const auto& r : rooms) EXPECT_EQ(canonicalClutter(b, r), reference) << r;
  // Whereas construction_site's rooms all differ.
  const Simulation cs(loadScenario("construction_site"), 1);
  EXPECT_NE(canonicalClutter(cs.building(), "right_1"), canonicalClutter(cs.building(), "left_1"));
}

TEST(Scenario, Office4AndLargeFloorHaveTheirSizes) {
  const Simulation office(loadScenario("office_4"), 1);
  ASSERT_EQ(office.robots().size(), 4u);
  std::size_t rooms = 0;
  for (const auto& s : office.building().spaces) rooms += s.spec.kind == SpaceKind::Room;
  EXPECT_GE(rooms, 10u);
  EXPECT_LE(rooms, 14u);
  // Every robot shares at least one room with another robot.
  for (const auto& r : office.robots()) {
    bool shares = false;
    for (const auto& o : office.robots()) {
      if (&o == &r) continue;
      for (const auto& room : r.route.rooms_visited)
        shares |= std::count(o.spec.rooms.begin(), o.spec.rooms.end(), room) > 0 &&
                  std::count(r.spec.rooms.begin(), r.spec.rooms.end(), room) > 0;
    }
    EXPECT_TRUE(shares) << r.spec.name;
  }
  const Simulation large(loadScenario("large_floor"), 1);
  std::size_t large_rooms = 0;
  for (const auto& s : large.building().spaces) large_rooms += s.spec.kind == SpaceKind::Room;
  EXPECT_GE(large_rooms, 60u);
  EXPECT_GE(large.robots().size(), 8u);
  EXPECT_LE(large.robots().size(), 16u);
  std::set<std::string> covered;
  for (const auto& r : large.robots()) covered.insert(r.spec.rooms.begin(), r.spec.rooms.end());
  EXPECT_EQ(covered.size(), large_rooms);
}

TEST(Scenario, RealisticSizes) {
  for (const char* name : {"construction_site", "symmetric_corridor", "office_4", "large_floor"}) {
    const Scenario s = loadScenario(name);
    EXPECT_GE(s.building.ceiling_height, 2.5) << name;
    EXPECT_LE(s.building.ceiling_height, 3.0) << name;
    EXPECT_GE(s.building.wall_thickness, 0.15) << name;
    EXPECT_LE(s.building.wall_thickness, 0.2) << name;
    for (const auto& sp : s.spaces) {
      if (sp.kind != SpaceKind::Room) continue;
      EXPECT_GE((sp.max - sp.min).minCoeff(), 3.0 - 1e-9) << name << " " << sp.name;
      EXPECT_LE((sp.max - sp.min).maxCoeff(), 8.0 + 1e-9) << name << " " << sp.name;
      for (const auto& d : sp.doors) {
        EXPECT_GE(d.width, 0.9) << name << " " << sp.name;
        EXPECT_LE(d.width, 1.2) << name << " " << sp.name;
      }
    }
    for (const auto& r : s.robots) {
      EXPECT_GE(r.speed, 0.5) << name;
      EXPECT_LE(r.speed, 1.0) << name;
    }
  }
}

}  // namespace
}  // namespace sgraphs::sim
