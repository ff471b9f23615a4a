// The point cloud type shared by every stage: plain Eigen points, as KISS-ICP keeps them.
// Frame-explicit names apply to clouds too: points_keyframe, points_room, points_map.
#pragma once

#include <Eigen/Core>
#include <Eigen/StdVector>
#include <vector>

namespace sgraphs {

using PointCloud = std::vector<Eigen::Vector3d>;

}  // namespace sgraphs
