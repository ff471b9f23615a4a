#include "broker/room_match.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace sgraphs::broker {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

GaussianVoxelMap voxelMap(const PreparedCloud& cloud, double resolution_m) {
  GaussianVoxelMap map(resolution_m);
  map.insert(cloud.points, cloud.covariances);
  return map;
}

}  // namespace

PreparedCloud prepareRoomSource(const PointCloud& points_room,
                                const RoomRegistrationConfig& config) {
  return prepareCloud(points_room, config.fine);
}

RoomTarget prepareRoomTarget(const PointCloud& points_room, const RoomRegistrationConfig& config) {
  const PreparedCloud cloud = prepareCloud(points_room, config.fine);
  RoomTarget target{voxelMap(cloud, config.coarse.voxel_resolution_m),
                    voxelMap(cloud, config.fine.voxel_resolution_m), cloud.points.size()};
  return target;
}

std::vector<double> yawHypotheses(double descriptor_yaw_rad, RoomKind kind,
                                  const Eigen::Vector2d& size_self_m, const BrokerConfig& config) {
  std::vector<double> yaws{wrapAngle(descriptor_yaw_rad), wrapAngle(descriptor_yaw_rad + M_PI)};
  const bool square = std::abs(size_self_m.x() - size_self_m.y()) < config.square_tolerance_m;
  if (kind == RoomKind::kFourWall && square) {
    yaws.push_back(wrapAngle(descriptor_yaw_rad + M_PI / 2));
    yaws.push_back(wrapAngle(descriptor_yaw_rad - M_PI / 2));
  }
  return yaws;
}

double reverseInlierRatio(const PreparedCloud& peer_room, const PointCloud& points_selfroom,
                          const Isometry3& T_selfroom_peerroom,
                          const RoomRegistrationConfig& config) {
  const GaussianVoxelMap target = voxelMap(peer_room, config.fine.voxel_resolution_m);
  const PreparedCloud source = prepareCloud(points_selfroom, config.fine);
  const RegistrationResult r = alignVGICP(target, source.points, source.covariances,
                                          T_selfroom_peerroom.inverse(), config.fine);
  if (r.num_inliers == 0 || !r.T_target_source.matrix().allFinite()) return 0.0;
  return r.inlier_ratio;
}

RoomRegistration registerRooms(const RoomTarget& target, const PreparedCloud& source,
                               double yaw_guess_rad, const BrokerConfig& config) {
  RoomRegistration out;
  out.yaw_guess_rad = yaw_guess_rad;
  // Both room frames sit at their room's centre at floor height, axes along their maps: the
  // guess is a pure yaw about the common origin.
  const Isometry3 guess = makePose(0.0, 0.0, 0.0, yaw_guess_rad);
  const RegistrationResult coarse = alignVGICP(target.coarse, source.points, source.covariances,
                                               guess, config.registration.coarse);
  out.result = alignVGICP(target.fine, source.points, source.covariances, coarse.T_target_source,
                          config.registration.fine);
  const RegistrationResult& r = out.result;

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(r.H.topLeftCorner<3, 3>());
  const double max_eig = eig.eigenvalues().maxCoeff();
  out.translation_eigen_ratio = max_eig > 0.0 ? eig.eigenvalues().minCoeff() / max_eig : 0.0;
  const Vector3 z_peer_in_self = r.T_target_source.linear() * Vector3::UnitZ();
  out.tilt_deg = std::acos(std::clamp(z_peer_in_self.z(), -1.0, 1.0)) / kDegToRad;

  if (r.num_inliers == 0 || !r.T_target_source.matrix().allFinite()) {
    out.reason = "vgicp_failed";
  } else if (!(r.fitness <= config.max_fitness)) {
    out.reason = "vgicp_fitness";
  } else if (r.inlier_ratio < config.min_inlier_ratio) {
    out.reason = "inlier_ratio";
  } else if (r.T_target_source.translation().norm() > config.max_centre_offset_m) {
    out.reason = "centre_offset";
  } else if (out.tilt_deg > config.max_tilt_deg) {
    out.reason = "tilt";
  } else if (out.translation_eigen_ratio < config.min_translation_eigen_ratio) {
    out.reason = "degenerate";
  }
  out.passed = out.reason.empty();
  return out;
}

