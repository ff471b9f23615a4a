// The simulator's two implementations of the agent's input (agent/input/sensor_source.hpp): the
// simulator itself (input.type: sim, scans ray-cast lazily) and a dataset directory written by
// `sgraphs-sim export` or recorded elsewhere (input.type: dataset). Both go through the same
// simulator code, so for one scenario/seed/robot the sim source and an unthinned export give
// the same frames and scans.
//
// Dataset sources return only the frames that have a scan file; `index` is the simulator's
// frame index (the scan file's number), so a full-rate export gives 0, 1, 2, ... and an export
// thinned with --scan-hz 1 gives 0, 10, 20, ... (still strictly increasing, in time order).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "agent/input/sensor_source.hpp"

namespace sgraphs::sim {

// input.type: sim — no files; scans generated on demand. Throws std::runtime_error with a clear
// message on a bad scenario or an unknown robot.
std::unique_ptr<input::SensorSource> makeSimSource(const std::string& scenario_name_or_file,
                                                   std::uint64_t seed, const std::string& robot);

// input.type: dataset — a directory written by `sgraphs-sim export` (DIR/<robot>/). Throws
// std::runtime_error if odometry.tum is missing or malformed.
std::unique_ptr<input::SensorSource> makeDatasetSource(const std::string& robot_dir);

}  // namespace sgraphs::sim
