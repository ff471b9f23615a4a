#include "broker/hypothesis_selection.hpp"

#include <gtest/gtest.h>

namespace sgraphs::broker {
namespace {

MatchHypothesis hypothesis(RoomId self_room, RoomId peer_room, const Isometry3& T_self_peer,
                           double inlier_ratio = 0.9) {
  MatchHypothesis h;
  h.rooms = {self_room, peer_room};
  h.T_self_peer = T_self_peer;
  h.inlier_ratio = inlier_ratio;
  h.information = Matrix6::Identity() * 100.0;
  return h;
}

Isometry3 const kTrue = makePose(3.0, -1.0, 0.0, 0.7);
Isometry3 const kShifted = makePose(10.0, -1.0, 0.0, 0.7);  // one room pitch along a corridor

TEST(HypothesisSelection, OneMatchWithoutRivalIsAccepted) {
  const Selection s = selectConsistentSet({hypothesis(1, 11, kTrue)}, {});
  EXPECT_TRUE(s.accepted);
  EXPECT_EQ(s.support, 1u);
  EXPECT_EQ(s.runner_up_support, 0u);
  EXPECT_EQ(s.rival_sets, 0u);
  EXPECT_TRUE(s.runner_up.empty());
}

TEST(HypothesisSelection, EqualSupportForDistinctTransformsIsRefused) {
  const Selection s =
      selectConsistentSet({hypothesis(1, 11, kTrue), hypothesis(2, 12, kShifted)}, {});
  EXPECT_FALSE(s.accepted);
  EXPECT_EQ(s.reason, "ambiguous");
}

TEST(HypothesisSelection, TwoAgainstOneIsRefusedThreeAgainstOneAccepted) {
  // Shifted corridor: 2 vs 1 is what a one-room overlap looks like; never enough.
  std::vector<MatchHypothesis> h = {hypothesis(1, 12, kShifted), hypothesis(2, 13, kShifted),
                                    hypothesis(2, 12, kTrue)};
  EXPECT_FALSE(selectConsistentSet(h, {}).accepted);
  h = {hypothesis(1, 11, kTrue), hypothesis(2, 12, kTrue * makePose(0.05, 0.0, 0.0, 0.01)),
       hypothesis(3, 13, kTrue), hypothesis(4, 11, kShifted)};
  const Selection s = selectConsistentSet(h, {});
  EXPECT_TRUE(s.accepted);
  EXPECT_EQ(s.support, 3u);
  EXPECT_EQ(s.runner_up_support, 1u);
  // The rival is named, so that the whole-map check can be asked about it too.
  EXPECT_EQ(s.rival_sets, 1u);
  ASSERT_EQ(s.runner_up.size(), 1u);
  EXPECT_EQ(s.runner_up.front(), 3u);
}

TEST(HypothesisSelection, ARoomIsUsedOncePerSet) {
  // Two matches of the same own room cannot support each other.
  const Selection s =
      selectConsistentSet({hypothesis(1, 11, kTrue), hypothesis(1, 12, kTrue)}, {});
  EXPECT_EQ(s.support, 1u);
}

TEST(HypothesisSelection, FusionIsTheInformationWeightedMean) {
  std::vector<MatchHypothesis> h = {hypothesis(1, 11, kTrue * makePose(0.1, 0.0, 0.0, 0.0)),
                                    hypothesis(2, 12, kTrue * makePose(-0.1, 0.0, 0.0, 0.0))};
  FusedEstimate fused = fuseHypotheses(h, {0, 1});
  EXPECT_LT((kTrue.inverse() * fused.T_self_peer).translation().norm(), 1e-6);
  // Three times the information on the first: the mean moves to +0.05.
  h[0].information *= 3.0;
  fused = fuseHypotheses(h, {0, 1});
  EXPECT_NEAR((kTrue.inverse() * fused.T_self_peer).translation().x(), 0.05, 1e-6);
  EXPECT_NEAR(fused.covariance(0, 0), 1.0 / 400.0, 1e-9);
}

TEST(HypothesisSelection, InformationFollowsTheRoomFrame) {
  // Numerically: perturb X = T_selfroom_peerroom by delta on the right; the alignment
  // T = A X B^-1 must move by xi = Ad_B delta, so xi^T Lambda xi = delta^T H delta.
  const Isometry3 A = makePose(1.0, 2.0, 0.0, 0.3), B = makePose(-2.0, 4.0, 0.1, -1.1);
  const Isometry3 X = makePose(0.1, -0.05, 0.0, 0.02);
  Matrix6 H = Matrix6::Identity();
  H(0, 0) = 50.0;
  H(4, 4) = 7.0;
  H(1, 5) = H(5, 1) = 2.0;
  const Matrix6 Lambda = informationOfAlignment(H, B);
  Vector6 delta;
  delta << 1e-4, -2e-4, 3e-5, 1e-5, -4e-5, 2e-4;
  const Isometry3 T = A * X * B.inverse();
  const Isometry3 T_perturbed = A * X * expSE3(delta) * B.inverse();
  const Vector6 xi = logSE3(T.inverse() * T_perturbed);
  EXPECT_NEAR(xi.dot(Lambda * xi), delta.dot(H * delta), 1e-3 * delta.dot(H * delta));
}

}  // namespace
}  // namespace sgraphs::broker

namespace sgraphs::broker {
namespace {

TEST(HypothesisSelection, CorridorsRefineButNeverDecide) {
  auto corridor = [](MatchHypothesis h) {
    h.four_wall = false;
    return h;
  };
  // A corridor alone is not enough, and a wrong corridor match is no rival to a room.
  EXPECT_FALSE(selectConsistentSet({corridor(hypothesis(1, 11, kShifted))}, {}).accepted);
  const Selection s = selectConsistentSet(
      {corridor(hypothesis(1, 11, kShifted)), hypothesis(2, 12, kTrue), corridor(hypothesis(3, 13, kTrue))}, {});
  EXPECT_TRUE(s.accepted);
  EXPECT_EQ(s.support, 1u);
  EXPECT_EQ(s.members.size(), 2u);  // the agreeing corridor joins the room match
}

TEST(HypothesisSelection, TwinRoomsNeedTwoMatchesAndNoRival) {
  auto twin = [](MatchHypothesis h) {
    h.has_twin = true;
    return h;
  };
  // Alone and unrivalled, but its room has a look-alike: not enough.
  Selection s = selectConsistentSet({twin(hypothesis(1, 11, kTrue))}, {});
  EXPECT_FALSE(s.accepted);
  EXPECT_EQ(s.reason, "repetitive");
  // Two agreeing matches and nothing else: accepted.
  s = selectConsistentSet({twin(hypothesis(1, 11, kTrue)), twin(hypothesis(2, 12, kTrue))}, {});
  EXPECT_TRUE(s.accepted);
  // Four against two (a building symmetric under a half turn): refused.
  const Isometry3 kHalfTurn = makePose(17.8, 0.0, 0.0, M_PI) * kTrue;
  s = selectConsistentSet({twin(hypothesis(1, 13, kHalfTurn)), twin(hypothesis(2, 12, kHalfTurn)),
                           twin(hypothesis(3, 11, kHalfTurn)), twin(hypothesis(4, 14, kHalfTurn)),
                           twin(hypothesis(1, 14, kTrue)), twin(hypothesis(4, 13, kTrue))},
                          {});
  EXPECT_FALSE(s.accepted);
  EXPECT_EQ(s.support, 4u);
  EXPECT_EQ(s.runner_up_support, 2u);
}

}  // namespace
}  // namespace sgraphs::broker
