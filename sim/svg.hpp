// `sgraphs-sim svg`: the building from above (walls, clutter, labelled rooms) and each robot's
// ground-truth path in its own colour, with its start marked.
#pragma once

#include <string>

#include "sim/simulation.hpp"

namespace sgraphs::sim {

std::string renderSvg(const Simulation& sim);

}  // namespace sgraphs::sim
