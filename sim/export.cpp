#include "sim/export.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sim/dataset_io.hpp"
#include "sim/ground_truth.hpp"

namespace sgraphs::sim {

namespace fs = std::filesystem;

std::size_t scanStride(double scan_hz) {
  if (scan_hz >= kFrameRateHz) return 1;
  return static_cast<std::size_t>(std::max(1.0, std::round(kFrameRateHz / scan_hz)));
}

ExportResult exportDataset(const Simulation& sim, const std::string& out_dir, const ExportOptions& options) {
  ExportResult result;
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) {
    result.error = "cannot create " + out_dir + ": " + ec.message();
    return result;
  }
  if (!writeWorldYaml(groundTruthOf(sim), (fs::path(out_dir) / "world.yaml").string(), &result.error)) return result;
  const bool scans = options.write_scans && options.scan_hz > 0.0;
  const std::size_t stride = scans ? scanStride(options.scan_hz) : 0;
  for (const auto& run : sim.robots()) {
    const fs::path dir = fs::path(out_dir) / run.spec.name;
    fs::create_directories(dir / "scans", ec);
    if (ec) {
      result.error = "cannot create " + (dir / "scans").string() + ": " + ec.message();
      return result;
    }
    if (!writeTum(odometryTrajectory(sim, run.spec.name), (dir / "odometry.tum").string(), &result.error) ||
        !writeTum(groundTruthTrajectory(sim, run.spec.name), (dir / "groundtruth.tum").string(), &result.error))
      return result;
    std::vector<FrameEntry> index;
    for (std::size_t k = 0; k < run.frames(); ++k) {
      const bool has_scan = scans && k % stride == 0;
      index.push_back({k, RobotRun::stamp(k), has_scan});
      if (!has_scan) continue;
      const Scan scan = sim.scan(run, k);
      if (!writeKittiScan(scan, (dir / "scans" / scanFileName(k)).string(), &result.error)) return result;
      if (!scan.time_s.empty() &&
          !writeScanTimes(scan.time_s, (dir / "scans" / scanTimesFileName(k)).string(), &result.error))
        return result;
      ++result.scans_written;
      result.bytes_written += scan.points_sensor.size() * 16 + scan.time_s.size() * 4;
    }
    if (!writeFrameIndex(index, (dir / "frames.txt").string(), &result.error)) return result;
  }
  result.ok = true;
  return result;
}

}  // namespace sgraphs::sim
