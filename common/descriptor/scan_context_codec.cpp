#include "common/descriptor/scan_context_codec.hpp"

#include <algorithm>
#include <cmath>

namespace sgraphs {
namespace {

ScanContextDecode failure(const char* reason) {
  ScanContextDecode out;
  out.reason = reason;
  return out;
}

// Checks shared by both wire forms; empty reason when fine.
const char* checkHeader(int rings, int sectors, double max_radius_m, size_t num_cells,
                        const ScanContextLimits& limits) {
  if (rings != limits.rings || sectors != limits.sectors) return "descriptor_size";
  if (num_cells != static_cast<size_t>(rings) * static_cast<size_t>(sectors)) {
    return "descriptor_size";
  }
  if (!std::isfinite(max_radius_m)) return "descriptor_non_finite";
  if (max_radius_m <= 0.0) return "descriptor_range";
  return "";
}

}  // namespace

CompactScanContext encodeScanContext(const ScanContext& descriptor) {
  CompactScanContext compact;
  compact.rings = static_cast<uint16_t>(descriptor.rings());
  compact.sectors = static_cast<uint16_t>(descriptor.sectors());
  compact.max_radius_m = static_cast<float>(descriptor.maxRadius());
  const double max_cell = descriptor.empty() ? 0.0 : descriptor.cells().maxCoeff();
  compact.scale_m = max_cell > 0.0 ? static_cast<float>(max_cell / 255.0) : 1.0f;
  compact.cells.resize(static_cast<size_t>(descriptor.rings()) * descriptor.sectors());
  for (int r = 0; r < descriptor.rings(); ++r) {
    for (int s = 0; s < descriptor.sectors(); ++s) {
      const double v = descriptor.cells()(r, s);
      long q = std::lround(v / compact.scale_m);
      // An occupied cell must stay occupied, however low: emptiness is what the distance
      // compares first.
      if (v > 0.0) q = std::max(q, 1L);
      compact.cells[static_cast<size_t>(r) * descriptor.sectors() + s] =
          static_cast<uint8_t>(std::clamp(q, 0L, 255L));
    }
  }
  return compact;
}

ScanContextDecode decodeScanContext(const CompactScanContext& compact,
                                    const ScanContextLimits& limits) {
  const char* reason =
      checkHeader(compact.rings, compact.sectors, compact.max_radius_m, compact.cells.size(), limits);
  if (*reason != '\0') return failure(reason);
  if (!std::isfinite(compact.scale_m)) return failure("descriptor_non_finite");
  if (compact.scale_m <= 0.0f || compact.scale_m * 255.0 > limits.max_cell_m) {
    return failure("descriptor_range");
  }
  Eigen::MatrixXd cells(compact.rings, compact.sectors);
  for (int r = 0; r < compact.rings; ++r) {
    for (int s = 0; s < compact.sectors; ++s) {
      cells(r, s) = compact.cells[static_cast<size_t>(r) * compact.sectors + s] *
                    static_cast<double>(compact.scale_m);
    }
  }
  ScanContextDecode out;
  out.ok = true;
  out.descriptor = ScanContext(std::move(cells), compact.max_radius_m);
  return out;
}

ScanContextDecode decodeScanContextCells(int rings, int sectors, double max_radius_m,
                                         const std::vector<float>& cells,
                                         const ScanContextLimits& limits) {
  const char* reason = checkHeader(rings, sectors, max_radius_m, cells.size(), limits);
  if (*reason != '\0') return failure(reason);
  Eigen::MatrixXd m(rings, sectors);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < sectors; ++s) {
      const float v = cells[static_cast<size_t>(r) * sectors + s];
      if (!std::isfinite(v)) return failure("descriptor_non_finite");
      if (v < 0.0f || v > limits.max_cell_m) return failure("descriptor_range");
      m(r, s) = v;
    }
  }
  ScanContextDecode out;
  out.ok = true;
  out.descriptor = ScanContext(std::move(m), max_radius_m);
  return out;
}

}  // namespace sgraphs
