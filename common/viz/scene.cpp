#include "common/viz/scene.hpp"

#include <array>
#include <cstdio>

namespace sgraphs::viz {
namespace {

// Twelve colours that stay apart on white and on a dark background.
constexpr std::array<std::array<std::uint8_t, 3>, 12> kPalette{{
    {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40}, {148, 103, 189},
    {140, 86, 75}, {227, 119, 194}, {23, 190, 207}, {188, 189, 34}, {0, 0, 128},
    {128, 128, 0}, {0, 128, 128},
}};

// A polynomial hash with a base coprime to the palette's size: names that differ only in
// their last character (robot_a, robot_b, ...) get different colours, up to twelve of them.
std::size_t paletteIndex(const std::string& agent) {
  std::size_t index = 0;
  for (unsigned char c : agent) index = (index * 7 + c) % kPalette.size();
  return index;
}

}  // namespace

Rgba agentColour(const std::string& agent) {
  const auto& c = kPalette[paletteIndex(agent)];
  return Rgba{c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f};
}

std::string agentColourHex(const std::string& agent) {
  const auto& c = kPalette[paletteIndex(agent)];
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x", c[0], c[1], c[2]);
  return text;
}

}  // namespace sgraphs::viz
