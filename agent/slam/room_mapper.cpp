#include "agent/slam/room_mapper.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace sgraphs::slam {
namespace {

int sharedPlanes(const Room& a, const Room& b) {
  int shared = 0;
  for (int p : a.planes)
    if (p >= 0 && std::find(b.planes.begin(), b.planes.end(), p) != b.planes.end()) ++shared;
  return shared;
}

}  // namespace

bool RoomMapper::conflicts(const Room& kept, const std::vector<Room>& rooms) const {
  for (const Room& room : rooms) {
    Eigen::Vector2d offset = (room.centre_map - kept.centre_map).head<2>();
    if (room.kind == RoomKind::kTwoWall || kept.kind == RoomKind::kTwoWall) {
      // Along a corridor only its own length is the same place: a room beyond its end is not.
      const Room& corridor = room.kind == RoomKind::kTwoWall ? room : kept;
      const Eigen::Vector2d axis = corridor.axis_map.head<2>().normalized();
      const double along = offset.dot(axis);
      const double half_length = 0.5 * std::max(corridor.length_m, corridor.width_m);
      offset -= std::clamp(along, -half_length, half_length) * axis;
    }
    if (offset.norm() < config_.max_centre_distance_m || sharedPlanes(room, kept) >= 2) return true;
  }
  return false;
}

void RoomMapper::update(std::vector<Room> detections) {
  std::vector<char> claimed(known_.size(), 0);
  active_.clear();
  for (Room& room : detections) {
    int best = -1;
    double best_distance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < known_.size(); ++i) {
      if (claimed[i]) continue;
      Eigen::Vector2d offset = (known_[i].centre_map - room.centre_map).head<2>();
      // A corridor's centre slides along its axis as more of it is seen: compare across it.
      if (room.kind == RoomKind::kTwoWall && known_[i].kind == RoomKind::kTwoWall) {
        const Eigen::Vector2d axis = room.axis_map.head<2>().normalized();
        offset -= offset.dot(axis) * axis;
      }
      const double distance = offset.norm();
      const int shared = sharedPlanes(known_[i], room);
      // A two-wall room that became four-wall keeps its id (it shares its two planes).
      const int needed = std::min(config_.min_shared_planes,
                                  room.kind == RoomKind::kTwoWall ? 2 : config_.min_shared_planes);
      if (distance < config_.max_centre_distance_m && shared >= needed &&
          distance < best_distance) {
        best = static_cast<int>(i);
        best_distance = distance;
      }
    }
    if (best < 0) {
      room.id = static_cast<int>(known_.size());
      room.revision = 0;
      known_.push_back(room);
      updates_.push_back(1);
      last_seen_.push_back(0);
      claimed.push_back(1);
    } else {
      const Room& old = known_[best];
      room.id = old.id;
      room.source_agent = old.source_agent;
      const bool changed = old.planes != room.planes || old.kind != room.kind ||
                           (old.centre_map - room.centre_map).norm() > 1e-3 ||
                           old.keyframes != room.keyframes;
      room.revision = old.revision + (changed ? 1 : 0);
      known_[best] = room;
      ++updates_[best];
      claimed[best] = 1;
    }
    active_.push_back(room);
  }
  // Confirmed rooms missed by this update stay, unless a detected room took their place; the
  // most recently seen first, so that a room's replacement wins over the room it replaced.
  ++update_count_;
  for (size_t i = 0; i < known_.size(); ++i) {
    if (claimed[i]) last_seen_[i] = update_count_;
  }
  std::vector<size_t> missed;
  for (size_t i = 0; i < known_.size(); ++i) {
    if (!claimed[i] && updates_[i] >= config_.min_updates_to_keep) missed.push_back(i);
  }
  std::stable_sort(missed.begin(), missed.end(), [&](size_t a, size_t b) { return last_seen_[a] > last_seen_[b]; });
  for (const size_t i : missed) {
    if (!conflicts(known_[i], active_)) active_.push_back(known_[i]);
  }
  std::sort(active_.begin(), active_.end(),
            [](const Room& a, const Room& b) { return a.id < b.id; });
}

void RoomMapper::restore(State state) {
  known_ = std::move(state.known);
  updates_ = std::move(state.updates);
  last_seen_ = std::move(state.last_seen);
  update_count_ = state.update_count;
  active_ = std::move(state.active);
}

}  // namespace sgraphs::slam
