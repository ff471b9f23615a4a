// Alignment graph: uncertainty propagation of inverted / composed (common/geometry) against
// Monte Carlo, information-weighted fusion, mutually consistent fused edges and chains found
// through the graph, against ground-truth agent poses in a common world frame.
#include "agent/fusion/alignment_graph.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace sgraphs::fusion {
namespace {

constexpr double kDeg = M_PI / 180.0;

Isometry3 pose(double x, double y, double z, double roll, double pitch, double yaw) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
                Eigen::AngleAxisd(roll, Vector3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vector3(x, y, z);
  return T;
}

Vector6 tangent(double x, double y, double z, double rx, double ry, double rz) {
  Vector6 xi;
  xi << x, y, z, rx, ry, rz;
  return xi;
}

// A full (correlated) covariance with the given standard deviations.
Matrix6 correlatedCovariance(const Vector6& sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix6 A;
  for (int i = 0; i < 36; ++i) A.data()[i] = u(rng);
  // A random orthonormal basis rotates a diagonal matrix: arbitrary correlations, still SPD.
  const Eigen::HouseholderQR<Matrix6> qr(A);
  const Matrix6 Q = qr.householderQ();
  Matrix6 C = Q * Vector6(sigma.array().square()).asDiagonal() * Q.transpose();
  return 0.5 * (C + C.transpose());
}

Isometry3 perturb(const Isometry3& T, const Vector6& xi) { return T * expSE3(xi); }

// Sample covariance of logSE3(mean^-1 * f(samples)) with xi ~ N(0, covariances[k]) each.
Matrix6 monteCarloCovariance(const std::vector<PoseWithCovariance>& inputs,
                             const std::function<Isometry3(const std::vector<Isometry3>&)>& f,
                             const Isometry3& mean, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Matrix6> L;
  for (const auto& e : inputs) L.push_back(Eigen::LLT<Matrix6>(e.covariance).matrixL());
  std::vector<Vector6> deviations;
  deviations.reserve(samples);
  Vector6 sum = Vector6::Zero();
  const Isometry3 mean_inverse = mean.inverse();
  for (int s = 0; s < samples; ++s) {
    std::vector<Isometry3> sampled;
    for (size_t k = 0; k < inputs.size(); ++k) {
      Vector6 z;
      for (int i = 0; i < 6; ++i) z[i] = normal(rng);
      sampled.push_back(perturb(inputs[k].T, L[k] * z));
    }
    deviations.push_back(logSE3(mean_inverse * f(sampled)));
    sum += deviations.back();
  }
  const Vector6 average = sum / samples;
  Matrix6 C = Matrix6::Zero();
  for (const auto& d : deviations) C += (d - average) * (d - average).transpose();
  return C / (samples - 1);
}

// Every entry within `tolerance` of the correlation scale sqrt(C_ii C_jj) of the prediction.
void expectCovarianceNear(const Matrix6& measured, const Matrix6& predicted, double tolerance) {
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const double scale = std::sqrt(predicted(i, i) * predicted(j, j));
      EXPECT_NEAR(measured(i, j) / scale, predicted(i, j) / scale, tolerance) << "entry (" << i << ", " << j << ")";
    }
}

// Sampling error of a correlation from 20000 samples is ~0.007 (1 sigma); the first-order
// propagation adds O(sigma^2) (rotational sigmas here are <= 0.05 rad).
constexpr int kSamples = 20000;
constexpr double kMonteCarloTolerance = 0.04;

const Vector6 kSigma = tangent(0.08, 0.05, 0.03, 0.03, 0.02, 0.05);

TEST(AlignmentEstimate, InvertedTwiceIsTheSameEstimate) {
  const PoseWithCovariance e{pose(3.0, -2.0, 0.5, 0.1, -0.2, 1.2), correlatedCovariance(kSigma, 1)};
  const PoseWithCovariance back = inverted(inverted(e));
  EXPECT_TRUE(back.T.isApprox(e.T, 1e-12));
  EXPECT_LT((back.covariance - e.covariance).norm(), 1e-12 * e.covariance.norm());
  EXPECT_TRUE(inverted(e).T.isApprox(e.T.inverse(), 1e-12));
}

