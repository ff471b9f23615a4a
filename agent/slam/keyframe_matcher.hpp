// KeyframeMatcher: registration of each new keyframe's cloud onto the last few keyframes'
// clouds (VGICP, common/registration/vgicp.hpp), as relative-pose edges of the keyframe layer
// beside the odometry. Walls say where the robot is across a corridor; the door jambs, the
// corridor's ends and what shows through the doors say where it is along it. Each edge's
// information is that of its points' distances to the target's surfaces (each along its
// surface's normal), so it constrains only the directions the geometry observes: in a bare
// corridor the edge says nothing along it and the odometry decides there.
//
// A registration is kept only when it converged, most of its points found a voxel, and it
// moved the odometry's guess by less than a bound (a failed match never enters the graph).
#pragma once

#include <deque>
#include <vector>

#include "agent/slam/graph_types.hpp"
#include "agent/slam/slam_config.hpp"
#include "common/registration/vgicp.hpp"

namespace sgraphs::slam {

class KeyframeMatcher {
 public:
  explicit KeyframeMatcher(const KeyframeMatchingConfig& config);

  // Registers `keyframe` onto up to config.keyframes earlier keyframes of `keyframes` (the
  // ones before it, most recent first) and returns the edges kept. The clouds of the
  // keyframes it has registered before are cached; after a restore they are rebuilt from
  // the keyframes' own clouds.
  std::vector<RegistrationEdge> match(const Keyframe& keyframe,
                                      const std::vector<Keyframe>& keyframes);

  // Information of a registration at T_target_source: sum of J^T J over the source points
  // that fall in a planar target voxel, J the derivative of the point's distance to the
  // voxel's plane along its normal, in the tangent of T_target_source (right perturbation,
  // (rho, phi)). In-plane offsets count for nothing.
  static Matrix6 surfaceInformation(const GaussianVoxelMap& target, const PointCloud& source,
                                    const Isometry3& T_target_source);

  // Square-root information of the edge's residual (the odometry factor's: translation in
  // the frame of `from`, then rotation) from H in the tangent of T_from_to: scaled by the
  // point noise, roll and pitch dropped (the registration solves yaw only).
  static Matrix6 sqrtInformation(const Matrix6& H, const Isometry3& T_from_to,
                                 const KeyframeMatchingConfig& config);

 private:
  struct Prepared {
    int keyframe = -1;
    PreparedCloud cloud;
    std::vector<GaussianVoxelMap> maps;  // coarse to fine
  };
  const Prepared& prepared(const Keyframe& keyframe);

  KeyframeMatchingConfig config_;
  RegistrationSettings settings_;
  std::deque<Prepared> cache_;  // the most recent keyframes, oldest first
};

}  // namespace sgraphs::slam
