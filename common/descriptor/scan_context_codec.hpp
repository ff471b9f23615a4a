// Compact wire form of a Scan Context: cells quantised to uint8 with one scale per
// descriptor (20 x 60 cells = 1200 bytes, ~1.5 cm steps for 3.5 m ceilings), and validated
// decoding for samples that arrive from peers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/descriptor/scan_context.hpp"

namespace sgraphs {

struct CompactScanContext {
  uint16_t rings = 0;
  uint16_t sectors = 0;
  float max_radius_m = 0.0f;  // m
  float scale_m = 1.0f;       // metres per quantisation step
  std::vector<uint8_t> cells; // row-major rings x sectors; 0 = empty
};

// What a peer's descriptor must satisfy to be used: the same grid as ours.
struct ScanContextLimits {
  int rings = 20;
  int sectors = 60;
  double max_cell_m = 50.0;  // larger cells are not a room's heights (m)
};

struct ScanContextDecode {
  bool ok = false;
  ScanContext descriptor;
  std::string reason;  // why not ok: "descriptor_size", "descriptor_non_finite", ...
};

CompactScanContext encodeScanContext(const ScanContext& descriptor);

ScanContextDecode decodeScanContext(const CompactScanContext& compact,
                                    const ScanContextLimits& limits = {});

// Validation for descriptors carried as raw floats (row-major rings x sectors).
ScanContextDecode decodeScanContextCells(int rings, int sectors, double max_radius_m,
                                         const std::vector<float>& cells,
                                         const ScanContextLimits& limits = {});

}  // namespace sgraphs
