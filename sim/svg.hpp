// Top-down drawings. `sgraphs-sim svg`: the building from above (walls, clutter, labelled
// rooms) and each robot's ground-truth path in its own colour, with its start marked. The
// merged map of a fleet: every agent's own walls and rooms in one agent's frame.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/simulation.hpp"

namespace sgraphs::sim {

std::string renderSvg(const Simulation& sim);

// One agent's walls and rooms, already taken into the merged map's frame.
struct MergedMapLayer {
  std::string agent;
  std::size_t colour = 0;  // index into the palette (the agent's place in the fleet)
  std::vector<std::pair<Vector3, Vector3>> walls;      // segment end points
  std::vector<std::pair<Vector3, std::string>> rooms;  // centre, label
};

// The layers coloured by agent, with a caption naming the frame (agent `base`'s) and every
// layer; "" when no layer has a wall or a room.
std::string renderMergedMap(const std::vector<MergedMapLayer>& layers, const std::string& base);

}  // namespace sgraphs::sim
