// Roll and pitch of a legged robot's body while it walks (effects.sway): one sine per axis,
//   roll(t) = A_r sin(2 pi f_r t + phi_r),  pitch(t) = A_p sin(2 pi f_p t + phi_p),
// applied to the sensor about its own origin: T_world_sensor(t) = T_world_body(t) * Ry(pitch) Rx(roll),
// where T_world_body is the gravity-aligned pose of the planned walk. The phases are fixed per
// (building seed, robot), so the ground truth does not depend on the run seed.
#pragma once

#include <cstdint>
#include <string>

#include "common/geometry.hpp"
#include "sim/scenario.hpp"

namespace sgraphs::sim {

struct SwayPhase {
  double roll = 0.0, pitch = 0.0;  // rad
};

SwayPhase swayPhase(std::uint64_t building_seed, const std::string& robot);

// Ry(pitch(t)) * Rx(roll(t)); the identity when the sway is off.
Matrix3 swayRotation(const SwaySpec& sway, const SwayPhase& phase, double t);

}  // namespace sgraphs::sim
