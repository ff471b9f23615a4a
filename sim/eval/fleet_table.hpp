// The summary table of a fleet's report.json, one row per agent: rooms own / imported / ground
// truth, rooms in the map, alignment error per peer, when aligned and complete, ATE, bytes.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sgraphs::eval {

std::string fleetTable(const nlohmann::json& report);

}  // namespace sgraphs::eval
