// The input an agent plays, chosen by its config (input.type): the simulator or a dataset
// directory. Programs that offer these inputs link sgraphs_agent_inputs; the daemon library
// takes the source it is given and never sees the simulator.
#pragma once

#include <memory>

#include "agent/daemon/config.hpp"
#include "agent/input/sensor_source.hpp"

namespace sgraphs::input {

// input.type sim | dataset: the source; none: nullptr. With input.odometry lidar it is wrapped
// in a LidarOdometrySource (input.lidar_odometry), otherwise in a DeskewSource (a no-op for
// scans without per-point times). Throws std::runtime_error naming the scenario, dataset or
// robot when the source cannot start.
std::unique_ptr<SensorSource> makeSensorSource(const agent::InputSection& input);

}  // namespace sgraphs::input