PairValidation validateRoomPair(const OwnRoom& own, const RoomTarget& target,
                                const PeerRoomDescriptor& peer, const PreparedCloud& peer_source,
                                const ScanContextMatch& match, const BrokerConfig& config) {
  PairValidation out;
  const RoomPair pair{own.room_id, peer.room_id};
  const double agree_m = config.consistency.translation_m;
  const double agree_rad = config.consistency.rotation_rad;
  std::vector<RoomRegistration> passed;
  for (const double yaw : yawHypotheses(match.yaw_rad, own.kind, own.size_m, config)) {
    RoomRegistration reg = registerRooms(target, peer_source, yaw, config);
    ++out.registrations;
    auto values = std::vector<std::pair<std::string, double>>{
        {"descriptor_distance", match.distance},
        {"yaw_guess_deg", yaw / kDegToRad},
        {"fitness", reg.result.fitness},
        {"inlier_ratio", reg.result.inlier_ratio},
        {"translation_eigen_ratio", reg.translation_eigen_ratio}};
    // Four-wall rooms only: two robots see different stretches of one long corridor, and
    // corridor matches refine but never decide.
    if (reg.passed && own.kind == RoomKind::kFourWall &&
        reg.result.inlier_ratio < config.min_containment_ratio) {
      // Neither room keyframe is (nearly) contained in the other: two look-alike rooms.
      const double reverse = reverseInlierRatio(peer_source, own.points_room,
                                                reg.result.T_target_source, config.registration);
      if (reverse < config.min_containment_ratio) {
        reg.passed = false;
        reg.reason = "containment";
        values.push_back({"reverse_inlier_ratio", reverse});
      }
    }
    if (!reg.passed) {
      out.rejected.push_back({peer.agent, pair.self_room, pair.peer_room, reg.reason, values});
      continue;
    }
    // Two guesses that converged to the same transform are one hypothesis.
    const auto same = std::find_if(passed.begin(), passed.end(), [&](const RoomRegistration& p) {
      return transformsAgree(p.result.T_target_source, reg.result.T_target_source, agree_m, agree_rad);
    });
    if (same == passed.end()) {
      passed.push_back(std::move(reg));
    } else if (reg.result.inlier_ratio > same->result.inlier_ratio) {
      *same = std::move(reg);
    }
  }
  std::sort(passed.begin(), passed.end(), [](const RoomRegistration& a, const RoomRegistration& b) {
    return a.result.inlier_ratio > b.result.inlier_ratio;
  });
  // A clear winner among the yaws of one pair stands alone; otherwise all stay, and compete
  // in the consistency stage (where they refuse each other).
  const auto clearWinner = [&] {
    const double best = passed[0].result.inlier_ratio, second = passed[1].result.inlier_ratio;
    return best - second >= config.yaw_clear_winner_gap &&
           1.0 - second >= config.yaw_clear_winner_outlier_factor * (1.0 - best);
  };
  if (passed.size() > 1 && clearWinner()) {
    for (std::size_t i = 1; i < passed.size(); ++i) {
      out.rejected.push_back({peer.agent, pair.self_room, pair.peer_room, "yaw_runner_up",
                              {{"inlier_ratio", passed[i].result.inlier_ratio},
                               {"winner_inlier_ratio", passed[0].result.inlier_ratio}}});
    }
    passed.resize(1);
  }
  for (const RoomRegistration& reg : passed) {
    MatchHypothesis h;
    h.rooms = pair;
    h.yaw_guess_rad = reg.yaw_guess_rad;
    h.T_self_peer = own.T_map_room * reg.result.T_target_source * peer.T_map_room.inverse();
    h.information = informationOfAlignment(reg.result.H, peer.T_map_room);
    h.descriptor_distance = match.distance;
    h.fitness = reg.result.fitness;
    h.inlier_ratio = reg.result.inlier_ratio;
    h.four_wall = own.kind == RoomKind::kFourWall;
    out.hypotheses.push_back(h);
  }
  return out;
}

}  // namespace sgraphs::broker
