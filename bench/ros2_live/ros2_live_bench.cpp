// The live ROS 2 input's throughput: a Cyclone DDS publisher (test/ros2_live) sends 100 VLP-16
// clouds of construction_site robot a (~28k points, 450 KB each) and their 10 Hz odometry as
// fast as it can, on loopback, with a publisher QoS per run; the stream's consumer only takes
// them. Time: first to last message received. Counters: clouds received per second, the share
// of the published clouds that arrived, and MB/s of cloud data. Domain 198.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "agent/input/ros/ros2_live.hpp"
#include "sim/export.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "test/ros2_live/publisher_process.hpp"
#include "test/support/test_domain.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sgraphs;
using Clock = std::chrono::steady_clock;

constexpr long kClouds = 100;
constexpr int kDomain = 198;

const fs::path& dataset() {
  static const fs::path dir = [] {
    const fs::path out = fs::temp_directory_path() / ("sgraphs-ros2-bench-" + std::to_string(getpid()));
    sim::Simulation sim(sim::loadScenario(std::string(SGRAPHS_SOURCE_DIR) + "/configs/scenarios/construction_site.yaml"),
                        1, "a");
    sim::ExportOptions options;
    options.scan_hz = 1.0;
    if (!sim::exportDataset(sim, out.string(), options).ok) throw std::runtime_error("export failed");
    return out;
  }();
  return dir;
}

void BM_Ros2LiveClouds(benchmark::State& state, const char* qos) {
  double clouds = 0, bytes = 0, seconds = 0;
  for (auto _ : state) {
    input::ros::Ros2LiveOptions options;
    options.wait_s = 20.0;
    options.idle_s = 1.0;
    options.max_clouds = kClouds;  // the consumer keeps up; nothing is dropped for lack of room
    dds::DdsConfig dds;
    dds.domain_id = test::testDomain(kDomain);
    auto stream = input::ros::openRos2Live(dds, {"/points", "/odom"}, options);
    test::PublisherProcess publisher(dds.domain_id, dataset() / "a", 0.0, qos, kClouds, 0.0,
                                     dataset() / "publisher.json");
    std::optional<Clock::time_point> first;
    Clock::time_point last;
    double received = 0, received_bytes = 0;
    while (auto message = stream->next()) {
      last = Clock::now();
      if (!first) first = last;
      if (auto* cloud = std::get_if<input::ros::PointCloud2>(&*message)) {
        received += 1;
        received_bytes += static_cast<double>(cloud->data.size());
      }
    }
    publisher.wait(std::chrono::seconds(30));
    const double s = first ? std::chrono::duration<double>(last - *first).count() : 0.0;
    state.SetIterationTime(s);
    clouds += received;
    bytes += received_bytes;
    seconds += s;
  }
  state.counters["clouds_per_s"] = seconds > 0 ? clouds / seconds : 0.0;
  state.counters["received"] = clouds / (kClouds * static_cast<double>(state.iterations()));
  state.counters["MB_per_s"] = seconds > 0 ? bytes / seconds / 1e6 : 0.0;
}

BENCHMARK_CAPTURE(BM_Ros2LiveClouds, sensor, "sensor")->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ros2LiveClouds, reliable, "reliable")->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ros2LiveClouds, best_effort, "best_effort")
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  fs::remove_all(dataset());
  return 0;
}
