#include "agent/slam/plane_extractor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Eigenvalues>

#include "common/registration/voxel_grid.hpp"

namespace sgraphs::slam {
namespace {

struct Fit {
  Plane plane;
  Vector3 centroid = Vector3::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();  // covariance of the inliers
};

// Total least squares plane through the given points (normal = smallest eigenvector).
Fit fitPlane(const PointCloud& points, const std::vector<int>& indices) {
  Fit fit;
  for (int i : indices) fit.centroid += points[i];
  fit.centroid /= static_cast<double>(indices.size());
  for (int i : indices) {
    const Vector3 q = points[i] - fit.centroid;
    fit.scatter += q * q.transpose();
  }
  fit.scatter /= static_cast<double>(indices.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(fit.scatter);
  fit.plane.n = eig.eigenvectors().col(0);
  fit.plane.d = -fit.plane.n.dot(fit.centroid);
  return fit;
}

std::vector<int> inliersOf(const PointCloud& points, const std::vector<int>& candidates,
                           const Plane& plane, double distance_m) {
  std::vector<int> inliers;
  for (int i : candidates)
    if (std::abs(plane.signedDistance(points[i])) < distance_m) inliers.push_back(i);
  return inliers;
}

// Vertical planes: split the inliers along the wall direction where they leave a gap, so that
// one infinite plane over separate walls yields separate segments.
std::vector<Segment> splitIntoSegments(const PointCloud& points, const std::vector<int>& inliers,
                                       const Plane& plane, const PlaneExtractorConfig& config,
                                       std::vector<int>& kept) {
  const Vector3 u = Vector3::UnitZ().cross(plane.n).normalized();  // along the wall
  const Vector3 v = plane.n.cross(u);                              // up the wall
  std::vector<std::pair<double, int>> along;
  along.reserve(inliers.size());
  for (int i : inliers) along.emplace_back(u.dot(points[i]), i);
  std::sort(along.begin(), along.end());
  std::vector<Segment> segments;
  const Vector3 foot = -plane.d * plane.n;
  size_t start = 0;
  for (size_t k = 1; k <= along.size(); ++k) {
    if (k < along.size() && along[k].first - along[k - 1].first <= config.cluster_gap_m) continue;
    if (static_cast<int>(k - start) >= config.min_segment_points) {
      double height = 0.0;
      for (size_t m = start; m < k; ++m) {
        height += v.dot(points[along[m].second]);
        kept.push_back(along[m].second);
      }
      height /= static_cast<double>(k - start);
      segments.push_back({foot + along[start].first * u + height * v,
                          foot + along[k - 1].first * u + height * v});
    }
    start = k;
  }
  return segments;
}

// Covariance of the minimal plane error (two normal angles, offset) from the fit residual.
Eigen::Matrix3d fitCovariance(const Fit& fit, const PointCloud& points,
                              const std::vector<int>& inliers) {
  double sq = 0.0;
  for (int i : inliers) sq += std::pow(fit.plane.signedDistance(points[i]), 2);
  const double n = static_cast<double>(inliers.size());
  const double sigma2 = std::max(sq / n, 1e-6);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(fit.scatter);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(0, 0) = sigma2 / (n * std::max(eig.eigenvalues()(2), 1e-4));
  cov(1, 1) = sigma2 / (n * std::max(eig.eigenvalues()(1), 1e-4));
  cov(2, 2) = sigma2 / n;
  return cov;
}

}  // namespace

PointCloud preprocessScan(const PointCloud& points_sensor, const PlaneExtractorConfig& config) {
  PointCloud cropped;
  cropped.reserve(points_sensor.size());
  const double min2 = config.min_range_m * config.min_range_m;
  const double max2 = config.max_range_m * config.max_range_m;
  for (const Vector3& p : points_sensor) {
    const double r2 = p.squaredNorm();
    if (std::isfinite(r2) && r2 >= min2 && r2 <= max2) cropped.push_back(p);
  }
  return voxelDownsample(cropped, config.voxel_m);
}

std::vector<PlaneDetection> extractPlanes(const PointCloud& points,
                                          const PlaneExtractorConfig& config) {
  std::vector<PlaneDetection> detections;
  std::vector<int> remaining(points.size());
  std::iota(remaining.begin(), remaining.end(), 0);
  std::mt19937 rng(config.random_seed);
  const double sin_tol = std::sin(config.axis_tolerance_deg * M_PI / 180.0);
  const double cos_tol = std::cos(config.axis_tolerance_deg * M_PI / 180.0);
  constexpr size_t kScoreSamples = 1500;  // hypotheses are scored on a subsample (speed)

  for (int attempt = 0; attempt < 2 * config.max_planes &&
                        static_cast<int>(detections.size()) < config.max_planes &&
                        static_cast<int>(remaining.size()) >= config.min_remaining_points;
       ++attempt) {
    std::vector<int> score_set = remaining;
    if (score_set.size() > kScoreSamples) {
      std::shuffle(score_set.begin(), score_set.end(), rng);
      score_set.resize(kScoreSamples);
    }
    std::uniform_int_distribution<size_t> pick(0, remaining.size() - 1);
    Plane best;
    size_t best_score = 0;
    for (int it = 0; it < config.ransac_iterations; ++it) {
      const Vector3& a = points[remaining[pick(rng)]];
      const Vector3& b = points[remaining[pick(rng)]];
      const Vector3& c = points[remaining[pick(rng)]];
      Vector3 n = (b - a).cross(c - a);
      if (n.norm() < 1e-6) continue;
      n.normalize();
      // Only wall- or floor-like hypotheses: clutter at odd angles never wins.
      if (std::abs(n.z()) > sin_tol && std::abs(n.z()) < cos_tol) continue;
      const Plane hypothesis{n, -n.dot(a)};
      size_t score = 0;
      for (int i : score_set)
        if (std::abs(hypothesis.signedDistance(points[i])) < config.ransac_distance_m) ++score;
      if (score > best_score) {
        best_score = score;
        best = hypothesis;
      }
    }
    if (best_score < 3) break;

    std::vector<int> inliers = inliersOf(points, remaining, best, config.ransac_distance_m);
    if (static_cast<int>(inliers.size()) < config.min_inliers_vertical) break;
    Fit fit = fitPlane(points, inliers);
    inliers = inliersOf(points, remaining, fit.plane, config.ransac_distance_m);
    if (inliers.size() < 3) break;
    fit = fitPlane(points, inliers);
    if (fit.plane.d < 0.0) {  // face the sensor
      fit.plane.n = -fit.plane.n;
      fit.plane.d = -fit.plane.d;
    }
    const double nz = std::abs(fit.plane.n.z());
    std::vector<PlaneDetection> found;
    if (nz < sin_tol) {
      // One infinite plane may cover separate walls: segments split at small gaps (doorways);
      // groups of segments further apart than split_gap_m become separate detections.
      std::vector<int> kept;
      const std::vector<Segment> segments = splitIntoSegments(points, inliers, fit.plane, config, kept);
      const Vector3 u = Vector3::UnitZ().cross(fit.plane.n).normalized();
      size_t begin = 0;
      for (size_t k = 1; k <= segments.size(); ++k) {
        if (k < segments.size() && u.dot(segments[k].a - segments[k - 1].b) <= config.split_gap_m)
          continue;
        PlaneDetection det;
        det.kind = PlaneKind::kVertical;
        det.segments_keyframe.assign(segments.begin() + begin, segments.begin() + k);
        const double lo = u.dot(segments[begin].a) - 1e-6, hi = u.dot(segments[k - 1].b) + 1e-6;
        std::vector<int> group;
        for (int i : kept) {
          const double s = u.dot(points[i]);
          if (s >= lo && s <= hi) group.push_back(i);
        }
        double length = 0.0;
        for (const Segment& s : det.segments_keyframe) length += (s.b - s.a).norm();
        begin = k;
        if (length < config.min_wall_length_m ||
            static_cast<int>(group.size()) < config.min_inliers_vertical)
          continue;
        const Fit group_fit = fitPlane(points, group);
        det.plane_keyframe = group_fit.plane;
        if (det.plane_keyframe.d < 0.0) {
          det.plane_keyframe.n = -det.plane_keyframe.n;
          det.plane_keyframe.d = -det.plane_keyframe.d;
        }
        det.centroid_keyframe = group_fit.centroid;
        det.inliers = static_cast<int>(group.size());
        det.covariance = fitCovariance(group_fit, points, group);
        found.push_back(std::move(det));
      }
    } else if (nz > cos_tol && static_cast<int>(inliers.size()) >= config.min_inliers_horizontal) {
      PlaneDetection det;
      det.kind = PlaneKind::kHorizontal;
      det.plane_keyframe = fit.plane;
      det.centroid_keyframe = fit.centroid;
      det.min_keyframe = det.max_keyframe = points[inliers.front()];
      for (int i : inliers) {
        det.min_keyframe = det.min_keyframe.cwiseMin(points[i]);
        det.max_keyframe = det.max_keyframe.cwiseMax(points[i]);
      }
      det.inliers = static_cast<int>(inliers.size());
      det.covariance = fitCovariance(fit, points, inliers);
      found.push_back(std::move(det));
    }

    // Points of this fit leave the pool whether or not they became a detection.
    std::vector<char> used(points.size(), 0);
    for (int i : inliers) used[i] = 1;
    remaining.erase(std::remove_if(remaining.begin(), remaining.end(),
                                   [&](int i) { return used[i] != 0; }),
                    remaining.end());
    for (PlaneDetection& det : found) detections.push_back(std::move(det));
  }
  return detections;
}

}  // namespace sgraphs::slam
