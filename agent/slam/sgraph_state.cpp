// Saving and restoring the S-Graph (the agent's state store): a copy of every member that the
// per-keyframe step reads, so that a restored graph goes on exactly as the saved one would.
#include <utility>

#include "agent/slam/sgraph.hpp"

namespace sgraphs::slam {

SGraphState SGraph::state() const {
  SGraphState s;
  s.odometry = odometry_;
  s.keyframes = keyframes_;
  s.planes = planes_;
  s.observations = observations_;
  s.registrations = registrations_;
  s.floor = floor_;
  s.rooms = room_mapper_.state();
  s.last_keyframe_odom = keyframer_.last();
  s.timings = timings_;
  return s;
}

void SGraph::restore(SGraphState s) {
  odometry_ = std::move(s.odometry);
  keyframes_ = std::move(s.keyframes);
  planes_ = std::move(s.planes);
  observations_ = std::move(s.observations);
  registrations_ = std::move(s.registrations);
  floor_ = s.floor;
  room_mapper_.restore(std::move(s.rooms));
  keyframer_.restore(s.last_keyframe_odom);
  timings_ = s.timings;
}

}  // namespace sgraphs::slam
