// The project's VGICP against PCL's GeneralizedIterativeClosestPoint on the real LiDAR pair
// (../shared/data/lidar_pair) with the same downsampling (centroid voxels,
// 0.25 m), same initial guess (identity), one thread each; then VGICP on 2 threads.
// VGICP runs coarse to fine (1.0 m then 0.25 m voxels, the RegistrationSettings defaults).
//
// Each timed iteration is one full alignment from downsampled clouds: both methods estimate
// per-point covariances (k = 20) for source and target and build their search structure
// (PCL: two kd-trees; VGICP: one kd-tree per cloud for covariances, then the voxel map),
// then optimise. Counters: translation error (cm), rotation error (deg) and RMS point
// displacement (cm) against ground truth, and the iteration count.
#include <benchmark/benchmark.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "common/geometry.hpp"
#include "common/io/cloud_io.hpp"
#include "common/registration/covariance.hpp"
#include "common/registration/vgicp.hpp"
#include "common/registration/voxel_grid.hpp"

namespace {

using namespace sgraphs;

constexpr double kDownsamplingM = 0.25;

struct LidarPair {
  PointCloud target;
  PointCloud source;
  Isometry3 T_target_source = Isometry3::Identity();
};

const LidarPair& lidarPair() {
  static const LidarPair pair = [] {
    const std::string dir = std::string(SGRAPHS_SHARED_DATA) + "/lidar_pair/";
    LidarPair p;
    const CloudReadResult target = readPointCloud(dir + "target.ply");
    const CloudReadResult source = readPointCloud(dir + "source.ply");
    std::ifstream file(dir + "T_target_source.txt");
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) file >> M(r, c);
    }
    if (!target.ok || !source.ok || !file) {
      std::fprintf(stderr, "cannot read the lidar pair in %s\n", dir.c_str());
      std::exit(1);
    }
    p.target = voxelDownsample(target.points, kDownsamplingM);
    p.source = voxelDownsample(source.points, kDownsamplingM);
    p.T_target_source.matrix() = M;
    return p;
  }();
  return pair;
}

// Forward aligns source onto target; inverse aligns target onto source (vs the inverse truth).
struct Problem {
  const PointCloud& target;
  const PointCloud& source;
  Isometry3 T_truth;
};
Problem problem(bool inverse) {
  const LidarPair& p = lidarPair();
  return inverse ? Problem{p.source, p.target, p.T_target_source.inverse()}
                 : Problem{p.target, p.source, p.T_target_source};
}

void reportErrors(benchmark::State& state, const Problem& problem, const Isometry3& T_estimate,
                  int iterations) {
  const Isometry3 E = problem.T_truth.inverse() * T_estimate;
  state.counters["t_err_cm"] = 100.0 * E.translation().norm();
  state.counters["r_err_deg"] = rotationAngle(E.linear()) * 180.0 / M_PI;
  state.counters["iterations"] = iterations;
  // One figure for both error parts: RMS displacement of the source points between the
  // estimated and the true pose (rotation errors weigh by the points' range).
  double sum_sq = 0.0;
  for (const auto& p : problem.source) sum_sq += (T_estimate * p - problem.T_truth * p).squaredNorm();
  state.counters["point_rms_cm"] =
      100.0 * std::sqrt(sum_sq / static_cast<double>(std::max<std::size_t>(problem.source.size(), 1)));
  state.counters["source_pts"] = static_cast<double>(problem.source.size());
}

pcl::PointCloud<pcl::PointXYZ>::Ptr toPcl(const PointCloud& points) {
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                   static_cast<float>(p.z())));
  }
  return cloud;
}

// range(0): 0 forward, 1 inverse.
void BM_PclGicp(benchmark::State& state) {
  const Problem prob = problem(state.range(0) != 0);
  const auto target = toPcl(prob.target);
  const auto source = toPcl(prob.source);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  int iterations = 0;
  for (auto _ : state) {
    // A fresh object per alignment, so that nothing (kd-trees, covariances) is reused.
    pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
    gicp.setCorrespondenceRandomness(20);
    gicp.setMaximumIterations(64);
    // PCL's default correspondence distance (5 m) is kept: on this pair it is more accurate
    // than 1 m (0.57 vs 0.95 cm), so PCL is compared at its best.
    gicp.setTransformationEpsilon(5e-4);
    gicp.setRotationEpsilon(2e-3);
    gicp.setInputTarget(target);
    gicp.setInputSource(source);
    gicp.align(aligned, Eigen::Matrix4f::Identity());
    T = gicp.getFinalTransformation();
    iterations = gicp.nr_iterations_;
    benchmark::DoNotOptimize(aligned.size());
  }
  Isometry3 T_estimate;
  T_estimate.matrix() = T.cast<double>();
  reportErrors(state, prob, T_estimate, iterations);
}

// range(0): threads; range(1): 0 forward, 1 inverse. Coarse (1.0 m) then fine (0.25 m) voxels.
void BM_Vgicp(benchmark::State& state) {
  const Problem prob = problem(state.range(1) != 0);
  RegistrationSettings settings;
  settings.num_threads = static_cast<int>(state.range(0));
  RegistrationResult result;
  for (auto _ : state) {
    // The clouds are downsampled already: only covariances, voxel maps and the optimisation.
    PreparedCloud target{prob.target, estimateCovariances(prob.target, settings.num_neighbors,
                                                          settings.num_threads)};
    const auto source_covs =
        estimateCovariances(prob.source, settings.num_neighbors, settings.num_threads);
    const std::vector<GaussianVoxelMap> target_maps = buildVoxelMaps(target, settings);
    result = alignVGICP(target_maps, prob.source, source_covs, Isometry3::Identity(), settings);
    benchmark::DoNotOptimize(result.error);
  }
  reportErrors(state, prob, result.T_target_source, result.iterations);
}

// The optimisation alone (covariances and voxel maps prepared once): what scan matching against
// a kept map, or a broker re-validating with cached Gaussians, pays.
void BM_VgicpAlignOnly(benchmark::State& state) {
  const Problem prob = problem(false);
  RegistrationSettings settings;
  settings.num_threads = static_cast<int>(state.range(0));
  const PreparedCloud target{prob.target, estimateCovariances(prob.target)};
  const auto source_covs = estimateCovariances(prob.source);
  const std::vector<GaussianVoxelMap> target_maps = buildVoxelMaps(target, settings);
  RegistrationResult result;
  for (auto _ : state) {
    result = alignVGICP(target_maps, prob.source, source_covs, Isometry3::Identity(), settings);
    benchmark::DoNotOptimize(result.error);
  }
  reportErrors(state, prob, result.T_target_source, result.iterations);
}

}  // namespace

BENCHMARK(BM_PclGicp)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vgicp)
    ->Args({1, 0})
    ->Args({1, 1})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_VgicpAlignOnly)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
