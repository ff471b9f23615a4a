#include "sim/gait.hpp"

#include <cmath>

#include "sim/rng.hpp"

namespace sgraphs::sim {

SwayPhase swayPhase(std::uint64_t building_seed, const std::string& robot) {
  Rng rng(streamSeed(building_seed, robot, "sway"));
  SwayPhase p;
  p.roll = rng.uniform(0.0, 2.0 * M_PI);
  p.pitch = rng.uniform(0.0, 2.0 * M_PI);
  return p;
}

Matrix3 swayRotation(const SwaySpec& sway, const SwayPhase& phase, double t) {
  const double deg = M_PI / 180.0;
  const double roll = sway.roll.amplitude_deg * deg * std::sin(2.0 * M_PI * sway.roll.frequency_hz * t + phase.roll);
  const double pitch =
      sway.pitch.amplitude_deg * deg * std::sin(2.0 * M_PI * sway.pitch.frequency_hz * t + phase.pitch);
  return (Eigen::AngleAxisd(pitch, Vector3::UnitY()) * Eigen::AngleAxisd(roll, Vector3::UnitX())).toRotationMatrix();
}

}  // namespace sgraphs::sim
