// VGICP on two real LiDAR scans with a ground-truth relative pose (../shared/data/lidar_pair),
// the acceptance test: from identity and from guesses perturbed by up to 0.5 m and
// 10 degrees, forward (source onto target) and inverse (target onto source, against the
// inverse truth), within 5 cm and 1 degree.
#include "common/registration/vgicp.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <string>

#include "common/io/cloud_io.hpp"

namespace sgraphs {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr double kMaxTranslationError = 0.05;           // m
constexpr double kMaxRotationError = 1.0 * kDegree;     // rad

struct LidarPair {
  PreparedCloud target, source;
  std::vector<GaussianVoxelMap> target_maps, source_maps;
  Isometry3 T_target_source = Isometry3::Identity();
};

const RegistrationSettings& pairSettings() {
  static const RegistrationSettings settings;  // the defaults: 0.25 m clouds, 1.0 -> 0.25 m voxels
  return settings;
}

// Loaded once for the whole suite: reading and preparing ~70k-point clouds costs more than
// an alignment.
const LidarPair* lidarPair() {
  static const std::unique_ptr<LidarPair> pair = []() -> std::unique_ptr<LidarPair> {
    const std::string dir = std::string(SGRAPHS_SHARED_DATA) + "/lidar_pair/";
    const CloudReadResult target = readPointCloud(dir + "target.ply");
    const CloudReadResult source = readPointCloud(dir + "source.ply");
    std::ifstream file(dir + "T_target_source.txt");
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) file >> M(r, c);
    }
    if (!target.ok || !source.ok || !file) return nullptr;
    auto p = std::make_unique<LidarPair>();
    p->T_target_source.matrix() = M;
    p->target = prepareCloud(target.points, pairSettings());
    p->source = prepareCloud(source.points, pairSettings());
    p->target_maps = buildVoxelMaps(p->target, pairSettings());
    p->source_maps = buildVoxelMaps(p->source, pairSettings());
    return p;
  }();
  return pair.get();
}

// A perturbation of the true pose, applied on the right: guess = T_truth * delta.
struct Perturbation {
  std::string name;
  Vector3 translation_m;
  Vector3 rotation_axis;  // unit
  double angle_deg;
};

Isometry3 applied(const Isometry3& T, const Perturbation& p) {
  Isometry3 delta = Isometry3::Identity();
  delta.linear() = Eigen::AngleAxisd(p.angle_deg * kDegree, p.rotation_axis).toRotationMatrix();
  delta.translation() = p.translation_m;
  return T * delta;
}

const Perturbation kIdentity{"identity", Vector3::Zero(), Vector3::UnitZ(), 0.0};

std::vector<Perturbation> perturbations() {
  const double s = 0.5 / std::sqrt(3.0);  // 0.5 m along a diagonal
  return {
      {"x_plus_0_5m", Vector3(0.5, 0.0, 0.0), Vector3::UnitZ(), 0.0},
      {"y_minus_0_5m", Vector3(0.0, -0.5, 0.0), Vector3::UnitZ(), 0.0},
      {"diagonal_0_5m", Vector3(s, -s, s), Vector3::UnitZ(), 0.0},
      {"yaw_plus_10deg", Vector3::Zero(), Vector3::UnitZ(), 10.0},
      {"yaw_minus_10deg", Vector3::Zero(), Vector3::UnitZ(), -10.0},
      {"roll_10deg", Vector3::Zero(), Vector3::UnitX(), 10.0},
      {"pitch_minus_10deg", Vector3::Zero(), Vector3::UnitY(), -10.0},
      {"combined_0_5m_10deg", Vector3(-0.3, 0.4, 0.0), Vector3(0.2, -0.3, 1.0).normalized(), 10.0},
      {"combined_other", Vector3(0.35, 0.2, -0.25), Vector3(-0.5, 0.4, 0.8).normalized(), -10.0},
  };
}

