#include "sim/svg.hpp"

#include <cstdio>
#include <sstream>

#ifdef SGRAPHS_SIM_OCTOMAP
#include "sim/octree_world.hpp"
#endif

namespace sgraphs::sim {
namespace {

const char* kColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                          "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#393b79", "#637939",
                          "#8c6d31", "#843c39", "#7b4173", "#3182bd"};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", v);
  return b;
}

std::string fixed(double v, int decimals) {
  char b[48];
  std::snprintf(b, sizeof(b), "%.*f", decimals, v);
  return b;
}

const char* kMergedColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                "#ff7f0e", "#17becf", "#8c564b", "#e377c2"};

}  // namespace

std::string renderSvg(const Simulation& sim) {
  const Building& b = sim.building();
  // Obstacles seen from above: the building's boxes, or an octree's occupied columns.
  std::vector<Box> boxes = b.boxes;
#ifdef SGRAPHS_SIM_OCTOMAP
  if (const auto* octree = dynamic_cast<const OctreeWorld*>(&sim.world())) {
    const double half = 0.5 * octree->resolution();
    for (const auto& c : octree->occupiedFootprint(b.floorZ() + 0.3, b.floorZ() + 1.8)) {
      Box box;
      box.min = Vector3(c.x() - half, c.y() - half, b.floorZ());
      box.max = Vector3(c.x() + half, c.y() + half, b.floorZ() + 1.0);
      boxes.push_back(box);
    }
  }
#endif
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  if (!boxes.empty()) lo = hi = boxes[0].min.head<2>();
  for (const auto& box : boxes) {
    lo = lo.cwiseMin(box.min.head<2>());
    hi = hi.cwiseMax(box.max.head<2>());
  }
  for (const auto& run : sim.robots())
    for (const auto& T : run.T_world_sensor) {
      lo = lo.cwiseMin(T.translation().head<2>());
      hi = hi.cwiseMax(T.translation().head<2>());
    }
  const double scale = 20.0, margin = 1.0;  // px per m, m
  const Eigen::Vector2d size = (hi - lo) + Eigen::Vector2d::Constant(2 * margin);
  // World y points up; SVG y points down.
  auto X = [&](double x) { return num((x - lo.x() + margin) * scale); };
  auto Y = [&](double y) { return num((hi.y() - y + margin) * scale); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(size.x() * scale) << "\" height=\""
    << num(size.y() * scale) << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<title>" << sim.scenario().name << "</title>\n";
  for (const auto& sp : b.spaces) {
    const char* fill = sp.spec.kind == SpaceKind::Room ? "#f4f1e8" : "#eef2f6";
    s << "<rect x=\"" << X(sp.spec.min.x()) << "\" y=\"" << Y(sp.spec.max.y()) << "\" width=\""
      << num((sp.spec.max - sp.spec.min).x() * scale) << "\" height=\"" << num((sp.spec.max - sp.spec.min).y() * scale)
      << "\" fill=\"" << fill << "\"/>\n";
  }
  for (const auto& box : boxes) {
    if (box.min.z() > b.floorZ() + b.spec.door_height - 1e-6) continue;  // lintels
    const char* fill = box.surface == Surface::Wall ? "#333333" : box.surface == Surface::Pillar ? "#777777" : "#b09060";
    s << "<rect x=\"" << X(box.min.x()) << "\" y=\"" << Y(box.max.y()) << "\" width=\""
      << num((box.max - box.min).x() * scale) << "\" height=\"" << num((box.max - box.min).y() * scale)
      << "\" fill=\"" << fill << "\"/>\n";
  }
  for (const auto& pane : b.glass)  // drawn over the wall below it
    s << "<rect x=\"" << X(pane.min.x()) << "\" y=\"" << Y(pane.max.y()) << "\" width=\""
      << num((pane.max - pane.min).x() * scale) << "\" height=\"" << num((pane.max - pane.min).y() * scale)
      << "\" fill=\"#7fc8f0\"/>\n";
  for (const auto& o : b.round)
    s << "<circle cx=\"" << X(o.centre.x()) << "\" cy=\"" << Y(o.centre.y()) << "\" r=\"" << num(o.radius * scale)
      << "\" fill=\"#b09060\"/>\n";
  for (const auto& w : sim.walkers())
    s << "<line x1=\"" << X(w.from.x()) << "\" y1=\"" << Y(w.from.y()) << "\" x2=\"" << X(w.to.x()) << "\" y2=\""
      << Y(w.to.y()) << "\" stroke=\"#999\" stroke-width=\"" << num(2 * w.radius * scale)
      << "\" stroke-opacity=\"0.3\" stroke-linecap=\"round\"/>\n";
  for (const auto& sp : b.spaces) {
    s << "<text x=\"" << X(sp.centre().x()) << "\" y=\"" << Y(sp.centre().y())
      << "\" font-family=\"sans-serif\" font-size=\"14\" text-anchor=\"middle\" fill=\"#555\">" << sp.spec.name
      << "</text>\n";
  }
  std::size_t i = 0;
  for (const auto& run : sim.robots()) {
    const char* colour = kColours[i++ % (sizeof(kColours) / sizeof(kColours[0]))];
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" stroke-opacity=\"0.8\" points=\"";
    for (std::size_t k = 0; k < run.frames(); k += 5)
      s << X(run.T_world_sensor[k].translation().x()) << "," << Y(run.T_world_sensor[k].translation().y()) << " ";
    s << "\"/>\n";
    const Vector3 p0 = run.T_world_sensor.front().translation();
    s << "<circle cx=\"" << X(p0.x()) << "\" cy=\"" << Y(p0.y()) << "\" r=\"6\" fill=\"" << colour << "\"/>\n";
    s << "<text x=\"" << X(p0.x()) << "\" y=\"" << Y(p0.y() + 0.5)
      << "\" font-family=\"sans-serif\" font-size=\"14\" font-weight=\"bold\" fill=\"" << colour << "\">"
      << run.spec.name << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string renderMergedMap(const std::vector<MergedMapLayer>& layers, const std::string& base) {
  bool any = false;
  Eigen::Vector2d lo(0, 0), hi(0, 0);
  auto extend = [&](const Vector3& p) {
    if (!any) lo = hi = p.head<2>();
    lo = lo.cwiseMin(p.head<2>());
    hi = hi.cwiseMax(p.head<2>());
    any = true;
  };
  for (const auto& layer : layers) {
    for (const auto& [a, b] : layer.walls) extend(a), extend(b);
    for (const auto& room : layer.rooms) extend(room.first);
  }
  if (!any) return "";
  const double margin = 2.0, scale = 20.0;  // m, px per m
  lo -= Eigen::Vector2d::Constant(margin);
  hi += Eigen::Vector2d::Constant(margin);
  const double w = (hi.x() - lo.x()) * scale, h = (hi.y() - lo.y()) * scale;
  // World y points up; SVG y points down.
  auto X = [&](double x) { return fixed((x - lo.x()) * scale, 1); };
  auto Y = [&](double y) { return fixed((hi.y() - y) * scale, 1); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed(w, 0) << "\" height=\""
    << fixed(h + 30, 0) << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::string legend;
  for (const auto& layer : layers) {
    const char* colour = kMergedColours[layer.colour % (sizeof(kMergedColours) / sizeof(kMergedColours[0]))];
    for (const auto& [a, b] : layer.walls)
      s << "<line x1=\"" << X(a.x()) << "\" y1=\"" << Y(a.y()) << "\" x2=\"" << X(b.x()) << "\" y2=\""
        << Y(b.y()) << "\" stroke=\"" << colour << "\" stroke-width=\"2\" opacity=\"0.7\"/>\n";
    for (const auto& [c, label] : layer.rooms) {
      s << "<circle cx=\"" << X(c.x()) << "\" cy=\"" << Y(c.y()) << "\" r=\"5\" fill=\"" << colour << "\"/>\n";
      s << "<text x=\"" << fixed((c.x() - lo.x()) * scale + 7, 1) << "\" y=\""
        << fixed((hi.y() - c.y()) * scale + 4, 1) << "\" font-size=\"11\" fill=\"" << colour << "\">"
        << label << "</text>\n";
    }
    legend += (legend.empty() ? "" : "  ") + layer.agent;
  }
  s << "<text x=\"10\" y=\"" << fixed(h + 20, 0) << "\" font-size=\"13\">Merged map in the frame of "
    << base << " (through its estimated alignments); colours by source agent: " << legend
    << "</text>\n</svg>\n";
  return s.str();
}

}  // namespace sgraphs::sim
