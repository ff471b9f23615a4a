#include "common/descriptor/scan_context.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.hpp"

namespace sgraphs {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
// Occupied cells whose height + offset is not positive still count as occupied.
constexpr double kMinOccupied = 1e-3;

int wrapIndex(int i, int n) { return ((i % n) + n) % n; }

}  // namespace

ScanContext::ScanContext(Eigen::MatrixXd cells, double max_radius_m)
    : cells_(std::move(cells)), max_radius_m_(max_radius_m) {
  ring_key_ = cells_.rowwise().mean();
  sector_key_ = cells_.colwise().mean().transpose();
}

double ScanContext::sectorWidthRad() const { return sectors() > 0 ? kTwoPi / sectors() : 0.0; }

ScanContext ScanContext::fromPoints(const PointCloud& points_room,
                                    const ScanContextConfig& config) {
  Eigen::MatrixXd cells = Eigen::MatrixXd::Zero(config.rings, config.sectors);
  if (config.rings <= 0 || config.sectors <= 0 || config.max_radius_m <= 0.0) {
    return ScanContext(cells, config.max_radius_m);
  }
  const double ring_width = config.max_radius_m / config.rings;
  const double sector_width = kTwoPi / config.sectors;
  for (const auto& p : points_room) {
    if (!p.allFinite() || p.z() > config.max_height_m) continue;
    const double r = std::hypot(p.x(), p.y());
    if (r >= config.max_radius_m) continue;
    double theta = std::atan2(p.y(), p.x());
    if (theta < 0.0) theta += kTwoPi;
    const int ring = std::min(static_cast<int>(r / ring_width), config.rings - 1);
    const int sector = std::min(static_cast<int>(theta / sector_width), config.sectors - 1);
    const double value = std::max(p.z() + config.height_offset_m, kMinOccupied);
    cells(ring, sector) = std::max(cells(ring, sector), value);
  }
  return ScanContext(cells, config.max_radius_m);
}

ScanContextMatch distanceAtShift(const ScanContext& a, const ScanContext& b, int shift) {
  ScanContextMatch match;
  if (a.empty() || a.rings() != b.rings() || a.sectors() != b.sectors()) return match;
  const int n = a.sectors();
  shift = wrapIndex(shift, n);
  double similarity_sum = 0.0;
  int valid = 0;
  for (int j = 0; j < n; ++j) {
    const auto col_a = a.cells().col((j + shift) % n);
    const auto col_b = b.cells().col(j);
    const double norm_a = col_a.norm();
    const double norm_b = col_b.norm();
    if (norm_a <= 0.0 || norm_b <= 0.0) continue;
    similarity_sum += col_a.dot(col_b) / (norm_a * norm_b);
    ++valid;
  }
  match.shift = shift;
  match.yaw_rad = wrapAngle(shift * a.sectorWidthRad());
  match.valid_columns = valid;
  // Zero comparable columns: the reference implementation divides by zero here; "no
  // evidence" is the farthest distance instead.
  match.distance = valid > 0 ? 1.0 - similarity_sum / valid : 1.0;
  return match;
}

int sectorKeyShift(const ScanContext& a, const ScanContext& b) {
  if (a.empty() || a.sectors() != b.sectors()) return 0;
  const int n = a.sectors();
  const Eigen::VectorXd ka = a.sectorKey();
  const Eigen::VectorXd kb = b.sectorKey();
  int best_shift = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (int shift = 0; shift < n; ++shift) {
    double cost = 0.0;
    for (int j = 0; j < n; ++j) cost += std::abs(ka((j + shift) % n) - kb(j));
    if (cost < best_cost) {
      best_cost = cost;
      best_shift = shift;
    }
  }
  return best_shift;
}

ScanContextMatch distance(const ScanContext& a, const ScanContext& b, int search_radius_sectors) {
  ScanContextMatch best;
  if (a.empty() || a.rings() != b.rings() || a.sectors() != b.sectors()) return best;
  const int n = a.sectors();
  int first = 0;
  int count = n;
  if (search_radius_sectors >= 0 && 2 * search_radius_sectors + 1 < n) {
    first = sectorKeyShift(a, b) - search_radius_sectors;
    count = 2 * search_radius_sectors + 1;
  }
  bool have = false;
  for (int k = 0; k < count; ++k) {
    const ScanContextMatch m = distanceAtShift(a, b, first + k);
    if (!have || m.distance < best.distance) {
      best = m;
      have = true;
    }
  }
  return best;
}

}  // namespace sgraphs
