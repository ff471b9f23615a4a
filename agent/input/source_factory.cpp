#include "agent/input/source_factory.hpp"

#include "sim/sensor_sources.hpp"

namespace sgraphs::input {

std::unique_ptr<SensorSource> makeSensorSource(const agent::InputSection& input) {
  if (input.type == "sim") return sim::makeSimSource(input.scenario, input.seed, input.robot);
  if (input.type == "dataset") return sim::makeDatasetSource(input.path);
  return nullptr;
}

}  // namespace sgraphs::input
