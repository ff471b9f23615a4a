// Absolute trajectory error as evo's APE computes it: associate poses by timestamp, align the
// estimate to the ground truth with Umeyama's SE(3) fit (rotation + translation, no scale),
// RMSE of the translation differences.
#pragma once

#include <vector>

#include "sim/ground_truth.hpp"

namespace sgraphs::eval {

struct AteResult {
  bool ok = false;                  // at least 3 associated poses
  int associated = 0;
  double rmse_m = 0.0;
  double max_m = 0.0;
  Isometry3 T_gt_estimate = Isometry3::Identity();  // the alignment applied
};

// Least-squares rigid transform T with dst ~ T * src (Umeyama 1991, scale fixed to 1).
Isometry3 umeyamaRigid(const std::vector<Vector3>& src, const std::vector<Vector3>& dst);

// Nearest ground-truth stamp within max_dt_s for every estimated pose.
AteResult absoluteTrajectoryError(const std::vector<sim::TumPose>& estimate,
                                  const std::vector<sim::TumPose>& ground_truth,
                                  double max_dt_s = 0.02);

}  // namespace sgraphs::eval
