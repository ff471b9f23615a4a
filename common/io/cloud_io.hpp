// Point cloud files: read .ply / .pcd (ASCII, binary, binary_compressed), write .pcd / .ply.
// Points are stored as float32 on disk (x, y, z); other fields (intensity, ...) are ignored.
#pragma once

#include <cstddef>
#include <string>

#include "common/point_cloud.hpp"

namespace sgraphs {

struct CloudReadResult {
  bool ok = false;
  PointCloud points;             // finite points only, in the file's frame
  std::size_t num_dropped = 0;   // non-finite points (NaN/inf) skipped while reading
  std::string error;             // why reading failed; empty when ok
};

enum class CloudFileFormat {
  kAscii,             // human-readable, largest
  kBinary,            // raw little-endian float32
  kBinaryCompressed,  // PCD only (LZF); for PLY it means kBinary
};

struct CloudWriteResult {
  bool ok = false;
  std::string error;
};

// The format is chosen from the extension (.ply or .pcd, case-insensitive). Never throws.
CloudReadResult readPointCloud(const std::string& path);

CloudWriteResult writePcd(const std::string& path, const PointCloud& points,
                          CloudFileFormat format = CloudFileFormat::kBinary);
CloudWriteResult writePly(const std::string& path, const PointCloud& points,
                          CloudFileFormat format = CloudFileFormat::kBinary);

}  // namespace sgraphs