TEST(AlignmentEstimate, InvertedCovarianceMatchesMonteCarlo) {
  // A large translation makes the [t]x R coupling of the adjoint dominate.
  const PoseWithCovariance e{pose(4.0, -3.0, 1.0, 0.05, -0.1, 2.0), correlatedCovariance(kSigma, 2)};
  const PoseWithCovariance inverse = inverted(e);
  const Matrix6 measured = monteCarloCovariance(
      {e}, [](const std::vector<Isometry3>& T) { return T[0].inverse(); }, inverse.T, kSamples, 7);
  expectCovarianceNear(measured, inverse.covariance, kMonteCarloTolerance);
  // The test can tell: the covariance of the other end is not the same matrix.
  EXPECT_GT((inverse.covariance - e.covariance).norm(), 10.0 * kMonteCarloTolerance * e.covariance.norm());
}

TEST(AlignmentEstimate, ComposedCovarianceMatchesMonteCarlo) {
  const PoseWithCovariance a{pose(2.0, 1.0, 0.2, 0.02, 0.03, 0.7), correlatedCovariance(kSigma, 3)};
  const PoseWithCovariance b{pose(-3.0, 4.0, -0.5, -0.04, 0.01, -1.9),
                       correlatedCovariance(tangent(0.04, 0.07, 0.02, 0.02, 0.04, 0.03), 4)};
  const PoseWithCovariance ab = composed(a, b);
  EXPECT_TRUE(ab.T.isApprox(a.T * b.T, 1e-12));
  const Matrix6 measured = monteCarloCovariance(
      {a, b}, [](const std::vector<Isometry3>& T) { return T[0] * T[1]; }, ab.T, kSamples, 8);
  expectCovarianceNear(measured, ab.covariance, kMonteCarloTolerance);
  EXPECT_GT((ab.covariance - a.covariance - b.covariance).norm(), 10.0 * kMonteCarloTolerance * ab.covariance.norm());
}

TEST(AlignmentEstimate, FusedEqualCovariancesIsTheMidpoint) {
  const Isometry3 truth = pose(1.0, 2.0, 0.1, 0.01, -0.02, 0.8);
  const Vector6 delta = tangent(0.2, -0.1, 0.05, 0.01, 0.02, 0.04);
  const Matrix6 C = correlatedCovariance(kSigma, 5);
  // Two estimates on either side of the truth, by the same tangent step.
  const PoseWithCovariance a{perturb(truth, delta), C}, b{perturb(truth, -delta), C};
  const PoseWithCovariance f = fused(a, b);
  EXPECT_LT(logSE3(truth.inverse() * f.T).norm(), 1e-9);
  EXPECT_LT((f.covariance - 0.5 * C).norm(), 1e-9 * C.norm());
  EXPECT_LT(logSE3(fused(b, a).T.inverse() * f.T).norm(), 1e-9);  // order does not matter
}

TEST(AlignmentEstimate, FusedIsPulledToTheTighterEstimate) {
  const Matrix6 C = correlatedCovariance(kSigma, 6);
  const PoseWithCovariance a{pose(1.0, 2.0, 0.0, 0.0, 0.0, 0.3), C};
  const PoseWithCovariance b{perturb(a.T, tangent(0.3, -0.2, 0.1, 0.02, -0.01, 0.05)), C / 1e4};
  const PoseWithCovariance f = fused(a, b);
  const Vector6 a_to_b = logSE3(a.T.inverse() * b.T);
  // Proportional information (1 : 1e4): the fused tangent step is 1e4 / (1 + 1e4) of a -> b.
  EXPECT_LT((logSE3(a.T.inverse() * f.T) - a_to_b * 1e4 / (1.0 + 1e4)).norm(), 1e-9);
  EXPECT_LT(logSE3(b.T.inverse() * f.T).norm(), 2e-4 * a_to_b.norm());
  EXPECT_LT((f.covariance - C / (1.0 + 1e4)).norm(), 1e-9 * C.norm());
}

TEST(AlignmentEstimate, FusedWeighsEachDirectionByItsInformation) {
  // a knows x well and y poorly, b the opposite: the fused position takes x from a, y from b.
  const PoseWithCovariance a{pose(1.0, 2.0, 0.0, 0, 0, 0), Vector6(tangent(1e-6, 1.0, 1e-2, 1e-4, 1e-4, 1e-4)).asDiagonal()};
  const PoseWithCovariance b{pose(1.4, 1.6, 0.0, 0, 0, 0), Vector6(tangent(1.0, 1e-6, 1e-2, 1e-4, 1e-4, 1e-4)).asDiagonal()};
  const Vector3 t = fused(a, b).T.translation();
  EXPECT_NEAR(t.x(), 1.0, 1e-5);
  EXPECT_NEAR(t.y(), 1.6, 1e-5);
  EXPECT_NEAR(t.z(), 0.0, 1e-12);
}

