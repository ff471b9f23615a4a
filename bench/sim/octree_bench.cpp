// One VLP-16 scan of the real building (shared/data/building_fr079, OctoMap ray casting).
//   build-sim/bin/sim_octree_bench
#include <benchmark/benchmark.h>

#include "sim/lidar.hpp"
#include "sim/octree_world.hpp"

namespace {

using namespace sgraphs;
using namespace sgraphs::sim;

void BM_ScanVlp16Fr079(benchmark::State& state) {
  static const OctreeWorld world(std::string(SGRAPHS_SHARED_DATA) + "/building_fr079/geb079.bt");
  // The first known-free viewpoint 1 m above the floor with free space around it.
  const auto box = world.bounds();
  Vector3 view = box.center();
  bool found = false;
  for (double x = box.min().x() + 1.0; x < box.max().x() - 1.0 && !found; x += 1.3) {
    for (double y = box.min().y() + 1.0; y < box.max().y() - 1.0 && !found; y += 0.7) {
      const Vector3 p(x, y, box.min().z() + 1.0);
      found = world.isKnownFree(p) && world.isKnownFree(p + Vector3(0.4, 0, 0)) &&
              world.isKnownFree(p - Vector3(0.4, 0, 0)) && world.isKnownFree(p + Vector3(0, 0.4, 0)) &&
              world.isKnownFree(p - Vector3(0, 0.4, 0));
      if (found) view = p;
    }
  }
  Isometry3 T_world_sensor = Isometry3::Identity();
  T_world_sensor.translation() = view;
  const LidarModel model = vlp16();
  std::size_t k = 0, points = 0;
  for (auto _ : state) {
    Rng rng(k++);
    const Scan s = simulateScan(world, T_world_sensor, model, rng);
    points += s.points_sensor.size();
  }
  state.counters["points"] = benchmark::Counter(static_cast<double>(points) / k);
}
BENCHMARK(BM_ScanVlp16Fr079)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
