// VGICP on a synthetic box room with clutter: two independent noisy samplings of the same
// surfaces, related by known transforms, aligned forward and inverse.
#include "common/registration/vgicp.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

#include <Eigen/Eigenvalues>

namespace sgraphs {
namespace {

constexpr double kDegree = M_PI / 180.0;

// Uniform samples on an axis-aligned rectangle (fixed_axis at fixed_value), Gaussian noise
// along its normal.
void sampleRectangle(int fixed_axis, double fixed_value, const Eigen::Vector2d& min,
                     const Eigen::Vector2d& max, double density_per_m2, double noise_m,
                     std::mt19937& rng, PointCloud& out) {
  const double area = (max - min).prod();
  const int n = static_cast<int>(area * density_per_m2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, noise_m);
  const int a = (fixed_axis + 1) % 3, b = (fixed_axis + 2) % 3;
  for (int i = 0; i < n; ++i) {
    Vector3 p;
    p[fixed_axis] = fixed_value + noise(rng);
    p[a] = min.x() + (max.x() - min.x()) * u(rng);
    p[b] = min.y() + (max.y() - min.y()) * u(rng);
    out.push_back(p);
  }
}

// The five visible faces of a box on the floor, [x0,x1] x [y0,y1] x [0,h].
void sampleBox(double x0, double x1, double y0, double y1, double h, double density,
               double noise, std::mt19937& rng, PointCloud& out) {
  // Axis order for sampleRectangle: fixed x -> (y, z); fixed y -> (z, x); fixed z -> (x, y).
  sampleRectangle(0, x0, {y0, 0.0}, {y1, h}, density, noise, rng, out);
  sampleRectangle(0, x1, {y0, 0.0}, {y1, h}, density, noise, rng, out);
  sampleRectangle(1, y0, {0.0, x0}, {h, x1}, density, noise, rng, out);
  sampleRectangle(1, y1, {0.0, x0}, {h, x1}, density, noise, rng, out);
  sampleRectangle(2, h, {x0, y0}, {x1, y1}, density, noise, rng, out);
}

// A 6 m x 4 m x 2.5 m room centred on the origin, with a table and a cabinet (so that it has
// no symmetry), in the room frame.
PointCloud sampleRoom(unsigned seed) {
  std::mt19937 rng(seed);
  const double density = 200.0, noise = 0.003;
  PointCloud points;
  sampleRectangle(2, 0.0, {-3.0, -2.0}, {3.0, 2.0}, density, noise, rng, points);  // floor
  sampleRectangle(2, 2.5, {-3.0, -2.0}, {3.0, 2.0}, density, noise, rng, points);  // ceiling
  sampleRectangle(0, -3.0, {-2.0, 0.0}, {2.0, 2.5}, density, noise, rng, points);
  sampleRectangle(0, 3.0, {-2.0, 0.0}, {2.0, 2.5}, density, noise, rng, points);
  sampleRectangle(1, -2.0, {0.0, -3.0}, {2.5, 3.0}, density, noise, rng, points);
  sampleRectangle(1, 2.0, {0.0, -3.0}, {2.5, 3.0}, density, noise, rng, points);
  sampleBox(1.0, 1.8, 0.3, 1.5, 0.75, density, noise, rng, points);     // table
  sampleBox(-2.6, -2.0, 1.2, 1.7, 1.8, density, noise, rng, points);    // cabinet
  return points;
}

PointCloud transformed(const Isometry3& T_b_a, const PointCloud& points_a) {
  PointCloud points_b;
  points_b.reserve(points_a.size());
  for (const auto& p : points_a) points_b.push_back(T_b_a * p);
  return points_b;
}

Isometry3 poseOf(double x, double y, double z, double roll_deg, double pitch_deg,
                 double yaw_deg) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_deg * kDegree, Vector3::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * kDegree, Vector3::UnitY()) *
                Eigen::AngleAxisd(roll_deg * kDegree, Vector3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vector3(x, y, z);
  return T;
}

struct Variant {
  std::string name;
  RegistrationSettings settings;
};

std::vector<Variant> variants() {
  RegistrationSettings indoor;  // the broker's room validation: 0.1 m clouds, 0.2 m voxels
  indoor.downsampling_resolution_m = 0.1;
  indoor.voxel_resolution_m = 0.2;
  indoor.coarse_voxel_resolution_m = 0.5;
  RegistrationSettings indoor7 = indoor;
  indoor7.voxel_search = VoxelSearch::kDirect7;
  RegistrationSettings indoor27 = indoor;
  indoor27.voxel_search = VoxelSearch::kDirect27;
  RegistrationSettings threaded = indoor;
  threaded.num_threads = 2;
  RegistrationSettings single_stage = indoor;
  single_stage.coarse_voxel_resolution_m = 0.0;
  single_stage.voxel_resolution_m = 0.5;
  return {{"defaults", RegistrationSettings{}}, {"indoor", indoor},
          {"indoor_direct7", indoor7},          {"indoor_direct27", indoor27},
          {"indoor_2_threads", threaded},      {"single_stage_0_5m", single_stage}};
}

class SyntheticRoom : public ::testing::TestWithParam<std::tuple<Variant, int>> {
 protected:
  static Isometry3 truth(int index) {
    // T_target_source: what the source cloud must be moved by to land on the target.
    const Isometry3 poses[] = {poseOf(0.3, -0.2, 0.05, 1.0, -1.0, 8.0),
                               poseOf(-0.4, 0.25, 0.0, 0.0, 0.0, -10.0),
                               poseOf(0.1, 0.45, -0.03, -2.0, 1.5, 3.0)};
    return poses[index];
  }
};

TEST_P(SyntheticRoom, RecoversKnownTransformForwardAndInverse) {
  const auto& [variant, index] = GetParam();
  const Isometry3 T_target_source = truth(index);
  const PointCloud points_target = sampleRoom(1);
  const PointCloud points_source = transformed(T_target_source.inverse(), sampleRoom(2));

  for (bool inverse : {false, true}) {
    SCOPED_TRACE(inverse ? "inverse" : "forward");
    const RegistrationResult result =
        inverse ? align(points_source, points_target, Isometry3::Identity(), variant.settings)
                : align(points_target, points_source, Isometry3::Identity(), variant.settings);
    const Isometry3 expected = inverse ? T_target_source.inverse() : T_target_source;
    const Isometry3 error = expected.inverse() * result.T_target_source;
    EXPECT_TRUE(result.converged);
    EXPECT_LT(error.translation().norm(), 0.01) << variant.name;
    EXPECT_LT(rotationAngle(error.linear()), 0.2 * kDegree) << variant.name;
    EXPECT_GT(result.inlier_ratio, 0.8);
    EXPECT_GT(result.num_inliers, 0u);
    EXPECT_LT(result.fitness, 5.0);
    RecordProperty(inverse ? "inverse_error_mm_mdeg" : "forward_error_mm_mdeg",
                   std::to_string(1000.0 * error.translation().norm()) + " " +
                       std::to_string(1000.0 * rotationAngle(error.linear()) / kDegree));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Variants, SyntheticRoom, ::testing::Combine(::testing::ValuesIn(variants()), ::testing::Values(0, 1, 2)),
    [](const auto& info) {
      return std::get<0>(info.param).name + "_pose" + std::to_string(std::get<1>(info.param));
    });

class SyntheticRoomResult : public ::testing::Test {
 protected:
  void SetUp() override {
    settings_.downsampling_resolution_m = 0.1;
    settings_.voxel_resolution_m = 0.2;
    settings_.coarse_voxel_resolution_m = 0.5;
    target_ = prepareCloud(sampleRoom(1), settings_);
    source_ = prepareCloud(transformed(T_target_source_.inverse(), sampleRoom(2)), settings_);
    maps_ = buildVoxelMaps(target_, settings_);
  }
  RegistrationSettings settings_;
  Isometry3 T_target_source_ = poseOf(0.3, -0.2, 0.05, 1.0, -1.0, 8.0);
  PreparedCloud target_, source_;
  std::vector<GaussianVoxelMap> maps_;
};

TEST_F(SyntheticRoomResult, HessianIsSymmetricPositiveDefiniteAtConvergence) {
  const RegistrationResult result = alignVGICP(maps_, source_.points, source_.covariances,
                                               Isometry3::Identity(), settings_);
  ASSERT_TRUE(result.converged);
  EXPECT_LT((result.H - result.H.transpose()).norm(), 1e-9 * result.H.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> solver(result.H);
  // A closed room constrains all six degrees of freedom: well conditioned, not just PD.
  EXPECT_GT(solver.eigenvalues().minCoeff(), 1e-3 * solver.eigenvalues().maxCoeff());
  // At the minimum the gradient is small relative to the curvature: the Newton step is tiny.
  const Vector6 step = result.H.ldlt().solve(result.b);
  EXPECT_LT(step.head<3>().norm(), 1e-3);
  EXPECT_LT(step.tail<3>().norm(), 1e-3);
}

TEST_F(SyntheticRoomResult, FitnessSeparatesGoodFromWrongAlignments) {
  RegistrationSettings evaluate_only = settings_;
  evaluate_only.max_iterations = 0;  // score the given pose as it is
  const GaussianVoxelMap& fine = maps_.back();
  const RegistrationResult at_truth =
      alignVGICP(fine, source_.points, source_.covariances, T_target_source_, evaluate_only);
  const RegistrationResult off = alignVGICP(
      fine, source_.points, source_.covariances,
      T_target_source_ * poseOf(0.15, 0.0, 0.0, 0.0, 0.0, 3.0), evaluate_only);
  EXPECT_EQ(at_truth.iterations, 0);
  EXPECT_LT(at_truth.fitness * 10.0, off.fitness);
  EXPECT_GT(at_truth.inlier_ratio, off.inlier_ratio);
}

TEST_F(SyntheticRoomResult, ThreadsGiveTheSameEstimate) {
  RegistrationSettings two = settings_;
  two.num_threads = 2;
  const RegistrationResult one_thread = alignVGICP(maps_, source_.points, source_.covariances,
                                                   Isometry3::Identity(), settings_);
  const RegistrationResult two_threads =
      alignVGICP(maps_, source_.points, source_.covariances, Isometry3::Identity(), two);
  const Isometry3 diff = one_thread.T_target_source.inverse() * two_threads.T_target_source;
  EXPECT_LT(diff.translation().norm(), 1e-6);
  EXPECT_LT(rotationAngle(diff.linear()), 1e-6);
  EXPECT_EQ(one_thread.num_inliers, two_threads.num_inliers);
}

TEST_F(SyntheticRoomResult, MaxCorrespondenceDistanceDropsFarPairs) {
  RegistrationSettings evaluate_only = settings_;
  evaluate_only.max_iterations = 0;
  const GaussianVoxelMap& fine = maps_.back();
  const RegistrationResult all =
      alignVGICP(fine, source_.points, source_.covariances, T_target_source_, evaluate_only);
  // Within a 0.2 m voxel a point is at most ~0.35 m from the voxel mean; 5 cm keeps some.
  evaluate_only.max_correspondence_distance_m = 0.05;
  const RegistrationResult near =
      alignVGICP(fine, source_.points, source_.covariances, T_target_source_, evaluate_only);
  EXPECT_LT(near.num_inliers, all.num_inliers);
  EXPECT_GT(near.num_inliers, 0u);
  evaluate_only.max_correspondence_distance_m = 1e-9;
  const RegistrationResult none =
      alignVGICP(fine, source_.points, source_.covariances, T_target_source_, evaluate_only);
  EXPECT_EQ(none.num_inliers, 0u);
  EXPECT_FALSE(none.converged);
}

// Two clouds that share gravity: the 4-DoF solve recovers x, y, z and yaw and leaves the guess's
// roll and pitch exactly as they were, even when the surfaces are sampled differently.
TEST_F(SyntheticRoomResult, GravityAlignedSolveKeepsTheGuessTilt) {
  const Isometry3 truth = poseOf(0.3, -0.2, 0.05, 0.0, 0.0, 8.0);
  const PreparedCloud source = prepareCloud(transformed(truth.inverse(), sampleRoom(2)), settings_);
  RegistrationSettings gravity = settings_;
  gravity.gravity_aligned = true;
  const Isometry3 guess = poseOf(0.0, 0.0, 0.0, 0.0, 0.0, 2.0);
  const RegistrationResult r = alignVGICP(maps_, source.points, source.covariances, guess, gravity);
  ASSERT_TRUE(r.converged);
  const Vector3 up = r.T_target_source.linear() * Vector3::UnitZ();
  EXPECT_NEAR(up.z(), 1.0, 1e-12);  // no tilt at all, not merely a small one
  const Isometry3 error = truth.inverse() * r.T_target_source;
  EXPECT_LT(error.translation().norm(), 0.01);
  EXPECT_LT(rotationAngle(error.linear()), 0.1 * kDegree);
}

TEST(Vgicp, EmptyOrMismatchedInputsDoNotConverge) {
  GaussianVoxelMap target(0.5);
  const PointCloud points{{0.0, 0.0, 0.0}};
  const RegistrationSettings settings;
  RegistrationResult result =
      alignVGICP(target, points, {Matrix3::Identity()}, Isometry3::Identity(), settings);
  EXPECT_FALSE(result.converged);  // empty target
  EXPECT_EQ(result.num_inliers, 0u);
  target.insert(points, {Matrix3::Identity()});
  result = alignVGICP(target, points, {}, Isometry3::Identity(), settings);
  EXPECT_FALSE(result.converged);  // covariance count differs
  result = align(PointCloud{}, PointCloud{}, makePose(1.0, 0.0, 0.0, 0.0), settings);
  EXPECT_FALSE(result.converged);
  EXPECT_TRUE(result.T_target_source.isApprox(makePose(1.0, 0.0, 0.0, 0.0)));
}

}  // namespace
}  // namespace sgraphs