// Ground truth: agents' map frames in a common world frame.
const std::map<std::string, Isometry3> kWorld{
    {"alpha", pose(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)},        {"bravo", pose(5.0, 1.0, 0.2, 0.01, -0.02, 0.9)},
    {"charlie", pose(-4.0, 6.0, -0.1, -0.01, 0.0, -2.1)}, {"delta", pose(8.0, -3.0, 0.3, 0.0, 0.02, 2.8)},
    {"echo", pose(2.0, 9.0, 0.0, 0.02, 0.01, -0.4)},      {"foxtrot", pose(-7.0, -5.0, 0.1, 0.0, 0.0, 1.6)},
    {"golf", pose(3.0, -8.0, -0.2, 0.0, -0.01, -1.1)}};

Isometry3 truth(const std::string& a, const std::string& b) { return kWorld.at(a).inverse() * kWorld.at(b); }

// The true transform, with a correlated translational covariance and an isotropic rotational
// one whose trace (the graph's tie-breaker) is `rotation_variance`.
PoseWithCovariance truthEstimate(const std::string& from, const std::string& to, double rotation_variance = 1e-4,
                           unsigned seed = 11) {
  Matrix6 C = Matrix6::Zero();
  C.topLeftCorner<3, 3>() = correlatedCovariance(tangent(0.05, 0.04, 0.03, 0.05, 0.04, 0.03), seed).topLeftCorner<3, 3>();
  C.bottomRightCorner<3, 3>() = Matrix3::Identity() * rotation_variance / 3.0;
  return {truth(from, to), C};
}

double rotationError(const Isometry3& a, const Isometry3& b) { return rotationAngle(a.linear().transpose() * b.linear()); }

void expectIdentity(const Isometry3& T, double tolerance) {
  EXPECT_LT((T.matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), tolerance);
}

// Which side(s) published the pair; the names are given out of order on purpose.
struct Publishers {
  bool first_sorted;   // "alpha" published T_alpha_bravo
  bool second_sorted;  // "bravo" published T_bravo_alpha
};

class AlignmentEdge : public ::testing::TestWithParam<Publishers> {};

TEST_P(AlignmentEdge, BothDirectionsAreExactInversesAndMatchTheTruth) {
  const Vector6 delta = tangent(0.1, -0.05, 0.02, 0.004, -0.003, 0.01);
  const Matrix6 C = correlatedCovariance(kSigma, 12);
  // alpha's estimate is off by +delta, bravo's by -delta (seen from alpha): fused, the truth.
  const PoseWithCovariance from_alpha{perturb(truth("alpha", "bravo"), delta), C};
  const PoseWithCovariance from_bravo = inverted({perturb(truth("alpha", "bravo"), -delta), C});
  AlignmentGraph graph;
  if (GetParam().second_sorted) graph.set("bravo", "alpha", from_bravo);
  if (GetParam().first_sorted) graph.set("alpha", "bravo", from_alpha);

  const auto ab = graph.edge("alpha", "bravo"), ba = graph.edge("bravo", "alpha");
  ASSERT_TRUE(ab && ba);
  expectIdentity(ab->T * ba->T, 1e-12);
  expectIdentity(ba->T * ab->T, 1e-12);
  EXPECT_LT((inverted(*ab).covariance - ba->covariance).norm(), 1e-12 * ba->covariance.norm());

  const bool both = GetParam().first_sorted && GetParam().second_sorted;
  const Isometry3 expected = both ? truth("alpha", "bravo")
                             : GetParam().first_sorted ? from_alpha.T
                                                       : from_bravo.T.inverse();
  EXPECT_LT(logSE3(expected.inverse() * ab->T).norm(), 1e-9);
  EXPECT_LT((ab->covariance - (both ? 0.5 * C : C)).norm(), 1e-9 * C.norm());
}

INSTANTIATE_TEST_SUITE_P(Publishers, AlignmentEdge,
                         ::testing::Values(Publishers{true, false}, Publishers{false, true}, Publishers{true, true}),
                         [](const ::testing::TestParamInfo<Publishers>& info) {
                           return std::string(info.param.first_sorted ? "Alpha" : "") +
                                  (info.param.second_sorted ? "Bravo" : "") + "Published";
                         });

