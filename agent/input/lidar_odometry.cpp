#include "agent/input/lidar_odometry.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "agent/input/deskew.hpp"
#include "common/registration/covariance.hpp"
#include "common/registration/voxel_grid.hpp"

namespace sgraphs::input {
namespace {

RegistrationSettings registrationSettings(const LidarOdometrySettings& s) {
  RegistrationSettings r;  // what alignVGICP reads; the scan is prepared by prepareScan()
  r.voxel_resolution_m = s.voxel_resolution_m;
  r.coarse_voxel_resolution_m = 0.0;  // one stage: the prediction is close
  r.max_iterations = s.max_iterations;
  r.gravity_aligned = s.gravity_aligned;
  r.num_threads = s.num_threads;
  return r;
}

}  // namespace

PreparedCloud prepareScan(const PointCloud& points_sensor, const LidarOdometrySettings& settings) {
  const double min_sq = settings.min_range_m * settings.min_range_m;
  const double max_sq = settings.max_range_m * settings.max_range_m;
  PointCloud cropped;
  cropped.reserve(points_sensor.size());
  for (const Vector3& p : points_sensor) {
    const double sq = p.squaredNorm();
    if (sq >= min_sq && sq <= max_sq) cropped.push_back(p);  // also drops non-finite points
  }
  PreparedCloud prepared;
  prepared.points = voxelDownsampleHashed(cropped, settings.downsampling_resolution_m);
  prepared.covariances =
      estimateCovariances(prepared.points, settings.num_neighbors, settings.num_threads);
  return prepared;
}

LidarOdometry::LidarOdometry(const LidarOdometrySettings& settings)
    : settings_(settings),
      registration_(registrationSettings(settings)),
      local_map_(settings.voxel_resolution_m) {}

Isometry3 LidarOdometry::predictMotion(double dt_s) const {
  if (!(last_dt_s_ > 0.0) || !(dt_s > 0.0)) return Isometry3::Identity();
  return interpolateSE3(last_motion_, dt_s / last_dt_s_);
}

bool LidarOdometry::isKeyframe(const Isometry3& T_odom_sensor) const {
  if (keyframes_.empty()) return true;
  const Isometry3 T_last_current = keyframes_.back().T_odom_sensor.inverse() * T_odom_sensor;
  return translationNorm(T_last_current) > settings_.keyframe_distance_m ||
         rotationAngle(T_last_current.linear()) > settings_.keyframe_angle_deg * M_PI / 180.0;
}

void LidarOdometry::addKeyframe(const Isometry3& T_odom_sensor, PreparedCloud cloud) {
  keyframes_.push_back({T_odom_sensor, std::move(cloud)});
  while (static_cast<int>(keyframes_.size()) > std::max(settings_.map_keyframes, 1)) {
    keyframes_.pop_front();
  }
  // Voxels cannot be removed from a GaussianVoxelMap: the map is rebuilt from the keyframes,
  // once per keyframe, so its cost is spread over the scans between keyframes.
  local_map_ = GaussianVoxelMap(settings_.voxel_resolution_m);
  for (const Keyframe& k : keyframes_) {
    local_map_.insert(k.cloud.points, k.cloud.covariances, k.T_odom_sensor);
  }
  coarse_map_built_ = false;
}

const GaussianVoxelMap& LidarOdometry::coarseMap() {
  if (!coarse_map_built_) {
    coarse_map_ = GaussianVoxelMap(settings_.coarse_voxel_resolution_m);
    for (const Keyframe& k : keyframes_) {
      coarse_map_.insert(k.cloud.points, k.cloud.covariances, k.T_odom_sensor);
    }
    coarse_map_built_ = true;
  }
  return coarse_map_;
}

RegistrationResult LidarOdometry::registerToMap(const PreparedCloud& cloud,
                                                const Isometry3& T_guess) {
  RegistrationResult result =
      alignVGICP(local_map_, cloud.points, cloud.covariances, T_guess, registration_);
  if (result.inlier_ratio >= settings_.retry_inlier_ratio ||
      !(settings_.coarse_voxel_resolution_m > settings_.voxel_resolution_m)) {
    return result;
  }
  const RegistrationResult coarse =
      alignVGICP(coarseMap(), cloud.points, cloud.covariances, T_guess, registration_);
  RegistrationResult retry = alignVGICP(local_map_, cloud.points, cloud.covariances,
                                        coarse.T_target_source, registration_);
  retry.iterations += coarse.iterations + result.iterations;
  return retry.inlier_ratio > result.inlier_ratio ? retry : result;
}

LidarOdometryResult LidarOdometry::registerScan(PointCloud& points_sensor,
                                                const std::vector<float>& time_s,
                                                double stamp_s) {
  LidarOdometryResult result;
  const double dt_s = scans_ > 0 ? stamp_s - last_stamp_s_ : 0.0;
  const Isometry3 motion = predictMotion(dt_s);  // eq. 1: constant velocity
  deskewInPlace(points_sensor, time_s, motion, dt_s);  // 2
  PreparedCloud cloud = prepareScan(points_sensor, settings_);  // 3
  result.num_points = cloud.points.size();

  const Isometry3 T_previous = T_odom_sensor_;
  result.T_odom_sensor_predicted = orthonormalised(T_previous * motion);
  Isometry3 T_odom_sensor = result.T_odom_sensor_predicted;
  if (!local_map_.empty()) {  // 4: scan to local map
    result.registration = registerToMap(cloud, result.T_odom_sensor_predicted);
    result.registered = result.registration.inlier_ratio >= settings_.min_inlier_ratio;
    if (result.registered) T_odom_sensor = orthonormalised(result.registration.T_target_source);
  }

  if (scans_ > 0) {
    last_motion_ = T_previous.inverse() * T_odom_sensor;
    last_dt_s_ = dt_s;
  }
  T_odom_sensor_ = T_odom_sensor;
  last_stamp_s_ = stamp_s;
  ++scans_;
  result.T_odom_sensor = T_odom_sensor;

  result.keyframe = isKeyframe(T_odom_sensor);  // 5: grow the local map
  if (result.keyframe && !cloud.points.empty()) addKeyframe(T_odom_sensor, std::move(cloud));
  return result;
}

}  // namespace sgraphs::input
