// Test fixtures for the ROS inputs: clouds built byte by byte, a CDR serialiser for the two
// messages (either byte order), and minimal MCAP and rosbag2 sqlite3 writers for error cases.
// The recordings of the integration test come from writers outside the project
// (test/input/mcap_writer, write_db3.py); these only make small, deliberately broken files.
#pragma once

#include <lz4frame.h>
#include <sqlite3.h>
#include <zstd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "agent/input/ros/ros_messages.hpp"

namespace sgraphs::test {

using Bytes = std::vector<std::uint8_t>;

// Appends a value in the given byte order.
template <typename T>
void put(Bytes& b, T v, bool big_endian = false) {
  std::uint8_t raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  if (big_endian) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  }
  b.insert(b.end(), raw, raw + sizeof(T));
}

class CdrWriter {
 public:
  explicit CdrWriter(bool big_endian) : be_(big_endian), b_{0x00, std::uint8_t(big_endian ? 0x00 : 0x01), 0, 0} {}
  template <typename T>
  void write(T v) {
    while ((b_.size() - 4) % sizeof(T)) b_.push_back(0);
    put(b_, v, be_);
  }
  void string(const std::string& s) {
    write<std::uint32_t>(static_cast<std::uint32_t>(s.size() + 1));
    b_.insert(b_.end(), s.begin(), s.end());
    b_.push_back(0);
  }
  void header(const input::ros::Header& h) {
    write<std::int32_t>(h.stamp.sec);
    write<std::uint32_t>(h.stamp.nanosec);
    string(h.frame_id);
  }
  Bytes& bytes() { return b_; }

 private:
  bool be_;
  Bytes b_;
};

inline Bytes serialise(const input::ros::PointCloud2& c, bool big_endian = false) {
  CdrWriter w(big_endian);
  w.header(c.header);
  w.write(c.height);
  w.write(c.width);
  w.write<std::uint32_t>(static_cast<std::uint32_t>(c.fields.size()));
  for (const auto& f : c.fields) {
    w.string(f.name);
    w.write(f.offset);
    w.write(f.datatype);
    w.write(f.count);
  }
  w.write<std::uint8_t>(c.is_bigendian);
  w.write(c.point_step);
  w.write(c.row_step);
  w.write<std::uint32_t>(static_cast<std::uint32_t>(c.data.size()));
  w.bytes().insert(w.bytes().end(), c.data.begin(), c.data.end());
  w.write<std::uint8_t>(c.is_dense);
  return w.bytes();
}

inline Bytes serialise(const input::ros::Odometry& o, bool big_endian = false) {
  CdrWriter w(big_endian);
  w.header(o.header);
  w.string(o.child_frame_id);
  for (int i = 0; i < 3; ++i) w.write(o.position[i]);
  w.write(o.orientation.x());
  w.write(o.orientation.y());
  w.write(o.orientation.z());
  w.write(o.orientation.w());
  for (int i = 0; i < 36 + 6 + 36; ++i) w.write(0.0);
  return w.bytes();
}

// A cloud of float32 x y z (+ uint32 t ns) points, little-endian, unorganised.
inline input::ros::PointCloud2 xyzCloud(const std::vector<Eigen::Vector3f>& points, double stamp_s,
                                        bool with_xyz = true) {
  input::ros::PointCloud2 c;
  c.header.stamp.sec = static_cast<std::int32_t>(stamp_s);
  c.header.stamp.nanosec = static_cast<std::uint32_t>(std::llround((stamp_s - c.header.stamp.sec) * 1e9));
  c.header.frame_id = "lidar";
  using PF = input::ros::PointField;
  if (with_xyz) c.fields = {{"x", 0, PF::kFloat32, 1}, {"y", 4, PF::kFloat32, 1}, {"z", 8, PF::kFloat32, 1}};
  c.fields.push_back({"t", 12, PF::kUint32, 1});
  c.point_step = 16;
  c.width = static_cast<std::uint32_t>(points.size());
  c.row_step = c.point_step * c.width;
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int i = 0; i < 3; ++i) put(c.data, points[k][i]);
    put(c.data, static_cast<std::uint32_t>(k * 1000));
  }
  return c;
}

inline input::ros::Odometry odometryAt(double stamp_s, const Eigen::Vector3d& p, double yaw) {
  input::ros::Odometry o;
  o.header.stamp.sec = static_cast<std::int32_t>(stamp_s);
  o.header.stamp.nanosec = static_cast<std::uint32_t>(std::llround((stamp_s - o.header.stamp.sec) * 1e9));
  o.header.frame_id = "odom";
  o.child_frame_id = "base_link";
  o.position = p;
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return o;
}

// A minimal MCAP writer: Header, Schemas, Channels, one Chunk per call to chunk(), DataEnd,
// Footer without summary. Compression "", "lz4", "zstd", or any other name written as given.
class McapFile {
 public:
  McapFile() {
    magic();
    Bytes h;
    str(h, "ros2");
    str(h, "sgraphs fixtures");
    record(out_, 0x01, h);
  }
  void channel(std::uint16_t id, const std::string& topic, const std::string& schema, const std::string& encoding = "cdr") {
    Bytes s;
    put<std::uint16_t>(s, id);
    str(s, schema);
    str(s, "ros2msg");
    put<std::uint32_t>(s, 0);
    record(out_, 0x03, s);
    Bytes c;
    put<std::uint16_t>(c, id);
    put<std::uint16_t>(c, id);
    str(c, topic);
    str(c, encoding);
    put<std::uint32_t>(c, 0);
    record(out_, 0x04, c);
  }
  void message(std::uint16_t channel, std::uint64_t log_time_ns, const Bytes& data) {
    Bytes m;
    put<std::uint16_t>(m, channel);
    put<std::uint32_t>(m, 0);
    put<std::uint64_t>(m, log_time_ns);
    put<std::uint64_t>(m, log_time_ns);
    m.insert(m.end(), data.begin(), data.end());
    record(chunk_, 0x05, m);
  }
  void chunk(const std::string& compression) {
    Bytes compressed;
    if (compression == "lz4") {
      compressed.resize(LZ4F_compressFrameBound(chunk_.size(), nullptr));
      compressed.resize(LZ4F_compressFrame(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), nullptr));
    } else if (compression == "zstd") {
      compressed.resize(ZSTD_compressBound(chunk_.size()));
      compressed.resize(ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), 3));
    } else {
      compressed = chunk_;
    }
    Bytes c;
    put<std::uint64_t>(c, 0);
    put<std::uint64_t>(c, 0);
    put<std::uint64_t>(c, chunk_.size());
    put<std::uint32_t>(c, 0);  // no CRC
    str(c, compression);
    put<std::uint64_t>(c, compressed.size());
    c.insert(c.end(), compressed.begin(), compressed.end());
    record(out_, 0x06, c);
    chunk_.clear();
  }
  Bytes finish() {
    Bytes data_end;
    put<std::uint32_t>(data_end, 0);
    record(out_, 0x0F, data_end);
    Bytes footer(20, 0);
    record(out_, 0x02, footer);
    magic();
    return out_;
  }

 private:
  static void str(Bytes& b, const std::string& s) {
    put<std::uint32_t>(b, static_cast<std::uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  static void record(Bytes& b, std::uint8_t op, const Bytes& content) {
    b.push_back(op);
    put<std::uint64_t>(b, content.size());
    b.insert(b.end(), content.begin(), content.end());
  }
  void magic() {
    const std::uint8_t m[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
    out_.insert(out_.end(), m, m + 8);
  }
  Bytes out_, chunk_;
};

inline void writeFile(const std::string& path, const Bytes& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace sgraphs::test