TEST(AlignmentGraph, NoEstimateNoEdge) {
  AlignmentGraph graph;
  graph.set("alpha", "alpha", truthEstimate("alpha", "alpha"));  // a self-edge is ignored
  EXPECT_FALSE(graph.edge("alpha", "bravo"));
  EXPECT_FALSE(graph.estimate("alpha", "alpha"));
  EXPECT_TRUE(graph.reachable("alpha").empty());
}

TEST(AlignmentGraph, EraseRemovesOneSidesEstimate) {
  AlignmentGraph graph;
  graph.set("alpha", "bravo", truthEstimate("alpha", "bravo"));
  const PoseWithCovariance from_bravo{perturb(truth("bravo", "alpha"), tangent(0.1, 0, 0, 0, 0, 0)), Matrix6::Identity() * 1e-2};
  graph.set("bravo", "alpha", from_bravo);
  graph.erase("alpha", "bravo");
  EXPECT_FALSE(graph.estimate("alpha", "bravo"));
  const auto ab = graph.edge("alpha", "bravo");
  ASSERT_TRUE(ab);  // bravo's side is still there, and is now the whole edge
  EXPECT_LT(logSE3(from_bravo.T * ab->T).norm(), 1e-12);
  graph.erase("bravo", "alpha");
  EXPECT_FALSE(graph.edge("alpha", "bravo"));
  EXPECT_FALSE(graph.edge("bravo", "alpha"));
  EXPECT_TRUE(graph.reachable("alpha").empty());
  EXPECT_TRUE(graph.reachable("bravo").empty());
}

TEST(AlignmentGraph, ChainReachesAPeerThroughAnotherAndUnconnectedAgentsAreAbsent) {
  AlignmentGraph graph;
  graph.set("alpha", "bravo", truthEstimate("alpha", "bravo"));
  graph.set("charlie", "bravo", truthEstimate("charlie", "bravo"));  // the b-c edge is c's
  graph.set("echo", "foxtrot", truthEstimate("echo", "foxtrot"));    // another island

  const auto from_alpha = graph.reachable("alpha");
  ASSERT_EQ(from_alpha.size(), 2u);
  EXPECT_FALSE(from_alpha.count("alpha"));
  ASSERT_TRUE(from_alpha.count("bravo") && from_alpha.count("charlie"));
  EXPECT_TRUE(from_alpha.at("bravo").direct());
  const AlignmentChain& to_charlie = from_alpha.at("charlie");
  EXPECT_EQ(to_charlie.agents, (std::vector<std::string>{"alpha", "bravo", "charlie"}));
  EXPECT_FALSE(to_charlie.direct());
  const Isometry3& T_a_c = to_charlie.T_self_target.T;
  EXPECT_LT((T_a_c.translation() - truth("alpha", "charlie").translation()).norm(), 1e-9);
  EXPECT_LT(rotationError(T_a_c, truth("alpha", "charlie")), 1e-9);
  // The chain's uncertainty is the two edges' composed.
  const PoseWithCovariance expected = composed(*graph.edge("alpha", "bravo"), *graph.edge("bravo", "charlie"));
  EXPECT_LT((to_charlie.T_self_target.covariance - expected.covariance).norm(), 1e-12);
  EXPECT_GT(to_charlie.T_self_target.covariance.trace(), graph.edge("alpha", "bravo")->covariance.trace());

  EXPECT_EQ(graph.reachable("echo").size(), 1u);
  EXPECT_TRUE(graph.reachable("delta").empty());
}

TEST(AlignmentGraph, PrefersFewerHopsOverSmallerUncertainty) {
  // alpha - bravo - charlie - delta (tight edges) and alpha - echo - delta (looser edges).
  AlignmentGraph graph;
  graph.set("alpha", "bravo", truthEstimate("alpha", "bravo", 1e-4));
  graph.set("bravo", "charlie", truthEstimate("bravo", "charlie", 1e-4));
  graph.set("delta", "charlie", truthEstimate("delta", "charlie", 1e-4));
  graph.set("alpha", "echo", truthEstimate("alpha", "echo", 0.3));
  graph.set("echo", "delta", truthEstimate("echo", "delta", 0.3));
  const auto chains = graph.reachable("alpha");
  ASSERT_TRUE(chains.count("delta"));
  EXPECT_EQ(chains.at("delta").agents, (std::vector<std::string>{"alpha", "echo", "delta"}));
  EXPECT_LT(logSE3(truth("alpha", "delta").inverse() * chains.at("delta").T_self_target.T).norm(), 1e-9);
  EXPECT_EQ(graph.reachable("delta").at("alpha").agents, (std::vector<std::string>{"delta", "echo", "alpha"}));
}

