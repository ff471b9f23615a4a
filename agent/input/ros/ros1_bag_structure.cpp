#include "agent/input/ros/ros1_bag_structure.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <string_view>
#include <vector>

#include "agent/input/ros/input_error.hpp"

namespace sgraphs::input::ros {
namespace {

constexpr std::string_view kMagic = "#ROSBAG V2.0\n";

enum Op : std::uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07
};

// One record's header fields, by name (values are raw bytes).
using Fields = std::map<std::string, std::string, std::less<>>;

class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
    throw InputError(path_ + ": not a readable ROS 1 bag (byte " + std::to_string(at) + ": " +
                     what + ")");
  }

  std::uint32_t u32(const std::uint8_t* p) const {
    std::uint32_t v;
    std::memcpy(&v, p, sizeof(v));
    return v;
  }

  // Header fields of `size` bytes at `p` (the record starts at file offset `at`).
  Fields parseFields(const std::uint8_t* p, std::size_t size, std::uint64_t at) const {
    Fields fields;
    std::size_t pos = 0;
    while (pos < size) {
      if (size - pos < 4) fail(at, "header field length cut off");
      const std::uint32_t length = u32(p + pos);
      pos += 4;
      if (length > size - pos)
        fail(at, "header field of " + std::to_string(length) + " bytes runs past its header");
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

  std::uint8_t op(const Fields& fields, std::uint64_t at) const {
    return field<std::uint8_t>(fields, "op", at);
  }

  // The records of an uncompressed chunk: their offsets in the chunk, for the index entries.
  std::set<std::uint32_t> checkChunkRecords(const std::vector<std::uint8_t>& data,
                                            std::uint64_t at) const {
    std::set<std::uint32_t> starts;
    std::size_t pos = 0;
    while (pos < data.size()) {
      const auto record_at = at + pos;
      if (data.size() - pos < 4) fail(record_at, "record in chunk cut off");
      const std::uint32_t header_len = u32(data.data() + pos);
      if (header_len > data.size() - pos - 4) fail(record_at, "record header runs past its chunk");
      const Fields fields = parseFields(data.data() + pos + 4, header_len, record_at);
      const std::uint8_t record_op = op(fields, record_at);
      if (record_op != kMessageData && record_op != kConnection) {
        fail(record_at, "record of op " + std::to_string(record_op) + " inside a chunk");
      }
      const std::size_t data_at = pos + 4 + header_len;
      if (data.size() - data_at < 4) fail(record_at, "record data length cut off");
      const std::uint32_t data_len = u32(data.data() + data_at);
      if (data_len > data.size() - data_at - 4) fail(record_at, "record data runs past its chunk");
      if (record_op == kConnection) parseFields(data.data() + data_at + 4, data_len, record_at);
      starts.insert(static_cast<std::uint32_t>(pos));
      pos = data_at + 4 + data_len;
    }
    return starts;
  }

  void run() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw InputError(path_ + ": not a readable ROS 1 bag (cannot open the file)");
    in.seekg(0, std::ios::end);
    const std::uint64_t file_size = static_cast<std::uint64_t>(in.tellg());
    in.seekg(0);
    std::string magic(kMagic.size(), '\0');
    in.read(magic.data(), static_cast<std::streamsize>(magic.size()));
    if (!in || magic != kMagic) fail(0, "does not start with '#ROSBAG V2.0'");

    struct Chunk {
      bool compressed = false;
      std::uint32_t size = 0;
      std::set<std::uint32_t> record_starts;  // uncompressed chunks only
    };
    std::map<std::uint64_t, Chunk> chunks;  // by file offset of the chunk record
    std::set<std::uint64_t> record_starts;
    std::vector<std::uint64_t> chunk_info_targets;
    std::uint64_t index_pos = 0;
    std::int32_t conn_count = 0, chunk_count = 0;
    std::int32_t connections_after_index = 0, chunk_infos = 0;
    bool have_header = false;
    const Chunk* last_chunk = nullptr;

    std::uint64_t at = kMagic.size();
    std::vector<std::uint8_t> header;
    std::vector<std::uint8_t> data;
    while (at < file_size) {
      const auto readU32 = [&](std::uint64_t where, const char* what) {
        std::uint8_t b[4];
        if (file_size - where < 4) fail(at, std::string(what) + " cut off at the end of the file");
        in.seekg(static_cast<std::streamoff>(where));
        in.read(reinterpret_cast<char*>(b), 4);
        if (!in) fail(at, "read error");
        return u32(b);
      };
      const std::uint32_t header_len = readU32(at, "record header length");
      if (header_len > file_size - at - 4)
        fail(at, "record header of " + std::to_string(header_len) +
                     " bytes runs past the end of the file");
      header.resize(header_len);
      in.read(reinterpret_cast<char*>(header.data()), header_len);
      const Fields fields = parseFields(header.data(), header.size(), at);
      const std::uint64_t data_at = at + 4 + header_len;
      const std::uint32_t data_len = readU32(data_at, "record data length");
      if (data_len > file_size - data_at - 4)
        fail(at,
             "record data of " + std::to_string(data_len) + " bytes runs past the end of the file");
      const std::uint64_t next = data_at + 4 + data_len;
      record_starts.insert(at);

      switch (op(fields, at)) {
        case kBagHeader:
          if (have_header) fail(at, "a second bag header");
          have_header = true;
          index_pos = field<std::uint64_t>(fields, "index_pos", at);
          conn_count = field<std::int32_t>(fields, "conn_count", at);
          chunk_count = field<std::int32_t>(fields, "chunk_count", at);
          break;
        case kChunk: {
          Chunk chunk;
          const auto compression_it = fields.find("compression");
          if (compression_it == fields.end()) fail(at, "chunk without 'compression'");
          chunk.compressed = compression_it->second != "none";
          chunk.size = field<std::uint32_t>(fields, "size", at);
          if (!chunk.compressed) {
            if (chunk.size != data_len)
              fail(at, "uncompressed chunk of " + std::to_string(data_len) +
                           " bytes declares size " + std::to_string(chunk.size));
            data.resize(data_len);
            in.read(reinterpret_cast<char*>(data.data()), data_len);
            if (!in) fail(at, "read error");
            chunk.record_starts = checkChunkRecords(data, data_at + 4);
          }
          last_chunk = &(chunks[at] = std::move(chunk));
          break;
        }
        case kIndexData: {
          if (last_chunk == nullptr) fail(at, "index data before any chunk");
          if (field<std::uint32_t>(fields, "ver", at) != 1)
            fail(at, "index data of a version other than 1");
          const auto count = field<std::uint32_t>(fields, "count", at);
          field<std::uint32_t>(fields, "conn", at);
          if (std::uint64_t{count} * 12 != data_len)
            fail(at, "index data of " + std::to_string(count) + " entries in " +
                         std::to_string(data_len) + " bytes");
          data.resize(data_len);
          in.read(reinterpret_cast<char*>(data.data()), data_len);
          if (!in) fail(at, "read error");
          for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t offset =
                u32(data.data() + i * 12 + 8);  // entry: uint32 sec, nsec, offset
            const bool inside = last_chunk->compressed
                                    ? offset < last_chunk->size
                                    : last_chunk->record_starts.count(offset) > 0;
            if (!inside)
              fail(at, "index entry at chunk offset " + std::to_string(offset) +
                           " is not a record of its chunk");
          }
          break;
        }
        case kConnection:
          field<std::uint32_t>(fields, "conn", at);
          data.resize(data_len);  // the connection's topic, type, md5sum, ...: header fields too
          in.read(reinterpret_cast<char*>(data.data()), data_len);
          if (!in) fail(at, "read error");
          parseFields(data.data(), data.size(), at);
          if (at >= index_pos) ++connections_after_index;
          break;
        case kChunkInfo: {
          if (field<std::uint32_t>(fields, "ver", at) != 1)
            fail(at, "chunk info of a version other than 1");
          chunk_info_targets.push_back(field<std::uint64_t>(fields, "chunk_pos", at));
          const auto count = field<std::uint32_t>(fields, "count", at);
          if (std::uint64_t{count} * 8 != data_len)
            fail(at, "chunk info of " + std::to_string(count) + " connections in " +
                         std::to_string(data_len) + " bytes");
          ++chunk_infos;
          break;
        }
        default:
          fail(at, "record of unknown op " + std::to_string(op(fields, at)));
      }
      at = next;
    }

    if (!have_header) fail(kMagic.size(), "no bag header");
    if (index_pos == 0) {
      throw InputError(path_ +
                       ": not a complete ROS 1 bag (no index: an unfinished recording; "
                       "`rosbag reindex` repairs it)");
    }
    if (record_starts.count(index_pos) == 0)
      fail(index_pos, "the bag header's index_pos is not a record");
    if (connections_after_index < conn_count || chunk_infos < chunk_count) {
      fail(index_pos, "the index has " + std::to_string(connections_after_index) +
                          " connections and " + std::to_string(chunk_infos) +
                          " chunk infos, the bag header declares " + std::to_string(conn_count) +
                          " and " + std::to_string(chunk_count));
    }
    for (const auto target : chunk_info_targets) {
      if (chunks.count(target) == 0) fail(target, "a chunk info points here, which is not a chunk");
    }
  }

 private:
  const std::string& path_;
};

}  // namespace

void checkRos1BagStructure(const std::string& path) { Checker(path).run(); }

}  // namespace sgraphs::input::ros
