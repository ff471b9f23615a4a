#include "agent/input/ros/ros1_serialization.hpp"

#include <cstring>

#include "agent/input/ros/input_error.hpp"
#include "agent/input/ros/message_fields.hpp"

namespace sgraphs::input::ros {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "ROS 1 messages are read by memcpy (little-endian)");

// A cursor over one message's bytes; every read checks what is left first.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size, const std::string& where)
      : data_(data), size_(size), where_(where) {}

  template <typename T>
  T value(const char* field) {
    T v;
    std::memcpy(&v, take(sizeof(T), field), sizeof(T));
    return v;
  }

  std::string string(const char* field) {
    const auto length = value<std::uint32_t>(field);
    const auto* bytes = take(length, field);
    return std::string(reinterpret_cast<const char*>(bytes), length);
  }

  // An array's uint32 length, checked against the bytes left at `min_element_bytes` each, so a
  // corrupt length cannot make the caller allocate more than the message holds.
  std::uint32_t arrayLength(std::size_t min_element_bytes, const char* field) {
    const auto length = value<std::uint32_t>(field);
    if (length > (size_ - pos_) / min_element_bytes) {
      fail(field, std::to_string(length) + " elements do not fit in the " +
                      std::to_string(size_ - pos_) + " bytes left");
    }
    return length;
  }

  void bytes(std::vector<std::uint8_t>& out, const char* field) {
    const auto n = arrayLength(1, field);
    const auto* p = take(n, field);
    out.assign(p, p + n);
  }

  void skipDoubles(std::size_t n, const char* field) { take(n * sizeof(double), field); }

  const std::uint8_t* take(std::size_t n, const char* field) {
    if (n > size_ - pos_) {
      fail(field,
           "needs " + std::to_string(n) + " bytes, " + std::to_string(size_ - pos_) + " left");
    }
    const auto* p = data_ + pos_;
    pos_ += n;
    return p;
  }

  void expectEnd(const char* message) {
    if (pos_ != size_) {
      throw InputError(where_ + ": " + message + " has " + std::to_string(size_ - pos_) +
                       " bytes after its last field (not this message type?)");
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_ + ": " + what);
  }

 private:
  [[noreturn]] void fail(const char* field, const std::string& what) const {
    throw InputError(where_ + ": message truncated at " + field + " (byte " + std::to_string(pos_) +
                     " of " + std::to_string(size_) + "): " + what);
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string& where_;
};

Header readHeader(Reader& in) {
  Header header;
  in.value<std::uint32_t>("header.seq");
  const auto secs = in.value<std::uint32_t>("header.stamp.secs");
  header.stamp.sec = static_cast<std::int32_t>(secs);
  header.stamp.nanosec = in.value<std::uint32_t>("header.stamp.nsecs");
  header.frame_id = in.string("header.frame_id");
  return header;
}

void checkStamp(const Header& header, const std::string& where) {
  if (header.stamp.sec < 0 || header.stamp.nanosec >= 1000000000u) {
    throw InputError(where + ": header stamp " +
                     std::to_string(static_cast<std::uint32_t>(header.stamp.sec)) + " s " +
                     std::to_string(header.stamp.nanosec) + " ns is out of range");
  }
}

}  // namespace

PointCloud2 decodePointCloud2Ros1(const std::uint8_t* data, std::size_t size,
                                  const std::string& where) {
  Reader in(data, size, where);
  PointCloud2 cloud;
  cloud.header = readHeader(in);
  checkStamp(cloud.header, where);
  readPointCloud2Fields(in, cloud);
  in.expectEnd("sensor_msgs/PointCloud2");
  return cloud;
}

Odometry decodeOdometryRos1(const std::uint8_t* data, std::size_t size, const std::string& where) {
  Reader in(data, size, where);
  Odometry odometry;
  odometry.header = readHeader(in);
  checkStamp(odometry.header, where);
  readOdometryFields(in, odometry);
  in.expectEnd("nav_msgs/Odometry");
  return odometry;
}

}  // namespace sgraphs::input::ros