// Fewest hops first, however loose the short chain's links are.
TEST(AlignmentGraph, FewestHopsEvenWhenTheShortChainIsVeryUncertain) {
  AlignmentGraph graph;
  // Short: alpha - bravo - charlie - delta, each edge with rotational variance 0.6 rad^2.
  graph.set("alpha", "bravo", truthEstimate("alpha", "bravo", 0.6));
  graph.set("bravo", "charlie", truthEstimate("bravo", "charlie", 0.6));
  graph.set("charlie", "delta", truthEstimate("charlie", "delta", 0.6));
  // Long: alpha - echo - foxtrot - golf - delta, tight edges.
  graph.set("alpha", "echo", truthEstimate("alpha", "echo", 1e-4));
  graph.set("echo", "foxtrot", truthEstimate("echo", "foxtrot", 1e-4));
  graph.set("foxtrot", "golf", truthEstimate("foxtrot", "golf", 1e-4));
  graph.set("golf", "delta", truthEstimate("golf", "delta", 1e-4));
  EXPECT_EQ(graph.reachable("alpha").at("delta").agents.size(), 4u);
}

TEST(AlignmentGraph, TieOfHopsGoesToTheSmallerRotationalUncertainty) {
  // Two 2-hop routes alpha -> delta: through charlie (loose), through bravo (tight).
  AlignmentGraph graph;
  graph.set("alpha", "bravo", truthEstimate("alpha", "bravo", 1e-3));
  graph.set("delta", "bravo", truthEstimate("delta", "bravo", 1e-3));
  graph.set("alpha", "charlie", truthEstimate("alpha", "charlie", 2e-4));
  graph.set("charlie", "delta", truthEstimate("charlie", "delta", 1e-2));
  EXPECT_EQ(graph.reachable("alpha").at("delta").agents, (std::vector<std::string>{"alpha", "bravo", "delta"}));
  EXPECT_EQ(graph.reachable("delta").at("alpha").agents, (std::vector<std::string>{"delta", "bravo", "alpha"}));
}

// Both ends of every chain pick the same path and hold exactly inverse transforms, with
// estimates that disagree (as two agents' would), in a graph with loops.
TEST(AlignmentGraph, BothEndsOfAChainAgreeExactly) {
  AlignmentGraph graph;
  std::mt19937 rng(21);
  std::normal_distribution<double> noise(0.0, 1.0);
  const std::vector<std::pair<std::string, std::string>> published{
      {"alpha", "bravo"}, {"bravo", "alpha"},   {"bravo", "charlie"}, {"delta", "charlie"}, {"charlie", "delta"},
      {"alpha", "echo"},  {"echo", "foxtrot"},  {"foxtrot", "delta"}, {"golf", "foxtrot"},  {"golf", "bravo"}};
  unsigned seed = 30;
  for (const auto& [from, to] : published) {
    Vector6 xi;
    for (int i = 0; i < 6; ++i) xi[i] = 0.02 * noise(rng);
    PoseWithCovariance e = truthEstimate(from, to, 1e-4 * (1 + seed % 4), seed);
    ++seed;
    e.T = perturb(e.T, xi);
    graph.set(from, to, e);
  }
  for (const auto& [self, T_world_self] : kWorld) {
    const auto chains = graph.reachable(self);
    EXPECT_EQ(chains.size(), kWorld.size() - 1) << self;
    for (const auto& [target, chain] : chains) {
      const AlignmentChain back = graph.reachable(target).at(self);
      EXPECT_EQ(std::vector<std::string>(chain.agents.rbegin(), chain.agents.rend()), back.agents)
          << self << " -> " << target;
      expectIdentity(chain.T_self_target.T * back.T_self_target.T, 1e-12);
      // Noisy chains stay near the truth: 2 cm / ~1 deg per hop at most here.
      EXPECT_LT(rotationError(chain.T_self_target.T, truth(self, target)), 0.1);
    }
  }
}

}  // namespace
}  // namespace sgraphs::fusion
