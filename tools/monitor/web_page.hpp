// The monitor's live page (GET /): one self-contained HTML file with its script, no external
// resources. It polls /scene.json and /fleet.json every second and draws the merged map top-down
// as SVG in a fixed 800 x 600 viewport at the page's top-left corner, the peer table beside it.
//
// Drawing, so that a test can find pixels: the world window is ?bbox=xmin,ymin,xmax,ymax (metres
// in the scene's frame) or, without it, the scene's extent plus 1 m; it is scaled uniformly by
// s = min(800 / (xmax - xmin), 600 / (ymax - ymin)) and centred, so a point (x, y) lands on
// pixel (ox + s (x - xmin), oy + s (ymax - y)) with ox = (800 - s (xmax - xmin)) / 2 and
// oy = (600 - s (ymax - ymin)) / 2. Background white; rooms filled opaque in their agent's
// colour halfway to white (each channel round((c + 255) / 2)), in the order (agent name, room
// id), so a later name covers an earlier one; walls on top as 2-pixel lines in the full colour.
#pragma once

#include <string>

namespace sgraphs::monitor {

const std::string& webPage();

}  // namespace sgraphs::monitor
