// What the broker costs per event, on construction_site's room keyframes (sim, seed 1):
// describing a room, comparing two descriptors, the ring-key search, validating one room
// pair with VGICP, and a whole matching round when a peer's rooms arrive.
#include <benchmark/benchmark.h>

#include "broker/graph_broker.hpp"
#include "broker/room_geometry.hpp"
#include "common/descriptor/scan_context_codec.hpp"
#include "sim/scenario.hpp"
#include "sim_rooms.hpp"

namespace sgraphs {
namespace {

struct Rooms {
  test::SimAgent a, b;
  const broker::OwnRoom& central(const test::SimAgent& agent) const {
    for (const auto& r : agent.rooms) {
      if (r.name == "central") return r.room;
    }
    return agent.rooms.front().room;
  }
};

const Rooms& rooms() {
  static const Rooms instance = [] {
    const sim::Simulation sim(sim::loadScenario("construction_site"), 1);
    return Rooms{test::simulateAgentRooms(sim, "a", 1), test::simulateAgentRooms(sim, "b", 1)};
  }();
  return instance;
}

broker::BrokerConfig configFor(const std::string& self) {
  broker::BrokerConfig config;
  config.self_agent = self;
  return config;
}

void BM_ScanContextFromRoomKeyframe(benchmark::State& state) {
  const auto& room = rooms().central(rooms().a);
  for (auto _ : state) {
    benchmark::DoNotOptimize(ScanContext::fromPoints(room.points_room, ScanContextConfig{}));
  }
  state.counters["points"] = static_cast<double>(room.points_room.size());
}
BENCHMARK(BM_ScanContextFromRoomKeyframe)->Unit(benchmark::kMicrosecond);

void BM_ScanContextDistanceAllShifts(benchmark::State& state) {
  const ScanContext a = ScanContext::fromPoints(rooms().central(rooms().a).points_room, {});
  const ScanContext b = ScanContext::fromPoints(rooms().central(rooms().b).points_room, {});
  for (auto _ : state) benchmark::DoNotOptimize(distance(a, b));
}
BENCHMARK(BM_ScanContextDistanceAllShifts)->Unit(benchmark::kMicrosecond);

void BM_DescriptorDecode(benchmark::State& state) {
  const CompactScanContext compact =
      encodeScanContext(ScanContext::fromPoints(rooms().central(rooms().a).points_room, {}));
  for (auto _ : state) benchmark::DoNotOptimize(decodeScanContext(compact));
  state.counters["wire_bytes"] = static_cast<double>(compact.cells.size() + 12);
}
BENCHMARK(BM_DescriptorDecode)->Unit(benchmark::kMicrosecond);

// One candidate validated: coarse and fine VGICP of b's central room onto a's, from the
// descriptor's yaw (arg 0) or its half turn (arg 1): what the broker runs per yaw hypothesis.
// Here the descriptor's best shift is the half turn of the truth (the central room is nearly
// symmetric), so arg 1 is the right one and arg 0 shows what a wrong yaw scores.
void BM_RoomPairRegistration(benchmark::State& state) {
  const broker::BrokerConfig config = configFor("a");
  const auto& own = rooms().central(rooms().a);
  const auto& peer = rooms().central(rooms().b);
  const broker::PreparedRoom target =
      broker::prepareRoom(voxelDownsample(own.points_room, config.geometry_voxel_m), own.size_m, config);
  const auto geometry = broker::decodeRoomCloud(
      broker::encodeRoomCloud(voxelDownsample(peer.points_room, config.geometry_voxel_m),
                              config.geometry_resolution_m),
      config.max_geometry_bytes);
  const broker::PreparedRoom source = broker::prepareRoom(geometry.points_room, peer.size_m, config);
  const double yaw = distance(ScanContext::fromPoints(own.points_room, config.descriptor),
                              ScanContext::fromPoints(peer.points_room, config.descriptor))
                         .yaw_rad +
                     (state.range(0) == 1 ? M_PI : 0.0);
  broker::RoomRegistration last;
  for (auto _ : state) {
    last = broker::registerRooms(target, source, yaw, config);
    benchmark::DoNotOptimize(last);
  }
  state.counters["source_points"] = static_cast<double>(source.cloud.points.size());
  state.counters["inlier_ratio"] = last.result.inlier_ratio;
  state.counters["passed"] = last.passed ? 1.0 : 0.0;
  state.counters["geometry_bytes"] = static_cast<double>(
      broker::wireBytes(broker::encodeRoomCloud(geometry.points_room, 0.01)));
}
BENCHMARK(BM_RoomPairRegistration)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A whole exchange: a holds its rooms, b's descriptors arrive, a requests, b answers, a
// validates and publishes (room keyframes prepared outside the loop's clock).
void BM_FullAlignmentExchange(benchmark::State& state) {
  for (auto _ : state) {
    state.PauseTiming();
    broker::GraphBroker a(configFor("a")), b(configFor("b"));
    for (const auto& r : rooms().b.rooms) b.setOwnRoom(r.room);
    state.ResumeTiming();
    for (const auto& r : rooms().a.rooms) a.setOwnRoom(r.room);
    for (const auto& r : rooms().b.rooms) a.onPeerDescriptor(*b.ownDescriptor(r.room.room_id));
    const broker::BrokerOutput first = a.step(0.0);
    for (const auto& request : first.geometry_requests) {
      a.onPeerGeometry(*b.geometryFor(request.room_id));
    }
    const broker::BrokerOutput second = a.step(1.0);
    if (second.alignments.empty()) state.SkipWithError("no alignment");
  }
}
BENCHMARK(BM_FullAlignmentExchange)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace sgraphs

BENCHMARK_MAIN();
