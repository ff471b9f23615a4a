#include "agent/input/ros/ros1_bag_structure.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <vector>

#include "agent/input/ros/input_error.hpp"

namespace sgraphs::input::ros {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";

// The record ops of format 2.0.
enum Op : std::uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07
};

// One record's header fields by name, values as raw bytes.
using Fields = std::map<std::string, std::string, std::less<>>;

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

class BagWalk {
 public:
  explicit BagWalk(const std::string& path) : path_(path), in_(path, std::ios::binary) {}

  void run() {
    if (!in_) throw InputError(path_ + ": not a readable ROS 1 bag (cannot open the file)");
    in_.seekg(0, std::ios::end);
    file_size_ = static_cast<std::uint64_t>(in_.tellg());
    std::string magic(kMagic.size(), '\0');
    in_.seekg(0);
    in_.read(magic.data(), static_cast<std::streamsize>(magic.size()));
    if (!in_ || magic != kMagic) fail(0, "does not start with '#ROSBAG V2.0'");
    for (std::uint64_t at = kMagic.size(); at < file_size_;) at = record(at);
    checkIndex();
  }

 private:
  struct Chunk {
    bool compressed = false;
    std::uint32_t size = 0;                 // uncompressed bytes
    std::set<std::uint32_t> record_starts;  // uncompressed chunks only
  };

  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw InputError(path_ + ": not a readable ROS 1 bag (byte " + std::to_string(at) + ": " +
                     what + ")");
  }

  void read(std::uint64_t at, std::uint8_t* out, std::size_t n, std::uint64_t record_at) {
    in_.seekg(static_cast<std::streamoff>(at));
    in_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n));
    if (!in_) fail(record_at, "read error");
  }

  // A uint32 length at `at`, and that the `length` bytes after it lie within the file.
  std::uint32_t lengthAt(std::uint64_t at, std::uint64_t record_at, const char* what) {
    std::uint8_t b[4];
    if (file_size_ - at < 4) fail(record_at, std::string(what) + " cut off at the end of the file");
    read(at, b, 4, record_at);
    const std::uint32_t length = u32(b);
    if (length > file_size_ - at - 4) {
      fail(record_at, std::string(what) + " of " + std::to_string(length) +
                          " bytes runs past the end of the file");
    }
    return length;
  }

  // Header fields (int32 length, "name=value") filling exactly `size` bytes at `p`.
  Fields parseFields(const std::uint8_t* p, std::size_t size, std::uint64_t at) const {
    Fields fields;
    for (std::size_t pos = 0; pos < size;) {
      if (size - pos < 4) fail(at, "header field length cut off");
      const std::uint32_t length = u32(p + pos);
      pos += 4;
      if (length > size - pos) {
        fail(at, "header field of " + std::to_string(length) + " bytes runs past its header");
      }
      const std::string_view field(reinterpret_cast<const char*>(p + pos), length);
      const auto eq = field.find('=');
      if (eq == std::string_view::npos) fail(at, "header field without '='");
      fields.emplace(std::string(field.substr(0, eq)), std::string(field.substr(eq + 1)));
      pos += length;
    }
    return fields;
  }

  template <typename T>
  T field(const Fields& fields, const char* name, std::uint64_t at) const {
    const auto it = fields.find(name);
    if (it == fields.end() || it->second.size() != sizeof(T)) {
      fail(at, std::string("field '") + name + "' missing or not " + std::to_string(sizeof(T)) +
                   " bytes");
    }
    T v;
    std::memcpy(&v, it->second.data(), sizeof(T));
    return v;
  }

  // The record at `at` (int32 header_len, header, int32 data_len, data); returns the next's offset.
  std::uint64_t record(std::uint64_t at) {
    const std::uint32_t header_len = lengthAt(at, at, "record header");
    std::vector<std::uint8_t> header(header_len);
    read(at + 4, header.data(), header.size(), at);
    const Fields fields = parseFields(header.data(), header.size(), at);
    const std::uint64_t data_at = at + 4 + header_len + 4;
    const std::uint32_t data_len = lengthAt(data_at - 4, at, "record data");
    record_starts_.insert(at);
    const auto op = field<std::uint8_t>(fields, "op", at);
    switch (op) {
      case kBagHeader:
        bagHeader(fields, at);
        break;
      case kChunk:
        chunk(fields, at, data_at, data_len);
        break;
      case kIndexData:
        indexData(fields, at, data_at, data_len);
        break;
      case kConnection:
        connection(fields, at, data_at, data_len);
        break;
      case kChunkInfo:
        chunkInfo(fields, at, data_len);
        break;
      default:
        fail(at, "record of unknown op " + std::to_string(op));
    }
    return data_at + data_len;
  }

  void bagHeader(const Fields& fields, std::uint64_t at) {
    if (have_header_) fail(at, "a second bag header");
    have_header_ = true;
    index_pos_ = field<std::uint64_t>(fields, "index_pos", at);
    conn_count_ = field<std::int32_t>(fields, "conn_count", at);
    chunk_count_ = field<std::int32_t>(fields, "chunk_count", at);
  }

  void chunk(const Fields& fields, std::uint64_t at, std::uint64_t data_at,
             std::uint32_t data_len) {
    Chunk chunk;
    const auto compression = fields.find("compression");
    if (compression == fields.end()) fail(at, "chunk without 'compression'");
    chunk.compressed = compression->second != "none";
    chunk.size = field<std::uint32_t>(fields, "size", at);
    if (!chunk.compressed) {
      if (chunk.size != data_len) {
        fail(at, "uncompressed chunk of " + std::to_string(data_len) + " bytes declares size " +
                     std::to_string(chunk.size));
      }
      std::vector<std::uint8_t> data(data_len);
      read(data_at, data.data(), data.size(), at);
      chunk.record_starts = chunkRecords(data, data_at);
    }
    chunk_starts_.insert(at);
    current_chunk_ = std::move(chunk);  // its index data records follow it
  }

  // The records inside an uncompressed chunk (message data, connections): their offsets in it.
  std::set<std::uint32_t> chunkRecords(const std::vector<std::uint8_t>& data,
                                       std::uint64_t chunk_data_at) const {
    std::set<std::uint32_t> starts;
    for (std::size_t pos = 0; pos < data.size();) {
      const std::uint64_t at = chunk_data_at + pos;
      const std::size_t left = data.size() - pos;
      if (left < 4 || u32(data.data() + pos) > left - 4)
        fail(at, "record header runs past its chunk");
      const std::uint32_t header_len = u32(data.data() + pos);
      const Fields fields = parseFields(data.data() + pos + 4, header_len, at);
      const auto op = field<std::uint8_t>(fields, "op", at);
      if (op != kMessageData && op != kConnection) {
        fail(at, "record of op " + std::to_string(op) + " inside a chunk");
      }
      const std::size_t data_len_at = pos + 4 + header_len;
      const std::size_t data_left = data.size() - data_len_at;
      if (data_left < 4 || u32(data.data() + data_len_at) > data_left - 4) {
        fail(at, "record data runs past its chunk");
      }
      const std::uint32_t data_len = u32(data.data() + data_len_at);
      if (op == kConnection) parseFields(data.data() + data_len_at + 4, data_len, at);
      starts.insert(static_cast<std::uint32_t>(pos));
      pos = data_len_at + 4 + data_len;
    }
    return starts;
  }

  // Entries (uint32 sec, nsec, offset) of the messages of one connection in the chunk before.
  void indexData(const Fields& fields, std::uint64_t at, std::uint64_t data_at,
                 std::uint32_t data_len) {
    if (!current_chunk_) fail(at, "index data before any chunk");
    if (field<std::uint32_t>(fields, "ver", at) != 1)
      fail(at, "index data of a version other than 1");
    field<std::uint32_t>(fields, "conn", at);
    const auto count = field<std::uint32_t>(fields, "count", at);
    if (std::uint64_t{count} * 12 != data_len) {
      fail(at, "index data of " + std::to_string(count) + " entries in " +
                   std::to_string(data_len) + " bytes");
    }
    std::vector<std::uint8_t> data(data_len);
    read(data_at, data.data(), data.size(), at);
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint32_t offset = u32(data.data() + i * 12 + 8);
      const bool inside = current_chunk_->compressed
                              ? offset < current_chunk_->size
                              : current_chunk_->record_starts.count(offset) > 0;
      if (!inside) {
        fail(at, "index entry at chunk offset " + std::to_string(offset) +
                     " is not a record of its chunk");
      }
    }
  }

  // The connection's data is a header too (topic, type, md5sum, message_definition, ...).
  void connection(const Fields& fields, std::uint64_t at, std::uint64_t data_at,
                  std::uint32_t data_len) {
    field<std::uint32_t>(fields, "conn", at);
    std::vector<std::uint8_t> data(data_len);
    read(data_at, data.data(), data.size(), at);
    parseFields(data.data(), data.size(), at);
    if (have_header_ && at >= index_pos_) ++index_connections_;
  }

  void chunkInfo(const Fields& fields, std::uint64_t at, std::uint32_t data_len) {
    if (field<std::uint32_t>(fields, "ver", at) != 1)
      fail(at, "chunk info of a version other than 1");
    chunk_info_targets_.push_back(field<std::uint64_t>(fields, "chunk_pos", at));
    const auto count = field<std::uint32_t>(fields, "count", at);
    if (std::uint64_t{count} * 8 != data_len) {
      fail(at, "chunk info of " + std::to_string(count) + " connections in " +
                   std::to_string(data_len) + " bytes");
    }
    ++chunk_infos_;
  }

  // What rosbag_storage follows on open: index_pos, the records there, the chunk positions.
  void checkIndex() const {
    if (!have_header_) fail(kMagic.size(), "no bag header");
    if (index_pos_ == 0) {
      throw InputError(path_ +
                       ": not a complete ROS 1 bag (no index: an unfinished recording; "
                       "`rosbag reindex` repairs it)");
    }
    if (record_starts_.count(index_pos_) == 0) fail(index_pos_, "index_pos is not at a record");
    if (index_connections_ < conn_count_ || chunk_infos_ < chunk_count_) {
      fail(index_pos_, "the index has " + std::to_string(index_connections_) + " connections and " +
                           std::to_string(chunk_infos_) + " chunk infos, the bag header declares " +
                           std::to_string(conn_count_) + " and " + std::to_string(chunk_count_));
    }
    for (const auto target : chunk_info_targets_) {
      if (chunk_starts_.count(target) == 0)
        fail(target, "a chunk info points here, not at a chunk");
    }
  }

  const std::string& path_;
  std::ifstream in_;
  std::uint64_t file_size_ = 0;
  bool have_header_ = false;
  std::uint64_t index_pos_ = 0;
  std::int32_t conn_count_ = 0, chunk_count_ = 0;
  std::int32_t index_connections_ = 0, chunk_infos_ = 0;
  std::set<std::uint64_t> record_starts_;
  std::set<std::uint64_t> chunk_starts_;
  std::optional<Chunk> current_chunk_;
  std::vector<std::uint64_t> chunk_info_targets_;
};

}  // namespace

void checkRos1BagStructure(const std::string& path) { BagWalk(path).run(); }

}  // namespace sgraphs::input::ros
