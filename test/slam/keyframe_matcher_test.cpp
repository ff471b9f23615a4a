// KeyframeMatcher on synthetic corridors: where door openings break the corridor's symmetry,
// a keyframe's registration corrects the odometry along it; in a bare corridor the edge
// carries no information along it; a registration far from the odometry is dropped.
#include "agent/slam/keyframe_matcher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

namespace sgraphs::slam {
namespace {

// A 2 m wide corridor along x (walls at y = +-1, floor and ceiling, 50 m long so that its ends
// weigh little), points drawn uniformly at about 400 per square metre. With doors, the north
// wall has two 1 m openings into 3 m x 3 m rooms: their side and back walls show through them.
PointCloud corridor(bool doors) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PointCloud points;
  // A rectangle from `origin` spanned by u and v.
  auto sample = [&](const Vector3& origin, const Vector3& u, const Vector3& v) {
    const int n = static_cast<int>(400.0 * u.norm() * v.norm());
    for (int i = 0; i < n; ++i) points.push_back(origin + unit(rng) * u + unit(rng) * v);
  };
  const Vector3 up(0.0, 0.0, 2.5);
  const std::vector<double> door_x = doors ? std::vector<double>{-4.0, 1.0} : std::vector<double>{};
  sample(Vector3(-25.0, -1.0, 0.0), Vector3(50.0, 0.0, 0.0), up);  // south wall
  double x = -25.0;  // north wall, broken by the doors
  for (double d : door_x) {
    sample(Vector3(x, 1.0, 0.0), Vector3(d - x, 0.0, 0.0), up);
    x = d + 1.0;
  }
  sample(Vector3(x, 1.0, 0.0), Vector3(25.0 - x, 0.0, 0.0), up);
  sample(Vector3(-25.0, -1.0, 0.0), Vector3(50.0, 0.0, 0.0), Vector3(0.0, 2.0, 0.0));  // floor
  sample(Vector3(-25.0, -1.0, 2.5), Vector3(50.0, 0.0, 0.0), Vector3(0.0, 2.0, 0.0));  // ceiling
  for (double d : door_x) {
    sample(Vector3(d - 1.0, 4.0, 0.0), Vector3(3.0, 0.0, 0.0), up);    // back wall
    sample(Vector3(d - 1.0, 1.15, 0.0), Vector3(0.0, 2.85, 0.0), up);  // side walls
    sample(Vector3(d + 2.0, 1.15, 0.0), Vector3(0.0, 2.85, 0.0), up);
    sample(Vector3(d - 1.0, 1.15, 0.0), Vector3(1.0, 0.0, 0.0), up);  // the wall's room side
    sample(Vector3(d + 1.0, 1.15, 0.0), Vector3(1.0, 0.0, 0.0), up);
  }
  return points;
}

// The world seen from a keyframe at `T_world_keyframe`, with 1 cm of range-like noise.
Keyframe keyframeAt(int id, const PointCloud& world, const Isometry3& T_world_keyframe,
                    const Isometry3& T_odom_keyframe, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  PointCloud points;
  const Isometry3 T_keyframe_world = T_world_keyframe.inverse();
  for (const Vector3& p : world) {
    const Vector3 q = T_keyframe_world * p;
    if (q.norm() < 40.0) points.push_back(q + Vector3(noise(rng), noise(rng), noise(rng)));
  }
  Keyframe k;
  k.id = id;
  k.T_odom_keyframe = T_odom_keyframe;
  k.T_map_keyframe = T_odom_keyframe;
  k.points_keyframe = std::make_shared<const PointCloud>(std::move(points));
  return k;
}

Isometry3 translation(double x, double y) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(x, y, 0.0);
  return T;
}

// Two keyframes 1 m apart; the odometry says 1 m + `odometry_error_m` along the corridor.
std::vector<Keyframe> twoKeyframes(bool doors, double odometry_error_m) {
  const PointCloud world = corridor(doors);
  return {keyframeAt(0, world, translation(0.0, 0.0), translation(0.0, 0.0), 1),
          keyframeAt(1, world, translation(1.0, 0.1), translation(1.0 + odometry_error_m, 0.1), 2)};
}

TEST(KeyframeMatcher, DoorsInTheWallCorrectTheOdometryAlongTheCorridor) {
  const std::vector<Keyframe> keyframes = twoKeyframes(true, 0.08);
  KeyframeMatcher matcher(KeyframeMatchingConfig{});
  const std::vector<RegistrationEdge> edges = matcher.match(keyframes[1], keyframes);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].from, 0);
  EXPECT_EQ(edges[0].to, 1);
  EXPECT_NEAR(edges[0].T_from_to.translation().x(), 1.0, 0.01) << "the odometry said 1.08 m";
  EXPECT_NEAR(edges[0].T_from_to.translation().y(), 0.1, 0.01);
  // The openings observe the position along the corridor: an edge that counts there.
  const Vector6 along = edges[0].sqrt_information * (Vector6() << 1, 0, 0, 0, 0, 0).finished();
  EXPECT_GT(along.norm(), 1.0 / 0.02) << "along the corridor, sigma under 2 cm";
}

TEST(KeyframeMatcher, ABareCorridorSaysNothingAlongIt) {
  const std::vector<Keyframe> keyframes = twoKeyframes(false, 0.08);
  KeyframeMatcher matcher(KeyframeMatchingConfig{});
  const std::vector<RegistrationEdge> edges = matcher.match(keyframes[1], keyframes);
  ASSERT_EQ(edges.size(), 1u);
  const Matrix6& S = edges[0].sqrt_information;
  const double along = (S * (Vector6() << 1, 0, 0, 0, 0, 0).finished()).norm();
  const double across = (S * (Vector6() << 0, 1, 0, 0, 0, 0).finished()).norm();
  EXPECT_GT(across, 1.0 / 0.005) << "the walls hold the robot across the corridor";
  EXPECT_LT(along, 1e-3 * across) << "nothing along the corridor observes x";
  EXPECT_NEAR(edges[0].T_from_to.translation().y(), 0.1, 0.01);
}

TEST(KeyframeMatcher, ARegistrationFarFromTheOdometryIsDropped) {
  const std::vector<Keyframe> keyframes = twoKeyframes(true, 0.5);
  KeyframeMatchingConfig config;
  config.max_correction_m = 0.3;
  KeyframeMatcher matcher(config);
  EXPECT_TRUE(matcher.match(keyframes[1], keyframes).empty());
}

TEST(KeyframeMatcher, RegistersOntoTheConfiguredNumberOfEarlierKeyframes) {
  const PointCloud world = corridor(true);
  std::vector<Keyframe> keyframes;
  for (int k = 0; k < 4; ++k)
    keyframes.push_back(
        keyframeAt(k, world, translation(0.8 * k, 0.0), translation(0.8 * k, 0.0), 10 + k));
  KeyframeMatchingConfig config;
  config.keyframes = 2;
  KeyframeMatcher matcher(config);
  EXPECT_TRUE(matcher.match(keyframes[0], keyframes).empty())
      << "the first keyframe has no earlier one";
  EXPECT_EQ(matcher.match(keyframes[1], keyframes).size(), 1u);
  const std::vector<RegistrationEdge> edges = matcher.match(keyframes[3], keyframes);
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].from, 2);
  EXPECT_EQ(edges[1].from, 1);
  EXPECT_NEAR(edges[1].T_from_to.translation().x(), 1.6, 0.01);
  config.enabled = false;
  EXPECT_TRUE(KeyframeMatcher(config).match(keyframes[3], keyframes).empty());
}

}  // namespace
}  // namespace sgraphs::slam
