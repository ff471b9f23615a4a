// LiDAR-only odometry (agent/input/lidar_odometry.hpp) on construction_site, both robots:
// time per VLP-16 scan on one thread and the real-time factor, and the drift of LiDAR
// odometry and of the simulated wheel odometry against ground truth: ATE (Umeyama-aligned
// RMSE) and RPE over 10 m segments of the true path (mean translation and rotation error).
// Scan generation (the simulator's ray casting) is not timed; the time per scan is the CPU
// time of the calling thread in LidarOdometry::registerScan.
//
//   build/bin/lidar_odometry_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "agent/input/deskew.hpp"
#include "agent/input/lidar_odometry.hpp"
#include "sim/eval/trajectory_error.hpp"
#include "sim/ground_truth.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"

namespace sgraphs::input {
namespace {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Rpe {
  double translation_m = 0.0;  // mean over segments
  double rotation_deg = 0.0;
  int segments = 0;
};

// Relative pose error over segments of `length_m` of the true path, one starting at every pose.
Rpe relativePoseError(const std::vector<Isometry3>& estimate, const std::vector<Isometry3>& truth,
                      double length_m) {
  std::vector<double> along{0.0};  // distance walked up to each pose
  for (std::size_t k = 1; k < truth.size(); ++k) {
    along.push_back(along.back() + (truth[k].translation() - truth[k - 1].translation()).norm());
  }
  Rpe rpe;
  std::size_t j = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    j = std::max(j, i);
    while (j < truth.size() && along[j] - along[i] < length_m) ++j;
    if (j >= truth.size()) break;
    const Isometry3 error = (truth[i].inverse() * truth[j]).inverse() *
                            (estimate[i].inverse() * estimate[j]);
    rpe.translation_m += error.translation().norm();
    rpe.rotation_deg += rotationAngle(error.linear()) * 180.0 / M_PI;
    ++rpe.segments;
  }
  if (rpe.segments > 0) {
    rpe.translation_m /= rpe.segments;
    rpe.rotation_deg /= rpe.segments;
  }
  return rpe;
}

std::vector<sim::TumPose> stamped(const std::vector<Isometry3>& poses) {
  std::vector<sim::TumPose> out;
  for (std::size_t k = 0; k < poses.size(); ++k) out.push_back({sim::RobotRun::stamp(k), poses[k]});
  return out;
}

struct Variant {
  const char* name;
  LidarOdometrySettings settings;
};

LidarOdometrySettings gravityAligned() {
  LidarOdometrySettings s;
  s.gravity_aligned = true;
  return s;
}
// Twice the voxels of the defaults: a third fewer points and faster, but it loses track in
// the narrow corridors of construction_site (a voxel straddles a wall and the floor).
LidarOdometrySettings coarse() {
  LidarOdometrySettings s;
  s.downsampling_resolution_m = 0.5;
  s.voxel_resolution_m = 1.0;
  return s;
}

void BM_LidarOdometry(benchmark::State& state, const char* robot, Variant variant,
                      std::uint64_t seed = 1) {
  variant.settings.num_threads = 1;
  for (auto _ : state) {
    const sim::Simulation simulation(sim::loadScenario("construction_site"), seed, robot);
    const sim::RobotRun& run = *simulation.robot(robot);
    LidarOdometry odometry(variant.settings);
    std::vector<Isometry3> lidar, truth, wheel;
    double cpu_s = 0.0, wall_s = 0.0, worst_cpu_s = 0.0;
    double points = 0.0, iterations = 0.0;
    int keyframes = 0, rejected = 0;
    for (std::size_t k = 0; k < run.frames(); ++k) {
      PointCloud points_sensor = simulation.scan(run, k).points_sensor;
      const double cpu0 = threadCpuSeconds();
      const auto wall0 = std::chrono::steady_clock::now();
      const LidarOdometryResult r =
          odometry.registerScan(points_sensor, {}, sim::RobotRun::stamp(k));
      const double cpu = threadCpuSeconds() - cpu0;
      wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      cpu_s += cpu;
      worst_cpu_s = std::max(worst_cpu_s, cpu);
      points += static_cast<double>(r.num_points);
      iterations += r.registration.iterations;
      keyframes += r.keyframe;
      rejected += k > 0 && !r.registered;
      lidar.push_back(r.T_odom_sensor);
      truth.push_back(run.T_odom_sensor_true(k));
      wheel.push_back(run.T_odom_sensor[k]);
    }
    const double n = static_cast<double>(run.frames());
    const auto ate_lidar = eval::absoluteTrajectoryError(stamped(lidar), stamped(truth));
    const auto ate_wheel = eval::absoluteTrajectoryError(stamped(wheel), stamped(truth));
    const Rpe rpe_lidar = relativePoseError(lidar, truth, 10.0);
    const Rpe rpe_wheel = relativePoseError(wheel, truth, 10.0);
    state.counters["scans"] = n;
    state.counters["ms_per_scan"] = 1e3 * cpu_s / n;
    state.counters["wall_ms_per_scan"] = 1e3 * wall_s / n;
    state.counters["worst_ms"] = 1e3 * worst_cpu_s;
    state.counters["rtf"] = (0.1 * n) / cpu_s;
    state.counters["points"] = points / n;
    state.counters["iterations"] = iterations / n;
    state.counters["keyframes"] = keyframes;
    state.counters["rejected"] = rejected;
    state.counters["ate_lidar_m"] = ate_lidar.rmse_m;
    state.counters["ate_wheel_m"] = ate_wheel.rmse_m;
    state.counters["rpe10_lidar_m"] = rpe_lidar.translation_m;
    state.counters["rpe10_wheel_m"] = rpe_wheel.translation_m;
    state.counters["rpe10_lidar_deg"] = rpe_lidar.rotation_deg;
    state.counters["rpe10_wheel_deg"] = rpe_wheel.rotation_deg;
  }
}

const Variant kDefault{"default", LidarOdometrySettings{}};
const Variant kGravity{"gravity_aligned", gravityAligned()};
const Variant kCoarse{"coarse", coarse()};

BENCHMARK_CAPTURE(BM_LidarOdometry, a_default, "a", kDefault)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, b_default, "b", kDefault)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, a_gravity_aligned, "a", kGravity)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, b_gravity_aligned, "b", kGravity)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, a_coarse, "a", kCoarse)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, b_coarse, "b", kCoarse)->Unit(benchmark::kSecond)->Iterations(1);
// Other seeds: the LiDAR noise and the wheel odometry's drift change (--benchmark_filter=seed).
BENCHMARK_CAPTURE(BM_LidarOdometry, a_seed2, "a", kDefault, 2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, b_seed2, "b", kDefault, 2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, a_seed3, "a", kDefault, 3)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, b_seed3, "b", kDefault, 3)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, a_seed4, "a", kDefault, 4)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_LidarOdometry, b_seed4, "b", kDefault, 4)->Unit(benchmark::kSecond)->Iterations(1);

// Deskewing one VLP-16-sized sweep (28.8k points, 1800 distinct times) on one thread.
void BM_DeskewSweep(benchmark::State& state) {
  const sim::Simulation simulation(sim::loadScenario("construction_site"), 1, "a");
  const sim::RobotRun& run = *simulation.robot("a");
  TimedScan scan{simulation.scan(run, 100).points_sensor, {}};
  for (std::size_t i = 0; i < scan.points_sensor.size(); ++i) {
    scan.time_s.push_back(static_cast<float>(0.1 * std::floor(1800.0 * i / scan.points_sensor.size()) / 1800.0));
  }
  const Isometry3 motion = makePose(0.1, 0.0, 0.0, 0.1);
  for (auto _ : state) {
    PointCloud points = scan.points_sensor;
    deskewInPlace(points, scan.time_s, motion, 0.1);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = static_cast<double>(scan.points_sensor.size());
}
BENCHMARK(BM_DeskewSweep)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sgraphs::input

BENCHMARK_MAIN();
