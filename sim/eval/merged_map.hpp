// The fleet's merged map: every agent's own vertical walls and rooms taken into the first
// agent's frame through that agent's estimated alignments (like the paper's Fig. 3), one layer
// per agent it has aligned, coloured by the agent's place in the fleet.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/svg.hpp"

namespace sgraphs::eval {

// Reads RUN/<robot>/map.json of each robot and RUN/<robots[0]>/alignments.json.
std::vector<sim::MergedMapLayer> mergedMapLayers(const std::vector<std::string>& robots,
                                                 const std::filesystem::path& run);

}  // namespace sgraphs::eval
