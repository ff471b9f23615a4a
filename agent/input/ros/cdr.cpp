#include "agent/input/ros/cdr.hpp"

#include <cstring>

#include "agent/input/ros/input_error.hpp"

namespace sgraphs::input::ros {

namespace {

constexpr std::size_t kEncapsulationBytes = 4;

// A cursor over one CDR buffer; alignment is relative to the start of the payload.
class CdrReader {
 public:
  CdrReader(const std::uint8_t* data, std::size_t size, const std::string& where, const char* type)
      : data_(data), size_(size), where_(where), type_(type) {
    if (size < kEncapsulationBytes) fail("shorter than the 4-byte CDR encapsulation header");
    if (data[0] != 0x00 || (data[1] != 0x00 && data[1] != 0x01)) {
      fail("unknown CDR encapsulation 0x" + hex(data[0]) + hex(data[1]) +
           " (expected 0x0000 CDR_BE or 0x0001 CDR_LE)");
    }
    big_endian_ = data[1] == 0x00;
    pos_ = kEncapsulationBytes;
  }

  template <typename T>
  T read(const char* what) {
    align(sizeof(T), what);
    need(sizeof(T), what);
    std::uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, data_ + pos_, sizeof(T));
    if (big_endian_) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    pos_ += sizeof(T);
    T value;
    std::memcpy(&value, bytes, sizeof(T));  // host is little-endian
    return value;
  }

  std::string readString(const char* what) {
    const std::uint32_t length = read<std::uint32_t>(what);  // includes the terminating NUL
    need(length, what);
    std::size_t chars = length;
    if (chars > 0 && data_[pos_ + chars - 1] == '\0') --chars;
    std::string s(reinterpret_cast<const char*>(data_ + pos_), chars);
    pos_ += length;
    return s;
  }

  // A sequence length, checked against the bytes left at `min_element_bytes` each.
  std::uint32_t readLength(const char* what, std::size_t min_element_bytes) {
    const std::uint32_t n = read<std::uint32_t>(what);
    if (static_cast<std::uint64_t>(n) * min_element_bytes > size_ - pos_) {
      fail(std::string(what) + " claims " + std::to_string(n) + " elements, only " +
           std::to_string(size_ - pos_) + " bytes left");
    }
    return n;
  }

  void readBytes(std::vector<std::uint8_t>& out, const char* what) {
    const std::uint32_t n = readLength(what, 1);
    out.assign(data_ + pos_, data_ + pos_ + n);
    pos_ += n;
  }

  void skipDoubles(std::size_t n, const char* what) {
    align(8, what);
    need(8 * n, what);
    pos_ += 8 * n;
  }

  Header readHeader() {
    Header h;
    h.stamp.sec = read<std::int32_t>("header.stamp.sec");
    h.stamp.nanosec = read<std::uint32_t>("header.stamp.nanosec");
    h.frame_id = readString("header.frame_id");
    return h;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_ + ": " + type_ + " message (" + std::to_string(size_) + " bytes): " + what);
  }

 private:
  void align(std::size_t n, const char* what) {
    const std::size_t rel = pos_ - kEncapsulationBytes;
    const std::size_t pad = (n - rel % n) % n;
    need(pad, what);
    pos_ += pad;
  }
  void need(std::size_t n, const char* what) const {
    if (n > size_ - pos_) {
      fail(std::string("truncated at ") + what + " (byte " + std::to_string(pos_) + ", " +
           std::to_string(n) + " more needed)");
    }
  }
  static std::string hex(std::uint8_t b) {
    const char* digits = "0123456789abcdef";
    return {digits[b >> 4], digits[b & 15]};
  }

  const std::uint8_t* data_;
  std::size_t size_;
  const std::string& where_;
  const char* type_;
  bool big_endian_ = false;
  std::size_t pos_ = 0;
};

}  // namespace

PointCloud2 decodePointCloud2Cdr(const std::uint8_t* data, std::size_t size, const std::string& where) {
  CdrReader r(data, size, where, kPointCloud2Ros2);
  PointCloud2 c;
  c.header = r.readHeader();
  c.height = r.read<std::uint32_t>("height");
  c.width = r.read<std::uint32_t>("width");
  // A PointField takes at least 4 (name length) + 4 + 1 + 4 bytes.
  const std::uint32_t n_fields = r.readLength("fields", 13);
  c.fields.resize(n_fields);
  for (auto& f : c.fields) {
    f.name = r.readString("fields.name");
    f.offset = r.read<std::uint32_t>("fields.offset");
    f.datatype = r.read<std::uint8_t>("fields.datatype");
    f.count = r.read<std::uint32_t>("fields.count");
  }
  c.is_bigendian = r.read<std::uint8_t>("is_bigendian") != 0;
  c.point_step = r.read<std::uint32_t>("point_step");
  c.row_step = r.read<std::uint32_t>("row_step");
  r.readBytes(c.data, "data");
  c.is_dense = r.read<std::uint8_t>("is_dense") != 0;
  return c;
}

Odometry decodeOdometryCdr(const std::uint8_t* data, std::size_t size, const std::string& where) {
  CdrReader r(data, size, where, kOdometryRos2);
  Odometry o;
  o.header = r.readHeader();
  o.child_frame_id = r.readString("child_frame_id");
  const double px = r.read<double>("pose.position.x");
  const double py = r.read<double>("pose.position.y");
  const double pz = r.read<double>("pose.position.z");
  o.position = {px, py, pz};
  const double qx = r.read<double>("pose.orientation.x");
  const double qy = r.read<double>("pose.orientation.y");
  const double qz = r.read<double>("pose.orientation.z");
  const double qw = r.read<double>("pose.orientation.w");
  o.orientation = Eigen::Quaterniond(qw, qx, qy, qz);
  r.skipDoubles(36, "pose.covariance");
  r.skipDoubles(6, "twist.twist");
  r.skipDoubles(36, "twist.covariance");
  const double norm = o.orientation.norm();
  if (!(norm > 0.5 && norm < 2.0)) {
    r.fail("pose.orientation is not a rotation (|q| = " + std::to_string(norm) + ")");
  }
  o.orientation.normalize();
  if (!o.position.allFinite()) r.fail("pose.position is not finite");
  return o;
}

}  // namespace sgraphs::input::ros
