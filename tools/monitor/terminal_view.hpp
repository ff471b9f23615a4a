// The fleet as text: a full table for a terminal refreshed in place, and one plain line per
// agent for logs (stdout not a terminal).
#pragma once

#include <string>

#include "tools/monitor/fleet_model.hpp"

namespace sgraphs::monitor {

// Peers (state, age, keyframes, rooms, planes), alignments and chains from `reference`,
// bytes/s per topic and rejections; lines end in '\n', no escape codes.
std::string fleetTable(const FleetModel& model, const std::string& reference, int domain, double now_s);

// One line per agent: "agent=a state=mapping alive=yes age=0.4s keyframes=.. rooms=.. ...".
std::string fleetLogLines(const FleetModel& model, const std::string& reference, double now_s);

}  // namespace sgraphs::monitor
