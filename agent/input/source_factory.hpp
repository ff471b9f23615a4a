// The input an agent plays, chosen by its config (input.type): the simulator or a dataset
// directory. Programs that offer these inputs link sgraphs_agent_inputs; the daemon library
// takes the source it is given and never sees the simulator.
#pragma once

#include <atomic>
#include <memory>

#include "agent/daemon/config.hpp"
#include "agent/input/sensor_source.hpp"

namespace sgraphs::input {

// input.type sim | dataset | ros2: the source; none: nullptr. Throws std::runtime_error naming
// the scenario, dataset, robot or topic when the source cannot start. `dds` and `stop` are for
// ros2 only: its own DDS participant with `dds` (input.ros2_domain_id, when set, replaces the
// domain), and a wait for messages that ends soon after `stop` is set.
std::unique_ptr<SensorSource> makeSensorSource(const agent::InputSection& input, const dds::DdsConfig& dds = {},
                                               const std::atomic<bool>* stop = nullptr);

}  // namespace sgraphs::input
