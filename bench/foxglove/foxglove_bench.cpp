// What a publisher pays: FoxgloveServer::publish with no subscriber (the latched copy only), and
// FoxgloveView::update of one scene per agent with no client connected (the JSON of the scenes).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "tools/foxglove/foxglove_server.hpp"
#include "tools/foxglove/foxglove_view.hpp"

namespace {

using namespace sgraphs;

void BM_PublishNoSubscriber(benchmark::State& state) {
  foxglove::FoxgloveServer server(foxglove::ServerOptions{});
  const auto channel = server.advertise({"/map", "test.Map", "{}"});
  const std::string payload =
      "\"" + std::string(static_cast<std::size_t>(state.range(0)), 'm') + "\"";
  std::uint64_t t = 0;
  for (auto _ : state) benchmark::DoNotOptimize(server.publish(channel, ++t, payload));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
}
BENCHMARK(BM_PublishNoSubscriber)->Arg(1 << 10)->Arg(64 << 10);

// A map of `rooms` rooms with four walls each and a 1000-pose trajectory, per agent.
viz::Scene scene(const std::string& agent, int rooms) {
  viz::Scene s;
  s.frame = viz::mapFrame(agent);
  for (int i = 0; i < rooms; ++i) {
    const Eigen::Vector3d c(6.0 * (i % 10), 6.0 * (i / 10), 0.0);
    s.rooms.push_back({agent, i, 4, c, 5.0, 5.0, 0.0});
    for (int w = 0; w < 4; ++w)
      s.walls.push_back({agent, 4 * i + w, c, c + Eigen::Vector3d(2.5, w, 0), 0.0, 2.5});
  }
  viz::SceneTrajectory path{agent, {}};
  for (int i = 0; i < 1000; ++i) path.poses.emplace_back(0.1 * i, Eigen::Isometry3d::Identity());
  s.trajectories.push_back(path);
  return s;
}

void BM_ViewUpdateNoClient(benchmark::State& state) {
  foxglove::FoxgloveView view({"127.0.0.1", 0, "bench"});
  const std::vector<viz::Scene> scenes{scene("a", static_cast<int>(state.range(0))),
                                       scene("b", static_cast<int>(state.range(0)))};
  for (auto _ : state) view.update(scenes);
}
BENCHMARK(BM_ViewUpdateNoClient)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
