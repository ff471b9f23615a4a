// Where an input goes on after a restart from a saved state: past the frames played before the
// save, then past the frames already gone by on the shared replay clock (those are lost).
#pragma once

#include <cstdint>
#include <optional>

#include "agent/input/sensor_source.hpp"

namespace sgraphs::input {

// `pending` is the source's next frame (nothing played yet); `next_frame` the index of the
// first frame not played before the save (none: the input had ended); `due_s` the replay
// clock's robot time now (none: go on from next_frame). Returns the frames skipped for being
// earlier than due_s; `pending` is left at the first frame to play.
inline std::uint64_t resumeInput(SensorSource& source, std::optional<SensorFrame>& pending,
                                 std::optional<std::uint64_t> next_frame,
                                 std::optional<double> due_s) {
  if (!next_frame) {
    pending.reset();
    return 0;
  }
  while (pending && pending->index < *next_frame) pending = source.next();
  std::uint64_t skipped = 0;
  while (pending && due_s && pending->stamp_s < *due_s) {
    pending = source.next();
    ++skipped;
  }
  return skipped;
}

}  // namespace sgraphs::input
