#include "agent/input/source_factory.hpp"

#include "agent/input/deskew_source.hpp"
#include "agent/input/lidar_odometry_source.hpp"
#include "sim/sensor_sources.hpp"

namespace sgraphs::input {
namespace {

std::unique_ptr<SensorSource> makeRawSource(const agent::InputSection& input) {
  if (input.type == "sim") return sim::makeSimSource(input.scenario, input.seed, input.robot);
  if (input.type == "dataset") return sim::makeDatasetSource(input.path);
  return nullptr;
}

}  // namespace

std::unique_ptr<SensorSource> makeSensorSource(const agent::InputSection& input) {
  std::unique_ptr<SensorSource> source = makeRawSource(input);
  if (!source) return nullptr;
  // LiDAR odometry deskews with its own motion estimate; wheel odometry's scans are deskewed
  // with the odometry's motion when they carry per-point times (otherwise nothing changes).
  if (input.odometry == "lidar") {
    return std::make_unique<LidarOdometrySource>(std::move(source), input.lidar_odometry);
  }
  return std::make_unique<DeskewSource>(std::move(source));
}

}  // namespace sgraphs::input
