// The dataset directory of one robot, DIR/<robot>/ (written by `sgraphs-sim export`, or by
// anyone who records real data in the same layout):
//   odometry.tum     T_odom_sensor per frame, one line per frame, in frame-index order
//   groundtruth.tum  T_odom_sensor_true per frame (simulated data only)
//   frames.txt       `index stamp_s has_scan` per frame (optional: without it, line k of
//                    odometry.tum is frame k and has a scan iff scans/<k>.bin exists)
//   scans/NNNNNN.bin KITTI layout: float32 x y z intensity per point, sensor frame, named by
//                    the six-digit frame index
//   scans/NNNNNN.times (optional, motion-distorted scans only) float32 per point, in the .bin's
//                    order: seconds after the frame's stamp
#pragma once

#include <string>
#include <vector>

#include "sim/lidar.hpp"

namespace sgraphs::sim {

std::string scanFileName(std::size_t index);       // "000123.bin"
std::string scanTimesFileName(std::size_t index);  // "000123.times"

bool writeKittiScan(const Scan& scan, const std::string& path, std::string* error = nullptr);
// Returns false if the file is missing, unreadable or not a multiple of 16 bytes.
bool readKittiScan(const std::string& path, Scan& scan);
bool writeScanTimes(const std::vector<float>& time_s, const std::string& path, std::string* error = nullptr);
// Returns false if the file is missing, unreadable or not a multiple of 4 bytes.
bool readScanTimes(const std::string& path, std::vector<float>& time_s);

struct FrameEntry {
  std::size_t index = 0;
  double stamp_s = 0.0;
  bool has_scan = false;
};
bool writeFrameIndex(const std::vector<FrameEntry>& frames, const std::string& path, std::string* error = nullptr);
std::vector<FrameEntry> readFrameIndex(const std::string& path);  // throws std::runtime_error

}  // namespace sgraphs::sim
