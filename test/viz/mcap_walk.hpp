// For the MCAP writer's tests: a file's top-level records walked from the spec, with no use of
// the writer's code, so that the tests can check every offset, length and CRC it wrote.
#pragma once

#include <zstd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace sgraphs::test {

struct McapRecord {
  std::uint8_t op = 0;
  std::uint64_t offset = 0;  // of the opcode, from the start of the file
  std::uint64_t length = 0;  // of the whole record: opcode, length prefix and content
  std::string content;
};

// A little-endian cursor that throws std::runtime_error past the end; it refers to `data`, which
// must outlive it.
class McapCursor {
 public:
  explicit McapCursor(const std::string& data, std::size_t pos = 0) : data_(data), pos_(pos) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string bytes(std::uint64_t n) {
    need(n);
    std::string s = data_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::string string() { return bytes(get<std::uint32_t>()); }
  std::size_t pos() const { return pos_; }
  bool done() const { return pos_ >= data_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > data_.size() - pos_) throw std::runtime_error("MCAP walk: truncated");
  }
  const std::string& data_;
  std::size_t pos_;
};

inline std::string readWholeFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// The records from `from` up to `to` (the end when 0); a partial record at the end throws.
inline std::vector<McapRecord> walkRecords(const std::string& file, std::size_t from,
                                           std::size_t to = 0) {
  if (to == 0) to = file.size();
  std::vector<McapRecord> records;
  McapCursor c(file, from);
  while (c.pos() < to) {
    McapRecord r;
    r.offset = c.pos();
    r.op = c.get<std::uint8_t>();
    const auto n = c.get<std::uint64_t>();
    r.content = c.bytes(n);
    r.length = 9 + n;
    records.push_back(std::move(r));
  }
  return records;
}

struct McapChunk {
  std::uint64_t start_time = 0, end_time = 0, uncompressed_size = 0;
  std::uint32_t crc = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::string records;  // decompressed
};

inline McapChunk parseChunk(const std::string& content) {
  McapCursor c(content);
  McapChunk k;
  k.start_time = c.get<std::uint64_t>();
  k.end_time = c.get<std::uint64_t>();
  k.uncompressed_size = c.get<std::uint64_t>();
  k.crc = c.get<std::uint32_t>();
  k.compression = c.string();
  k.compressed_size = c.get<std::uint64_t>();
  const std::string body = c.bytes(k.compressed_size);
  if (k.compression.empty()) {
    k.records = body;
  } else if (k.compression == "zstd") {
    k.records.resize(k.uncompressed_size);
    const std::size_t n =
        ZSTD_decompress(k.records.data(), k.records.size(), body.data(), body.size());
    if (ZSTD_isError(n) || n != k.uncompressed_size)
      throw std::runtime_error("MCAP walk: bad zstd chunk");
  } else {
    throw std::runtime_error("MCAP walk: compression " + k.compression);
  }
  return k;
}

struct McapMessage {
  std::uint16_t channel = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  std::string data;
};

inline McapMessage parseMessage(const std::string& content) {
  McapCursor c(content);
  McapMessage m;
  m.channel = c.get<std::uint16_t>();
  m.sequence = c.get<std::uint32_t>();
  m.log_time = c.get<std::uint64_t>();
  m.publish_time = c.get<std::uint64_t>();
  m.data = content.substr(c.pos());
  return m;
}

}  // namespace sgraphs::test
