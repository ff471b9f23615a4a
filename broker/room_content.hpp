// What a room holds besides its walls, floor and ceiling: furniture, pillars, fittings. Rooms
// of one size are told apart by it (offices, hotel rooms, wards along a corridor): the walls of
// two such rooms register onto each other as well as two views of one room, their contents do
// not. The content is the room keyframe's points inside its outline, away from the walls and
// from floor and ceiling; two rooms' contents overlap when one's points lie on the other's
// surfaces under the registration.
#pragma once

#include "common/geometry.hpp"
#include "common/point_cloud.hpp"
#include "common/registration/gaussian_voxel_map.hpp"

namespace sgraphs::broker {

struct RoomContentConfig {
  double wall_margin_m = 0.25;  // points within this of a wall belong to the wall (m)
  double floor_margin_m = 0.25; // and within this of the floor or the ceiling (m)
  int min_points = 15;          // fewer content points in both rooms: two bare rooms, not compared
  // Share of both rooms' content points within the fine correspondence distance of the other
  // room's surfaces: the same room seen by two robots 0.965-1.0, two same-size rooms furnished
  // differently at most 0.70 (broker/README.md has the table).
  double min_overlap = 0.8;
};

// The heading in [0, 90) deg (1 deg steps) that turns a room keyframe's walls onto the axes:
// the walls' directions maximise the peaks of the points' histograms along x and y.
double wallHeading(const PointCloud& points_room);

// The direction, in the keyframe's x-y plane, of the walls along which its points extend
// farthest (heading refined to 0.1 deg): a corridor's axis. Unit x for fewer than 10 points.
Eigen::Vector2d longAxis(const PointCloud& points_room);

// The room's content in its own frame (points_room: room frame, origin at the room's centre
// on the floor; size_m: its wall-pair widths, either order). The outline's heading is found
// from the points (wallHeading), so rooms at any heading in their map are handled. Empty without a size.
PointCloud roomContent(const PointCloud& points_room, const Eigen::Vector2d& size_m,
                       const RoomContentConfig& config);

// Share of content_source's points within max_distance_m of a Gaussian mean of target_fine
// (the other room's surfaces, its frame) under T_target_source; negative when content_source
// has fewer than min_points (no content to judge by).
double contentOverlap(const PointCloud& content_source, const GaussianVoxelMap& target_fine,
                      const Isometry3& T_target_source, double max_distance_m, int min_points);

}  // namespace sgraphs::broker
