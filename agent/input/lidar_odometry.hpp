// LiDAR-only odometry: each scan registered to a local map of the last keyframes' points, in
// the spirit of KISS-ICP's RegisterFrame, with VGICP (common/registration/vgicp.hpp) as the
// registration. Per scan k with stamp t_k:
//
//   1. predict by constant velocity:  Delta_k = exp((dt_k / dt_{k-1}) log(Delta_{k-1})),
//      T_pred = T_{k-1} Delta_k, with Delta_{k-1} = T_{k-2}^-1 T_{k-1} the last motion;
//   2. deskew the sweep with the predicted motion (agent/input/deskew.hpp), when it has times;
//   3. crop by range, voxel-downsample, per-point covariances;
//   4. register to the local map from T_pred: T_k = VGICP(map, scan, T_pred); when few points
//      find a map voxel (the prediction was far off: the start or end of a turn in place),
//      register again coarse to fine, a coarser voxel map first widening the basin, and keep
//      whichever result has more points in map voxels;
//   5. when T_k moved more than a keyframe distance or angle from the last keyframe, add the
//      scan to the local map (the last map_keyframes keyframes, in the odometry frame).
//
// The odometry frame is the sensor frame at the first scan (T_odom_sensor = identity there).
//
// gravity_aligned solves x, y, z and yaw only and keeps the prediction's roll and pitch, so
// they stay those of the first scan. That is right only when the sensor's roll and pitch do
// not change (a level robot on a flat floor, as in the simulator), and it then removes the
// tilt drift that a lever arm turns into height error far away. A LiDAR alone has no gravity
// reference, so it is off by default; a robot on ramps or a handheld sensor needs it off.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "agent/input/sensor_source.hpp"
#include "common/geometry.hpp"
#include "common/point_cloud.hpp"
#include "common/registration/gaussian_voxel_map.hpp"
#include "common/registration/vgicp.hpp"

namespace sgraphs::input {

struct LidarOdometrySettings {
  // Scan preprocessing.
  double min_range_m = 0.5;   // points nearer than this (the robot's own body) are dropped
  double max_range_m = 50.0;  // and farther than this (sparse, and a lever arm on rotation)
  double downsampling_resolution_m = 0.25;  // centroid voxel of each scan (m)
  int num_neighbors = 10;                  // k of the per-point covariances
  // Local map.
  double voxel_resolution_m = 0.5;   // Gaussian voxel of the local map (m)
  int map_keyframes = 20;            // scans the local map holds: the last keyframes
  double keyframe_distance_m = 1.0;  // a scan becomes a keyframe after this translation ...
  double keyframe_angle_deg = 10.0;  // ... or this rotation since the last keyframe
  // Registration.
  int max_iterations = 10;  // VGICP Levenberg-Marquardt iterations
  bool gravity_aligned = false;  // x, y, z, yaw only (see above)
  // Below this fraction of source points in a map voxel, the scan is registered again from
  // the prediction, on a map of coarse_voxel_resolution_m voxels first, then on the local map.
  double retry_inlier_ratio = 0.8;
  double coarse_voxel_resolution_m = 1.5;  // (m); <= voxel_resolution_m: no retry
  // A registration with fewer source points in a map voxel than this fraction is not trusted:
  // the prediction is kept (open space, a scan that sees nothing of the map).
  double min_inlier_ratio = 0.3;
  int num_threads = 1;  // threads of the covariances and the cost reduction
};

struct LidarOdometryResult {
  Isometry3 T_odom_sensor = Isometry3::Identity();  // the estimate at the scan's stamp
  Isometry3 T_odom_sensor_predicted = Isometry3::Identity();  // by constant velocity
  RegistrationResult registration;  // of the scan to the local map (default on the first scan)
  bool registered = false;  // false: first scan, or the registration was rejected
  bool keyframe = false;    // the scan was added to the local map
  std::size_t num_points = 0;  // points registered (after cropping and downsampling)
};

class LidarOdometry {
 public:
  explicit LidarOdometry(const LidarOdometrySettings& settings = {});

  // Registers the next scan (in time order). `points_sensor` is deskewed in place when it has
  // times (one per point, seconds after stamp_s); the caller keeps the corrected points.
  LidarOdometryResult registerScan(PointCloud& points_sensor, const std::vector<float>& time_s,
                                   double stamp_s);

  const Isometry3& pose() const { return T_odom_sensor_; }
  const GaussianVoxelMap& localMap() const { return local_map_; }
  std::size_t scans() const { return scans_; }
  const LidarOdometrySettings& settings() const { return settings_; }

 private:
  struct Keyframe {
    Isometry3 T_odom_sensor;
    PreparedCloud cloud;  // downsampled points and covariances, sensor frame
  };

  Isometry3 predictMotion(double dt_s) const;
  bool isKeyframe(const Isometry3& T_odom_sensor) const;
  void addKeyframe(const Isometry3& T_odom_sensor, PreparedCloud cloud);
  RegistrationResult registerToMap(const PreparedCloud& cloud, const Isometry3& T_guess);
  const GaussianVoxelMap& coarseMap();

  LidarOdometrySettings settings_;
  RegistrationSettings registration_;
  Isometry3 T_odom_sensor_ = Isometry3::Identity();
  Isometry3 last_motion_ = Isometry3::Identity();  // T_{k-2}^-1 T_{k-1}
  double last_dt_s_ = 0.0;                         // its duration
  double last_stamp_s_ = 0.0;
  std::size_t scans_ = 0;
  std::deque<Keyframe> keyframes_;
  GaussianVoxelMap local_map_;
  GaussianVoxelMap coarse_map_;  // the same keyframes in coarser voxels, built when first needed
  bool coarse_map_built_ = false;
};

// Range crop, voxel downsampling and covariances: what a scan goes through before registration.
PreparedCloud prepareScan(const PointCloud& points_sensor, const LidarOdometrySettings& settings);

}  // namespace sgraphs::input
