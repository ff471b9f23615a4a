// `sgraphs-sim export`: DIR/world.yaml and DIR/<robot>/{odometry.tum, groundtruth.tum,
// frames.txt, scans/NNNNNN.bin} (layout: sim/dataset_io.hpp). Odometry and ground truth are
// written for every 10 Hz frame; scans for every frame when scan_hz >= 10, otherwise for every
// round(10 / scan_hz)-th frame starting at frame 0, or none with write_scans = false.
#pragma once

#include <string>

#include "sim/simulation.hpp"

namespace sgraphs::sim {

struct ExportOptions {
  double scan_hz = kFrameRateHz;  // Hz of written scans (thinning); <= 0 means no scans
  bool write_scans = true;
};

struct ExportResult {
  bool ok = false;
  std::string error;
  std::size_t scans_written = 0;
  std::size_t bytes_written = 0;  // scans only
};

// Frame stride for a scan rate: 10 Hz -> 1, 1 Hz -> 10.
std::size_t scanStride(double scan_hz);

ExportResult exportDataset(const Simulation& sim, const std::string& out_dir, const ExportOptions& options);

}  // namespace sgraphs::sim
