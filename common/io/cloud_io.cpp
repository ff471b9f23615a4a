#include "common/io/cloud_io.hpp"

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace sgraphs {
namespace {

enum class Extension { kPly, kPcd, kOther };

Extension extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".ply") return Extension::kPly;
  if (ext == ".pcd") return Extension::kPcd;
  return Extension::kOther;
}

pcl::PointCloud<pcl::PointXYZ> toPcl(const PointCloud& points) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(points.size());
  for (const auto& p : points) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
  }
  // An unorganised cloud: width = size, height = 1 (push_back keeps it so).
  return cloud;
}

CloudWriteResult failure(const std::string& message) { return CloudWriteResult{false, message}; }

// PCL 1.13's PCD reader crashes on a file without a valid header (seen with a text file
// renamed .pcd), so the header is checked first: it must parse and declare x, y and z.
bool pcdHeaderUsable(const std::string& path, std::string& error) {
  pcl::PCLPointCloud2 header;
  pcl::PCDReader reader;
  if (reader.readHeader(path, header) < 0) {
    error = "not a PCD file (bad header): " + path;
    return false;
  }
  for (const char* axis : {"x", "y", "z"}) {
    bool found = false;
    for (const auto& field : header.fields) found = found || field.name == axis;
    if (!found) {
      error = std::string("PCD file has no '") + axis + "' field: " + path;
      return false;
    }
  }
  return true;
}

}  // namespace

CloudReadResult readPointCloud(const std::string& path) {
  CloudReadResult result;
  const Extension ext = extensionOf(path);
  if (ext == Extension::kOther) {
    result.error = "unsupported extension (expected .ply or .pcd): " + path;
    return result;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    result.error = "no such file: " + path;
    return result;
  }

  pcl::PointCloud<pcl::PointXYZ> cloud;
  int status = -1;
  try {
    if (ext == Extension::kPcd && !pcdHeaderUsable(path, result.error)) return result;
    status = ext == Extension::kPly ? pcl::io::loadPLYFile(path, cloud)
                                    : pcl::io::loadPCDFile(path, cloud);
  } catch (const std::exception& e) {
    // PCL throws on some malformed headers; the runtime path reports instead.
    result.error = std::string("failed to parse ") + path + ": " + e.what();
    return result;
  }
  if (status < 0) {
    result.error = "failed to parse " + path;
    return result;
  }

  result.points.reserve(cloud.size());
  for (const auto& p : cloud) {
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      result.points.emplace_back(p.x, p.y, p.z);
    } else {
      ++result.num_dropped;
    }
  }
  result.ok = true;
  return result;
}

CloudWriteResult writePcd(const std::string& path, const PointCloud& points,
                          CloudFileFormat format) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = toPcl(points);
  int status = -1;
  try {
    pcl::PCDWriter writer;
    switch (format) {
      case CloudFileFormat::kAscii: status = writer.writeASCII(path, cloud); break;
      case CloudFileFormat::kBinary: status = writer.writeBinary(path, cloud); break;
      case CloudFileFormat::kBinaryCompressed:
        status = writer.writeBinaryCompressed(path, cloud);
        break;
    }
  } catch (const std::exception& e) {
    return failure(std::string("failed to write ") + path + ": " + e.what());
  }
  if (status < 0) return failure("failed to write " + path);
  return CloudWriteResult{true, {}};
}

CloudWriteResult writePly(const std::string& path, const PointCloud& points,
                          CloudFileFormat format) {
  if (format == CloudFileFormat::kAscii) {
    // Written here: PCL 1.13's ASCII PLY writer drops to 6 significant digits when the camera
    // element is off (and with it on, its reader warns about every camera property).
    std::ofstream out(path);
    if (!out) return failure("cannot open " + path);
    out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
    out << std::setprecision(9);  // enough for a float to round-trip exactly
    for (const auto& p : points) {
      out << static_cast<float>(p.x()) << ' ' << static_cast<float>(p.y()) << ' '
          << static_cast<float>(p.z()) << '\n';
    }
    out.close();
    if (!out) return failure("failed to write " + path);
    return CloudWriteResult{true, {}};
  }
  const pcl::PointCloud<pcl::PointXYZ> cloud = toPcl(points);
  int status = -1;
  try {
    pcl::PLYWriter writer;
    status = writer.write(path, cloud, /*binary=*/true, /*use_camera=*/false);
  } catch (const std::exception& e) {
    return failure(std::string("failed to write ") + path + ": " + e.what());
  }
  if (status < 0) return failure("failed to write " + path);
  return CloudWriteResult{true, {}};
}

}  // namespace sgraphs
