#include "agent/slam/plane_mapper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sgraphs::slam {
namespace {

Vector3 alongWall(const Plane& plane) {
  const Vector3 u = Vector3::UnitZ().cross(plane.n);
  return u.norm() > 1e-9 ? u.normalized() : Vector3::UnitX();
}

// Rebuilds the end points of merged intervals on the plane at the given height.
std::vector<Segment> segmentsFromIntervals(const Plane& plane,
                                           const std::vector<std::pair<double, double>>& spans,
                                           double height) {
  const Vector3 u = alongWall(plane);
  const Vector3 v = plane.n.cross(u);
  const Vector3 foot = -plane.d * plane.n + height * v;
  std::vector<Segment> out;
  for (const auto& [s0, s1] : spans) out.push_back({foot + s0 * u, foot + s1 * u});
  return out;
}

double meanHeight(const Plane& plane, const std::vector<Segment>& segments) {
  const Vector3 v = plane.n.cross(alongWall(plane));
  double h = 0.0;
  for (const Segment& s : segments) h += 0.5 * v.dot(s.a + s.b);
  return segments.empty() ? 0.0 : h / static_cast<double>(segments.size());
}

}  // namespace

std::vector<std::pair<double, double>> wallIntervals(const Plane& plane,
                                                     const std::vector<Segment>& segments) {
  const Vector3 u = alongWall(plane);
  std::vector<std::pair<double, double>> spans;
  for (const Segment& s : segments) {
    const double a = u.dot(s.a), b = u.dot(s.b);
    spans.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(spans.begin(), spans.end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& span : spans) {
    if (!merged.empty() && span.first <= merged.back().second)
      merged.back().second = std::max(merged.back().second, span.second);
    else
      merged.push_back(span);
  }
  return merged;
}

double wallOverlap(const Plane& plane, const std::vector<Segment>& a,
                   const std::vector<Segment>& b, double margin_m) {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& [a0, a1] : wallIntervals(plane, a))
    for (const auto& [b0, b1] : wallIntervals(plane, b))
      best = std::max(best, std::min(a1, b1) - std::max(a0, b0) + margin_m);
  return best;
}

void refreshExtents(std::vector<PlaneLandmark>& planes,
                    const std::vector<PlaneObservation>& observations,
                    const std::vector<Isometry3>& T_map_keyframe) {
  std::vector<std::vector<Segment>> segments(planes.size());
  std::vector<char> seen(planes.size(), 0);
  std::vector<Vector3> lo(planes.size()), hi(planes.size());
  for (const PlaneObservation& o : observations) {
    if (o.plane < 0 || o.plane >= static_cast<int>(planes.size()) ||
        o.keyframe >= static_cast<int>(T_map_keyframe.size()))
      continue;
    const Isometry3& T = T_map_keyframe[o.keyframe];
    for (const Segment& s : o.segments_keyframe) segments[o.plane].push_back({T * s.a, T * s.b});
    const Vector3 a = T * o.min_keyframe, b = T * o.max_keyframe;
    const Vector3 box_lo = a.cwiseMin(b), box_hi = a.cwiseMax(b);
    lo[o.plane] = seen[o.plane] ? Vector3(lo[o.plane].cwiseMin(box_lo)) : box_lo;
    hi[o.plane] = seen[o.plane] ? Vector3(hi[o.plane].cwiseMax(box_hi)) : box_hi;
    seen[o.plane] = 1;
  }
  for (PlaneLandmark& p : planes) {
    if (!p.active() || !seen[p.id]) continue;
    if (p.kind == PlaneKind::kVertical) {
      if (segments[p.id].empty()) continue;
      p.segments_map = segmentsFromIntervals(p.plane_map, wallIntervals(p.plane_map, segments[p.id]),
                                             meanHeight(p.plane_map, segments[p.id]));
    } else {
      p.min_map = lo[p.id];
      p.max_map = hi[p.id];
    }
  }
}

PlaneLandmark detectionToMap(const PlaneDetection& detection, const Isometry3& T_map_keyframe) {
  PlaneLandmark out;
  out.kind = detection.kind;
  out.plane_map = transformPlane(T_map_keyframe, detection.plane_keyframe);
  for (const Segment& s : detection.segments_keyframe)
    out.segments_map.push_back({T_map_keyframe * s.a, T_map_keyframe * s.b});
  if (detection.kind == PlaneKind::kHorizontal) {
    // Bounding box of the box corners (the keyframe is gravity-aligned up to a small tilt).
    const Vector3 a = T_map_keyframe * detection.min_keyframe;
    const Vector3 b = T_map_keyframe * detection.max_keyframe;
    out.min_map = a.cwiseMin(b);
    out.max_map = a.cwiseMax(b);
  }
  out.observations = 1;
  return out;
}

