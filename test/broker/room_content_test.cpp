// Room content (broker/room_content): what is in a room besides its walls, and how well two
// rooms' contents overlap under their registration. Separation of the same room seen by two
// robots from same-size look-alikes on every built-in scenario, and the two views of the real
// room of ../shared/data/room_scans (broker/README.md has the table).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "broker/room_checks.hpp"
#include "broker/room_content.hpp"
#include "broker/room_match.hpp"
#include "common/io/cloud_io.hpp"
#include "common/registration/voxel_grid.hpp"
#include "sim/scenario.hpp"
#include "sim_rooms.hpp"

namespace sgraphs {
namespace {

// Surfaces sampled every 5 cm: the four walls of a w x d room 2.5 m high, its floor, and one
// box against the east wall.
PointCloud boxRoom(double w, double d, const Vector3& box_min, const Vector3& box_max) {
  PointCloud points;
  for (double a = -0.5 * w; a <= 0.5 * w; a += 0.05) {
    for (double z = 0.0; z <= 2.5; z += 0.05) {
      points.emplace_back(a, -0.5 * d, z);
      points.emplace_back(a, 0.5 * d, z);
    }
    for (double b = -0.5 * d; b <= 0.5 * d; b += 0.05) points.emplace_back(a, b, 0.0);
  }
  for (double b = -0.5 * d; b <= 0.5 * d; b += 0.05) {
    for (double z = 0.0; z <= 2.5; z += 0.05) {
      points.emplace_back(-0.5 * w, b, z);
      points.emplace_back(0.5 * w, b, z);
    }
  }
  for (double y = box_min.y(); y <= box_max.y(); y += 0.05) {
    for (double z = box_min.z(); z <= box_max.z(); z += 0.05) points.emplace_back(box_min.x(), y, z);
  }
  return points;
}

TEST(RoomContent, KeepsTheFurnitureAndDropsWallsFloorAndCeiling) {
  const broker::RoomContentConfig config;
  const PointCloud room = boxRoom(6.0, 5.0, {2.2, -0.5, 0.0}, {3.0, 0.5, 1.0});
  const PointCloud content = broker::roomContent(room, {6.0, 5.0}, config);
  ASSERT_FALSE(content.empty());
  for (const auto& p : content) {
    EXPECT_NEAR(p.x(), 2.2, 1e-9);  // only the box's face, 0.8 m out from the wall
    EXPECT_GT(p.z(), config.floor_margin_m);
  }
  // Rotated in its map by 30 degrees: the outline's heading is found, the same face is kept.
  const Isometry3 R = makePose(0.0, 0.0, 0.0, 30.0 * M_PI / 180.0);
  PointCloud rotated;
  for (const auto& p : room) rotated.push_back(R * p);
  EXPECT_EQ(broker::roomContent(rotated, {5.0, 6.0}, config).size(), content.size());
  // A bare room has none.
  EXPECT_TRUE(broker::roomContent(boxRoom(6.0, 5.0, {9, 9, 9}, {9, 9, 9}), {6.0, 5.0}, config).empty());
}

TEST(RoomContent, OverlapOfTheSameBoxIsFullOfAMovedBoxNone) {
  broker::BrokerConfig config;
  const PointCloud a = boxRoom(6.0, 5.0, {2.2, -0.5, 0.0}, {3.0, 0.5, 1.0});
  const PointCloud moved = boxRoom(6.0, 5.0, {2.2, 1.2, 0.0}, {3.0, 2.2, 1.0});
  const broker::PreparedRoom pa = broker::prepareRoom(voxelDownsample(a, 0.2), {6.0, 5.0}, config);
  const broker::PreparedRoom pm = broker::prepareRoom(voxelDownsample(moved, 0.2), {6.0, 5.0}, config);
  EXPECT_GT(broker::contentOverlapBothWays(pa, pa, Isometry3::Identity(), config), 0.95);
  EXPECT_LT(broker::contentOverlapBothWays(pa, pm, Isometry3::Identity(), config), 0.2);
}

// Best registration of b's room onto a's over the broker's yaw hypotheses (by inlier ratio,
// among those that pass the broker's checks if walls_must_pass); its content overlap, or
// nothing when no yaw qualifies.
struct Matched {
  double inlier_ratio = 0.0;  // of the walls and everything (the registration's)
  double content = -1.0;
};
std::optional<Matched> matchedContent(const broker::OwnRoom& a, const broker::OwnRoom& b,
                                      const broker::BrokerConfig& config,
                                      bool walls_must_pass = true) {
  const broker::PreparedRoom pa = broker::prepareRoom(voxelDownsample(a.points_room, 0.2), a.size_m, config);
  const broker::PreparedRoom pb = broker::prepareRoom(voxelDownsample(b.points_room, 0.2), b.size_m, config);
  const double yaw = distance(ScanContext::fromPoints(a.points_room, config.descriptor),
                              ScanContext::fromPoints(b.points_room, config.descriptor))
                         .yaw_rad;
  std::optional<broker::RoomRegistration> best;
  for (const double guess : broker::yawHypotheses(yaw, a.kind, a.size_m, config)) {
    broker::RoomRegistration reg = broker::registerRooms(pa, pb, guess, config);
    if ((reg.passed || !walls_must_pass) &&
        (!best || reg.result.inlier_ratio > best->result.inlier_ratio)) {
      best = reg;
    }
  }
  if (!best) return std::nullopt;
  return Matched{best->result.inlier_ratio,
                 broker::contentOverlapBothWays(pa, pb, best->result.T_target_source, config)};
}

struct Separation {
  double same_min = 2.0, look_alike_max = -1.0;
  int same = 0, look_alikes = 0;
};

Separation separation(const std::string& scenario, const std::string& robot_a,
                      const std::string& robot_b) {
  const sim::Simulation sim(sim::loadScenario(scenario), 1);
  const test::SimAgent a = test::simulateAgentRooms(sim, robot_a, 1);
  const test::SimAgent b = test::simulateAgentRooms(sim, robot_b, 1);
  broker::BrokerConfig config;
  Separation s;
  for (const auto& ra : a.rooms) {
    for (const auto& rb : b.rooms) {
      if (ra.room.kind != broker::RoomKind::kFourWall || rb.room.kind != broker::RoomKind::kFourWall ||
          !broker::sizesCompatible(ra.room.size_m, rb.room.size_m, config.max_size_difference_m)) {
        continue;
      }
      const std::optional<Matched> matched = matchedContent(ra.room, rb.room, config);
      if (!matched || matched->content < 0.0) continue;  // walls disagree, or a bare room
      const double* content = &matched->content;
      if (ra.name == rb.name) {
        s.same_min = std::min(s.same_min, *content);
        ++s.same;
      } else {
        s.look_alike_max = std::max(s.look_alike_max, *content);
        ++s.look_alikes;
      }
    }
  }
  std::printf("content %s %s-%s: same room min %.3f (%d pairs), look-alikes max %.3f (%d pairs)\n",
              scenario.c_str(), robot_a.c_str(), robot_b.c_str(), s.same_min, s.same,
              s.look_alike_max, s.look_alikes);
  return s;
}

class ContentSeparation
    : public ::testing::TestWithParam<std::tuple<const char*, const char*, const char*>> {};

// Rooms furnished differently: every same-size pair whose walls register is told apart.
TEST_P(ContentSeparation, SameRoomAboveLookAlikesBelowTheThreshold) {
  const auto [scenario, robot_a, robot_b] = GetParam();
  const double threshold = broker::RoomContentConfig{}.min_overlap;
  const Separation s = separation(scenario, robot_a, robot_b);
  ASSERT_GT(s.same, 0);
  EXPECT_GE(s.same_min, threshold);
  if (s.look_alikes > 0) {
    EXPECT_LT(s.look_alike_max, threshold);
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ContentSeparation,
                         ::testing::Values(std::make_tuple("construction_site", "a", "b"),
                                           std::make_tuple("office_4", "a", "b"),
                                           std::make_tuple("office_4", "c", "d"),
                                           std::make_tuple("large_floor", "w0", "e0"),
                                           std::make_tuple("large_floor", "w1", "e1"),
                                           std::make_tuple("large_floor", "w2", "e2")));

// Rooms furnished alike (symmetric_corridor): content cannot tell them apart, and must not
// pretend to (they are twins).
TEST(ContentSeparation, IdenticalRoomsOverlapLikeTheSameRoom) {
  const Separation s = separation("symmetric_corridor", "a", "b");
  ASSERT_GT(s.look_alikes, 0);
  EXPECT_GE(s.look_alike_max, broker::RoomContentConfig{}.min_overlap);
}

// The real room, two viewpoints (no ground truth). The two dense scans each see much that the
// other does not (inlier ratio 0.65 at the best yaw, below the broker's 0.85: this pair is no
// match for the broker anyway), so the content is taken under the best registration whatever
// its checks.
TEST(ContentSeparation, TwoViewsOfTheRealRoom) {
  broker::BrokerConfig config;
  std::vector<broker::OwnRoom> views;
  for (const char* file : {"room_scan1.pcd", "room_scan2.pcd"}) {
    const CloudReadResult cloud =
        readPointCloud(std::string(SGRAPHS_SHARED_DATA) + "/room_scans/" + file);
    ASSERT_TRUE(cloud.ok) << cloud.error;
    // Room frame: the floor (1st percentile of heights) under the middle of the robust extent.
    std::vector<double> xs, ys, zs;
    for (const auto& p : cloud.points) {
      xs.push_back(p.x());
      ys.push_back(p.y());
      zs.push_back(p.z());
    }
    auto pct = [](std::vector<double> v, double q) {
      std::sort(v.begin(), v.end());
      return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
    };
    const Vector3 origin(0.5 * (pct(xs, 0.02) + pct(xs, 0.98)), 0.5 * (pct(ys, 0.02) + pct(ys, 0.98)),
                         pct(zs, 0.01));
    broker::OwnRoom view;
    for (const auto& p : voxelDownsample(cloud.points, 0.1)) view.points_room.push_back(p - origin);
    view.size_m = broker::extentOf(view.points_room);
    views.push_back(std::move(view));
  }
  const std::optional<Matched> matched = matchedContent(views[0], views[1], config, false);
  ASSERT_TRUE(matched.has_value());
  std::printf("content room_scans: two views %.3f (inlier ratio of the registration %.3f)\n",
              matched->content, matched->inlier_ratio);
  // Its content has points (furniture of a real room) and agrees at least as well as the rest
  // of the room does: the content check is no stricter on a real room than the walls are.
  ASSERT_GE(matched->content, 0.0);
  EXPECT_GE(matched->content, matched->inlier_ratio);
}

}  // namespace
}  // namespace sgraphs
