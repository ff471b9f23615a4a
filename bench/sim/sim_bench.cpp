// Simulator costs: one LiDAR scan (target: VLP-16 <= 10 ms on one core) and whole exports.
//   build-sim/bin/sim_bench
#include <benchmark/benchmark.h>

#include <filesystem>

#include "sim/export.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace sgraphs::sim;

const Simulation& constructionSite() {
  static const Simulation sim(loadScenario("construction_site"), 1);
  return sim;
}

// One scan from frames spread over robot a's walk (rooms and corridors).
void scan(benchmark::State& state, LidarKind kind) {
  const Simulation& sim = constructionSite();
  const RobotRun& run = *sim.robot("a");
  const LidarModel model = lidarModel(kind);
  std::size_t k = 0, points = 0;
  for (auto _ : state) {
    Rng rng(k);
    const Scan s = simulateScan(sim.world(), run.T_world_sensor[(k * 97) % run.frames()], model, rng);
    points += s.points_sensor.size();
    benchmark::DoNotOptimize(s.points_sensor.data());
    ++k;
  }
  state.counters["points"] = benchmark::Counter(static_cast<double>(points) / k);
  state.counters["rays/s"] = benchmark::Counter(
      static_cast<double>(model.elevations_rad.size() * model.azimuth_steps) * k, benchmark::Counter::kIsRate);
}
void BM_ScanVlp16(benchmark::State& state) { scan(state, LidarKind::Vlp16); }
void BM_ScanHdl64(benchmark::State& state) { scan(state, LidarKind::Hdl64); }
BENCHMARK(BM_ScanVlp16)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScanHdl64)->Unit(benchmark::kMillisecond);

// The same frames through Simulation::scan with every effect on (construction_site_real: each
// azimuth step from its own pose, people, round clutter, glass, wall relief).
void BM_ScanVlp16AllEffects(benchmark::State& state) {
  static const Simulation sim(loadScenario("construction_site_real"), 1);
  const RobotRun& run = *sim.robot("a");
  std::size_t k = 0, points = 0;
  for (auto _ : state) {
    const Scan s = sim.scan(run, (k * 97) % run.frames());
    points += s.points_sensor.size();
    benchmark::DoNotOptimize(s.points_sensor.data());
    ++k;
  }
  state.counters["points"] = benchmark::Counter(static_cast<double>(points) / k);
}
BENCHMARK(BM_ScanVlp16AllEffects)->Unit(benchmark::kMillisecond);

// The grid's cell size (m, Arg / 10): a cell must be small enough to hold few boxes and large
// enough that rays cross few cells.
void BM_ScanVlp16CellSize(benchmark::State& state) {
  const Simulation& sim = constructionSite();
  const BoxWorld world(sim.building(), static_cast<double>(state.range(0)) / 10.0);
  const RobotRun& run = *sim.robot("a");
  const LidarModel model = vlp16();
  std::size_t k = 0;
  for (auto _ : state) {
    Rng rng(k);
    const Scan s = simulateScan(world, run.T_world_sensor[(k * 97) % run.frames()], model, rng);
    benchmark::DoNotOptimize(s.points_sensor.data());
    ++k;
  }
}
BENCHMARK(BM_ScanVlp16CellSize)->Arg(3)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

// Whole construction_site export (both robots, ~143 s each): load + plan + write, with scans
// thinned to the given rate in Hz (10 = every frame, as the sim source gives them; 0 = --no-scans).
void BM_ExportConstructionSite(benchmark::State& state) {
  const double scan_hz = static_cast<double>(state.range(0)) / 10.0;
  const auto dir = std::filesystem::temp_directory_path() / "sgraphs_sim_bench_export";
  std::size_t bytes = 0;
  for (auto _ : state) {
    const Simulation sim(loadScenario("construction_site"), 1);
    const ExportResult r = exportDataset(sim, dir.string(), {scan_hz, scan_hz > 0.0});
    if (!r.ok) state.SkipWithError(r.error.c_str());
    bytes = r.bytes_written;
  }
  std::filesystem::remove_all(dir);
  state.counters["MB"] = benchmark::Counter(bytes / 1e6);
}
BENCHMARK(BM_ExportConstructionSite)->Arg(0)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_PlanLargeFloor(benchmark::State& state) {
  for (auto _ : state) {
    const Simulation sim(loadScenario("large_floor"), 1);
    benchmark::DoNotOptimize(sim.robots().size());
  }
}
BENCHMARK(BM_PlanLargeFloor)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
