// The `effects:` section of a scenario file (off unless named; EffectsSpec in sim/scenario.hpp says
// what each effect does).
#include "sim/scenario_parser.hpp"

namespace sgraphs::sim::scenario_parsing {
namespace {

SwayAxis parseSwayAxis(const Parser& p, const YAML::Node& node, const std::string& where) {
  p.checkKeys(node, where, {"amplitude_deg", "frequency_hz"});
  SwayAxis a;
  a.amplitude_deg = p.getOr<double>(node, "amplitude_deg", where, a.amplitude_deg);
  if (!(a.amplitude_deg >= 0.0 && a.amplitude_deg <= 20.0)) p.fail(where + ".amplitude_deg", "must be in [0, 20]");
  a.frequency_hz = p.positive(node, "frequency_hz", where, a.frequency_hz);
  if (!(a.frequency_hz <= 50.0)) p.fail(where + ".frequency_hz", "must be at most 50 Hz");
  return a;
}

}  // namespace

EffectsSpec parseEffects(const Parser& p, const YAML::Node& node, const Scenario& s) {
  const std::string where = "effects";
  p.checkKeys(node, where, {"motion_distortion", "sway", "wall_relief", "round_clutter", "glass", "people"});
  EffectsSpec e;
  e.motion_distortion = p.getOr<bool>(node, "motion_distortion", where, false);
  if (node["sway"]) {
    const YAML::Node n = node["sway"];
    const std::string w = where + ".sway";
    p.checkKeys(n, w, {"roll", "pitch", "imu_sigma_deg"});
    if (n["roll"]) e.sway.roll = parseSwayAxis(p, n["roll"], w + ".roll");
    if (n["pitch"]) e.sway.pitch = parseSwayAxis(p, n["pitch"], w + ".pitch");
    e.sway.imu_sigma_deg = p.getOr<double>(n, "imu_sigma_deg", w, e.sway.imu_sigma_deg);
    if (!(e.sway.imu_sigma_deg >= 0.0)) p.fail(w + ".imu_sigma_deg", "must be >= 0");
  }
  if (node["wall_relief"]) {
    const YAML::Node n = node["wall_relief"];
    const std::string w = where + ".wall_relief";
    p.checkKeys(n, w, {"amplitude", "wavelength"});
    e.wall_relief.amplitude = p.getOr<double>(n, "amplitude", w, e.wall_relief.amplitude);
    if (!(e.wall_relief.amplitude >= 0.0 && e.wall_relief.amplitude < 0.5 * s.building.wall_thickness))
      p.fail(w + ".amplitude", "must be in [0, half the wall thickness)");
    e.wall_relief.wavelength = p.positive(n, "wavelength", w, e.wall_relief.wavelength);
    if (!(e.wall_relief.wavelength >= 0.05 && e.wall_relief.wavelength <= 1000.0))
      p.fail(w + ".wavelength", "must be in [0.05, 1000] m");
  }
  if (node["round_clutter"]) {
    const YAML::Node n = node["round_clutter"];
    const std::string w = where + ".round_clutter";
    p.checkKeys(n, w, {"cylinders", "spheres"});
    e.round_clutter.cylinders = p.getOr<int>(n, "cylinders", w, 0);
    e.round_clutter.spheres = p.getOr<int>(n, "spheres", w, 0);
    if (e.round_clutter.cylinders < 0 || e.round_clutter.spheres < 0 || e.round_clutter.cylinders > 100 ||
        e.round_clutter.spheres > 100)
      p.fail(w, "counts must be in [0, 100] per room");
  }
  if (node["glass"]) {
    const YAML::Node list = node["glass"];
    if (!list.IsSequence()) p.fail(where + ".glass", "expected a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string w = where + ".glass[" + std::to_string(i) + "]";
      p.checkKeys(list[i], w, {"space", "side", "z_min", "z_max"});
      GlassSpec g;
      g.space = p.get<std::string>(list[i], "space", w);
      if (!s.findSpace(g.space)) p.fail(w + ".space", "unknown room or corridor '" + g.space + "'");
      g.side = parseSide(p, p.get<std::string>(list[i], "side", w), w + ".side");
      g.z_min = p.getOr<double>(list[i], "z_min", w, g.z_min);
      g.z_max = p.getOr<double>(list[i], "z_max", w, g.z_max);
      if (!(g.z_min >= 0.0 && g.z_min < g.z_max && g.z_max <= s.building.ceiling_height))
        p.fail(w, "needs 0 <= z_min < z_max <= ceiling_height");
      e.glass.push_back(g);
    }
  }
  if (node["people"]) {
    const YAML::Node n = node["people"];
    const std::string w = where + ".people";
    p.checkKeys(n, w, {"count", "speed", "radius", "height", "spaces"});
    auto& pp = e.people;
    pp.count = p.getOr<int>(n, "count", w, pp.count);
    if (pp.count < 0 || pp.count > 1000) p.fail(w + ".count", "must be in [0, 1000]");
    pp.speed = p.positive(n, "speed", w, pp.speed);
    if (!(pp.speed <= 10.0)) p.fail(w + ".speed", "must be at most 10 m/s");
    pp.radius = p.positive(n, "radius", w, pp.radius);
    pp.height = p.positive(n, "height", w, pp.height);
    pp.spaces = p.getOr<std::vector<std::string>>(n, "spaces", w, {});
    for (const auto& name : pp.spaces)
      if (!s.findSpace(name)) p.fail(w + ".spaces", "unknown room or corridor '" + name + "'");
  }
  if (!s.octree_file.empty() && (!e.glass.empty() || e.wall_relief.amplitude > 0.0 || e.round_clutter.cylinders > 0 ||
                                 e.round_clutter.spheres > 0 || e.people.count > 0))
    p.fail(where, "an octree world takes only motion_distortion and sway (the others need rooms)");
  return e;
}

}  // namespace sgraphs::sim::scenario_parsing
