// Room-2-planes factor: a two-wall room (corridor) vertex and its two opposing walls.
//
// As for four-wall rooms (room_four_planes_factor.hpp), the walls face into the corridor and
// the room centre c lies on their mid-plane; only the offset across the corridor is
// observable, so the residual is one-dimensional (metres):
//   r = (1 / sigma) (s_1(c) - s_2(c)) / 2,   s_i(c) = n_i . (x, y, 0) + d_i.
// The position along the corridor is set by the front end from the walls' extents.
#pragma once

#include <ceres/autodiff_cost_function.h>

#include "agent/slam/factors/room_four_planes_factor.hpp"

namespace sgraphs::slam {

class RoomTwoPlanesFactor {
 public:
  explicit RoomTwoPlanesFactor(double sigma_m) : inv_sigma_(1.0 / sigma_m) {}

  template <typename T>
  bool operator()(const T* centre, const T* p1, const T* p2, T* residual) const {
    residual[0] = T(0.5 * inv_sigma_) *
                  (horizontalSignedDistance(p1, centre) - horizontalSignedDistance(p2, centre));
    return true;
  }

  static ceres::CostFunction* Create(double sigma_m) {
    return new ceres::AutoDiffCostFunction<RoomTwoPlanesFactor, 1, 3, 4, 4>(
        new RoomTwoPlanesFactor(sigma_m));
  }

 private:
  double inv_sigma_;
};

}  // namespace sgraphs::slam