struct Case {
  Perturbation perturbation;  // of the true pose; kIdentity with from_identity = start at I
  bool from_identity = false;
  bool inverse = false;
  VoxelSearch search = VoxelSearch::kDirect1;
  int threads = 1;
};

std::vector<Case> cases() {
  std::vector<Case> all;
  for (bool inverse : {false, true}) {
    all.push_back({kIdentity, true, inverse});
    for (const auto& p : perturbations()) all.push_back({p, false, inverse});
    // Other neighbourhoods and threading must not change the outcome.
    all.push_back({kIdentity, true, inverse, VoxelSearch::kDirect7});
    all.push_back({kIdentity, true, inverse, VoxelSearch::kDirect27});
    all.push_back({perturbations().back(), false, inverse, VoxelSearch::kDirect1, 2});
  }
  return all;
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  std::string name = std::string(c.inverse ? "inverse_" : "forward_") +
                     (c.from_identity ? "from_identity" : c.perturbation.name);
  if (c.search == VoxelSearch::kDirect7) name += "_direct7";
  if (c.search == VoxelSearch::kDirect27) name += "_direct27";
  if (c.threads > 1) name += "_" + std::to_string(c.threads) + "_threads";
  return name;
}

class LidarPairRegistration : public ::testing::TestWithParam<Case> {};

TEST_P(LidarPairRegistration, WithinFiveCentimetresAndOneDegree) {
  const LidarPair* pair = lidarPair();
  ASSERT_NE(pair, nullptr) << "cannot read " << SGRAPHS_SHARED_DATA << "/lidar_pair";
  const Case& c = GetParam();

  // Inverse: register the target scan onto the source scan; the truth is the inverse pose.
  const Isometry3 truth = c.inverse ? pair->T_target_source.inverse() : pair->T_target_source;
  const Isometry3 guess = c.from_identity ? Isometry3::Identity() : applied(truth, c.perturbation);
  const auto& maps = c.inverse ? pair->source_maps : pair->target_maps;
  const PreparedCloud& moving = c.inverse ? pair->target : pair->source;

  RegistrationSettings settings = pairSettings();
  settings.voxel_search = c.search;
  settings.num_threads = c.threads;
  const RegistrationResult result =
      alignVGICP(maps, moving.points, moving.covariances, guess, settings);

  const Isometry3 error = truth.inverse() * result.T_target_source;
  EXPECT_TRUE(result.converged);
  EXPECT_LE(error.translation().norm(), kMaxTranslationError);
  EXPECT_LE(rotationAngle(error.linear()), kMaxRotationError);
  // Real scans of one place from two poses overlap mostly; a wrong basin matches far less.
  EXPECT_GT(result.inlier_ratio, 0.4);
  RecordProperty("translation_error_cm", std::to_string(100.0 * error.translation().norm()));
  RecordProperty("rotation_error_deg", std::to_string(rotationAngle(error.linear()) / kDegree));
}

INSTANTIATE_TEST_SUITE_P(Guesses, LidarPairRegistration, ::testing::ValuesIn(cases()), caseName);

TEST(LidarPairConvenience, AlignDownsamplesAndRegistersRawScans) {
  const std::string dir = std::string(SGRAPHS_SHARED_DATA) + "/lidar_pair/";
  const CloudReadResult target = readPointCloud(dir + "target.ply");
  const CloudReadResult source = readPointCloud(dir + "source.ply");
  const LidarPair* pair = lidarPair();
  ASSERT_TRUE(target.ok && source.ok && pair != nullptr);
  const RegistrationResult result =
      align(target.points, source.points, Isometry3::Identity(), RegistrationSettings{});
  const Isometry3 error = pair->T_target_source.inverse() * result.T_target_source;
  EXPECT_LE(error.translation().norm(), kMaxTranslationError);
  EXPECT_LE(rotationAngle(error.linear()), kMaxRotationError);
}

}  // namespace
}  // namespace sgraphs
