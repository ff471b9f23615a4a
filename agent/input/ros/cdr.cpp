#include "agent/input/ros/cdr.hpp"

#include <cstring>

#include "agent/input/ros/input_error.hpp"
#include "agent/input/ros/message_fields.hpp"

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
  T value(const char* what) {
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

  std::string string(const char* what) {
    const std::uint32_t length = value<std::uint32_t>(what);  // includes the terminating NUL
    need(length, what);
    std::size_t chars = length;
    if (chars > 0 && data_[pos_ + chars - 1] == '\0') --chars;
    std::string s(reinterpret_cast<const char*>(data_ + pos_), chars);
    pos_ += length;
    return s;
  }

  // A sequence length, checked against the bytes left at `min_element_bytes` each.
  std::uint32_t arrayLength(std::size_t min_element_bytes, const char* what) {
    const std::uint32_t n = value<std::uint32_t>(what);
    if (static_cast<std::uint64_t>(n) * min_element_bytes > size_ - pos_) {
      fail(std::string(what) + " claims " + std::to_string(n) + " elements, only " +
           std::to_string(size_ - pos_) + " bytes left");
    }
    return n;
  }

  void bytes(std::vector<std::uint8_t>& out, const char* what) {
    const std::uint32_t n = arrayLength(1, what);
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
    h.stamp.sec = value<std::int32_t>("header.stamp.sec");
    h.stamp.nanosec = value<std::uint32_t>("header.stamp.nanosec");
    h.frame_id = string("header.frame_id");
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
  CdrReader in(data, size, where, kPointCloud2Ros2);
  PointCloud2 cloud;
  cloud.header = in.readHeader();
  readPointCloud2Fields(in, cloud);
  return cloud;
}

Odometry decodeOdometryCdr(const std::uint8_t* data, std::size_t size, const std::string& where) {
  CdrReader in(data, size, where, kOdometryRos2);
  Odometry odometry;
  odometry.header = in.readHeader();
  readOdometryFields(in, odometry);
  return odometry;
}

}  // namespace sgraphs::input::ros
