#include "agent/input/ros/point_cloud2.hpp"

#include <cmath>
#include <cstring>
#include <optional>

#include "agent/input/ros/input_error.hpp"

namespace sgraphs::input::ros {

namespace {

constexpr double kAbsoluteTimeS = 1e6;  // point times above this are seconds since the epoch

// A field located in the point: where it starts, its type, the byte order of the message.
struct FieldReader {
  std::uint32_t offset = 0;
  std::uint8_t datatype = 0;
  bool big_endian = false;

  bool isInteger() const { return datatype != PointField::kFloat32 && datatype != PointField::kFloat64; }

  double read(const std::uint8_t* point) const {
    std::uint8_t bytes[8];
    const std::size_t n = datatypeSize(datatype);
    std::memcpy(bytes, point + offset, n);
    if (big_endian) {
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(bytes[i], bytes[n - 1 - i]);
    }
    switch (datatype) {
      case PointField::kInt8: return static_cast<std::int8_t>(bytes[0]);
      case PointField::kUint8: return bytes[0];
      case PointField::kInt16: return as<std::int16_t>(bytes);
      case PointField::kUint16: return as<std::uint16_t>(bytes);
      case PointField::kInt32: return as<std::int32_t>(bytes);
      case PointField::kUint32: return as<std::uint32_t>(bytes);
      case PointField::kFloat32: return as<float>(bytes);
      case PointField::kFloat64: return as<double>(bytes);
      default: return 0.0;
    }
  }

  template <typename T>
  static double as(const std::uint8_t* bytes) {
    T value;
    std::memcpy(&value, bytes, sizeof(T));  // host is little-endian (x86-64, arm64)
    return static_cast<double>(value);
  }
};

std::optional<FieldReader> findField(const PointCloud2& cloud, const std::string& name,
                                     const std::string& where) {
  for (const auto& f : cloud.fields) {
    if (f.name != name) continue;
    const std::size_t size = datatypeSize(f.datatype);
    if (size == 0) {
      throw InputError(where + ": PointCloud2 field '" + name + "' has unknown datatype " +
                       std::to_string(f.datatype));
    }
    if (static_cast<std::uint64_t>(f.offset) + size > cloud.point_step) {
      throw InputError(where + ": PointCloud2 field '" + name + "' ends at byte " +
                       std::to_string(f.offset + size) + " past point_step " +
                       std::to_string(cloud.point_step));
    }
    return FieldReader{f.offset, f.datatype, cloud.is_bigendian};
  }
  return std::nullopt;
}

FieldReader requireField(const PointCloud2& cloud, const std::string& name, const std::string& where) {
  if (auto f = findField(cloud, name, where)) return *f;
  std::string names;
  for (const auto& f : cloud.fields) names += (names.empty() ? "" : ", ") + f.name;
  throw InputError(where + ": PointCloud2 has no '" + name + "' field (fields: " +
                   (names.empty() ? "none" : names) + ")");
}

void checkLayout(const PointCloud2& cloud, const std::string& where) {
  const std::uint64_t row_bytes = static_cast<std::uint64_t>(cloud.width) * cloud.point_step;
  if (cloud.row_step < row_bytes) {
    throw InputError(where + ": PointCloud2 row_step " + std::to_string(cloud.row_step) +
                     " is shorter than width * point_step = " + std::to_string(row_bytes));
  }
  const std::uint64_t need = static_cast<std::uint64_t>(cloud.row_step) * cloud.height;
  if (cloud.data.size() < need) {
    throw InputError(where + ": PointCloud2 data has " + std::to_string(cloud.data.size()) +
                     " bytes, row_step * height needs " + std::to_string(need));
  }
}

}  // namespace

std::size_t datatypeSize(std::uint8_t datatype) {
  switch (datatype) {
    case PointField::kInt8: case PointField::kUint8: return 1;
    case PointField::kInt16: case PointField::kUint16: return 2;
    case PointField::kInt32: case PointField::kUint32: case PointField::kFloat32: return 4;
    case PointField::kFloat64: return 8;
    default: return 0;
  }
}

DecodedCloud decodePointCloud2(const PointCloud2& cloud, const std::string& where) {
  const FieldReader x = requireField(cloud, "x", where);
  const FieldReader y = requireField(cloud, "y", where);
  const FieldReader z = requireField(cloud, "z", where);
  std::optional<FieldReader> time;
  for (const char* name : {"t", "time", "timestamp"}) {
    if ((time = findField(cloud, name, where))) break;
  }
  const auto intensity = findField(cloud, "intensity", where);
  const auto ring = findField(cloud, "ring", where);
  checkLayout(cloud, where);

  DecodedCloud out;
  // No point (a zero width or height): nothing to read, however many empty rows it claims.
  if (cloud.width == 0 || cloud.height == 0) return out;
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  out.scan.points_sensor.reserve(n);
  if (time) out.scan.time_s.reserve(n);
  if (intensity) out.intensity.reserve(n);
  if (ring) out.ring.reserve(n);
  const double stamp_s = cloud.header.stamp.seconds();
  for (std::uint32_t row = 0; row < cloud.height; ++row) {
    const std::uint8_t* row_start = cloud.data.data() + static_cast<std::size_t>(row) * cloud.row_step;
    for (std::uint32_t col = 0; col < cloud.width; ++col) {
      const std::uint8_t* p = row_start + static_cast<std::size_t>(col) * cloud.point_step;
      const Eigen::Vector3d point(x.read(p), y.read(p), z.read(p));
      if (!point.allFinite() || point.isZero(0.0)) {
        ++out.dropped;
        continue;
      }
      out.scan.points_sensor.push_back(point);
      if (time) {
        double t = time->read(p);
        if (time->isInteger()) t *= 1e-9;
        if (t > kAbsoluteTimeS) t -= stamp_s;
        out.scan.time_s.push_back(static_cast<float>(t));
      }
      if (intensity) out.intensity.push_back(static_cast<float>(intensity->read(p)));
      if (ring) out.ring.push_back(static_cast<std::uint16_t>(ring->read(p)));
    }
  }
  return out;
}

}  // namespace sgraphs::input::ros
