// Room-2-planes factor: a two-wall room (corridor) vertex and its two opposing walls.
//
// As for four-wall rooms (room_four_planes_factor.hpp), the walls face into the corridor and
// the room centre c lies on their mid-plane, where the signed distances s_i(c) = n_i.(x, y, 0)
// + d_i are equal. Only the offset across the corridor is observed by the walls; the position
// along the corridor's axis a (unit, horizontal) comes from the front end (the middle of the
// walls' facing span, s0 = a.c0), held by a weak prior so the problem has no null direction:
//   r = [ (s_1(c) - s_2(c)) / (2 sigma) ;  (a.(x, y, 0) - s0) / sigma_along ]   (metres / m).
#pragma once

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>

#include "agent/slam/factors/room_four_planes_factor.hpp"

namespace sgraphs::slam {

class RoomTwoPlanesFactor {
 public:
  RoomTwoPlanesFactor(double sigma_m, const Eigen::Vector3d& axis_map,
                      const Eigen::Vector3d& centre_map, double sigma_along_m)
      : inv_sigma_(1.0 / sigma_m),
        axis_(Eigen::Vector2d(axis_map.x(), axis_map.y()).normalized()),
        along_(axis_.dot(centre_map.head<2>())),
        inv_sigma_along_(1.0 / sigma_along_m) {}

  template <typename T>
  bool operator()(const T* centre, const T* p1, const T* p2, T* residual) const {
    residual[0] = T(0.5 * inv_sigma_) *
                  (horizontalSignedDistance(p1, centre) - horizontalSignedDistance(p2, centre));
    residual[1] = T(inv_sigma_along_) *
                  (T(axis_.x()) * centre[0] + T(axis_.y()) * centre[1] - T(along_));
    return true;
  }

  static ceres::CostFunction* Create(double sigma_m, const Eigen::Vector3d& axis_map,
                                     const Eigen::Vector3d& centre_map,
                                     double sigma_along_m = 10.0) {
    return new ceres::AutoDiffCostFunction<RoomTwoPlanesFactor, 2, 3, 4, 4>(
        new RoomTwoPlanesFactor(sigma_m, axis_map, centre_map, sigma_along_m));
  }

 private:
  double inv_sigma_;
  Eigen::Vector2d axis_;
  double along_;
  double inv_sigma_along_;
};

}  // namespace sgraphs::slam