double PlaneMapper::gate(const PlaneLandmark& landmark, const PlaneLandmark& candidate,
                         const Vector3& centroid_map) const {
  if (landmark.kind != candidate.kind) return -1.0;
  const double cosine = std::clamp(landmark.plane_map.n.dot(candidate.plane_map.n), -1.0, 1.0);
  const double angle = std::acos(cosine);
  const double offset = landmark.plane_map.signedDistance(centroid_map);
  const double sa = config_.sigma_angle_deg * M_PI / 180.0;
  const double e2 = std::pow(angle / sa, 2) + std::pow(offset / config_.sigma_distance_m, 2);
  if (e2 > config_.max_mahalanobis * config_.max_mahalanobis) return -1.0;
  // Floor and ceiling are single infinite planes; walls must also share part of their extent.
  if (landmark.kind == PlaneKind::kVertical &&
      wallOverlap(landmark.plane_map, landmark.segments_map, candidate.segments_map,
                  config_.overlap_margin_m) < config_.min_overlap_m)
    return -1.0;
  return e2;
}

std::vector<int> PlaneMapper::integrate(const std::vector<PlaneDetection>& detections,
                                        const Isometry3& T_map_keyframe,
                                        std::vector<PlaneLandmark>& planes) const {
  std::vector<int> ids(detections.size(), -1);
  std::vector<char> taken(planes.size(), 0);
  for (size_t k = 0; k < detections.size(); ++k) {
    PlaneLandmark candidate = detectionToMap(detections[k], T_map_keyframe);
    const Vector3 centroid_map = T_map_keyframe * detections[k].centroid_keyframe;
    int best = -1;
    double best_e2 = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < taken.size(); ++i) {
      if (taken[i] || !planes[i].active()) continue;
      const double e2 = gate(planes[i], candidate, centroid_map);
      if (e2 >= 0.0 && e2 < best_e2) {
        best_e2 = e2;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) {
      candidate.id = static_cast<int>(planes.size());
      planes.push_back(std::move(candidate));
      ids[k] = planes.back().id;
      continue;  // new planes are not offered to the remaining detections of this keyframe
    }
    PlaneLandmark& landmark = planes[best];
    taken[best] = 1;
    ++landmark.observations;
    ++landmark.revision;
    if (landmark.kind == PlaneKind::kVertical) {
      std::vector<Segment> all = landmark.segments_map;
      all.insert(all.end(), candidate.segments_map.begin(), candidate.segments_map.end());
      landmark.segments_map = segmentsFromIntervals(
          landmark.plane_map, wallIntervals(landmark.plane_map, all),
          meanHeight(landmark.plane_map, landmark.segments_map));
    } else {
      landmark.min_map = landmark.min_map.cwiseMin(candidate.min_map);
      landmark.max_map = landmark.max_map.cwiseMax(candidate.max_map);
    }
    ids[k] = best;
  }
  return ids;
}

int PlaneMapper::mergeDuplicates(std::vector<PlaneLandmark>& planes,
                                 std::vector<PlaneObservation>& observations) const {
  int merged = 0;
  for (size_t j = 0; j < planes.size(); ++j) {
    PlaneLandmark& b = planes[j];
    if (!b.active()) continue;
    Vector3 centroid = 0.5 * (b.min_map + b.max_map);
    if (b.kind == PlaneKind::kVertical) {
      centroid.setZero();
      for (const Segment& s : b.segments_map) centroid += 0.5 * (s.a + s.b);
      centroid /= static_cast<double>(std::max<size_t>(1, b.segments_map.size()));
    }
    for (size_t i = 0; i < j; ++i) {
      PlaneLandmark& a = planes[i];
      if (!a.active() || gate(a, b, centroid) < 0.0) continue;
      std::vector<Segment> all = a.segments_map;
      all.insert(all.end(), b.segments_map.begin(), b.segments_map.end());
      if (a.kind == PlaneKind::kVertical)
        a.segments_map = segmentsFromIntervals(a.plane_map, wallIntervals(a.plane_map, all),
                                               meanHeight(a.plane_map, a.segments_map));
      a.min_map = a.min_map.cwiseMin(b.min_map);
      a.max_map = a.max_map.cwiseMax(b.max_map);
      a.observations += b.observations;
      ++a.revision;
      b.merged_into = a.id;
      for (PlaneObservation& o : observations)
        if (o.plane == b.id) o.plane = a.id;
      ++merged;
      break;
    }
  }
  return merged;
}

}  // namespace sgraphs::slam
