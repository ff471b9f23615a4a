#include "agent/input/ros/mcap_reader.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>

#include "agent/input/ros/cdr.hpp"
#include "agent/input/ros/input_error.hpp"
#include "common/crc32.hpp"
#include "common/mcap_format.hpp"

namespace sgraphs::input::ros {

namespace {

using namespace sgraphs::mcap;

constexpr std::size_t kFooterRecord = kRecordPrefix + 20;  // summary_start, offset_start, crc
// Larger chunks are refused rather than allocated (a corrupt length must not exhaust memory).
constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{1} << 31;


// A bounds-checked little-endian cursor over one record's content.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, std::size_t size, const std::string& where)
      : data_(data), size_(size), where_(where) {}

  template <typename T>
  T read() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, data_ + pos_, sizeof(T));  // MCAP is little-endian, as the host
    pos_ += sizeof(T);
    return value;
  }
  std::string string() {
    const auto n = read<std::uint32_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  void skipPrefixed32() { skip(read<std::uint32_t>()); }
  void skip(std::uint64_t n) {
    need(n);
    pos_ += n;
  }
  const std::uint8_t* here() const { return data_ + pos_; }
  std::size_t left() const { return size_ - pos_; }

 private:
  void need(std::uint64_t n) const {
    if (n > size_ - pos_) throw InputError(where_ + " is truncated (" + std::to_string(n) + " bytes needed, " +
                                           std::to_string(size_ - pos_) + " left)");
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  const std::string& where_;
};

// The output grows as the decoder fills it, up to the size the chunk declares: a corrupt size
// costs no more memory than the data really holds.
class GrowingOutput {
 public:
  explicit GrowingOutput(std::size_t declared, std::size_t compressed)
      : declared_(declared), data_(std::min(declared, std::max<std::size_t>(compressed * 4, 1 << 20))) {}
  std::uint8_t* free() { return data_.data() + used_; }
  std::size_t room() {
    if (used_ == data_.size() && data_.size() < declared_) data_.resize(std::min(declared_, 2 * data_.size()));
    return data_.size() - used_;
  }
  void produced(std::size_t n) { used_ += n; }
  std::size_t used() const { return used_; }
  std::vector<std::uint8_t> take() {
    data_.resize(used_);
    return std::move(data_);
  }

 private:
  std::size_t declared_;
  std::vector<std::uint8_t> data_;
  std::size_t used_ = 0;
};

std::vector<std::uint8_t> decompressLz4(const std::uint8_t* in, std::size_t size, std::size_t out_size,
                                        const std::string& where) {
  GrowingOutput out(out_size, size);
  LZ4F_dctx* ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)))
    throw InputError(where + ": cannot create an lz4 decompression context");
  std::size_t in_pos = 0, ret = 1;
  while (ret != 0) {
    std::size_t in_n = size - in_pos, out_n = out.room();
    ret = LZ4F_decompress(ctx, out.free(), &out_n, in + in_pos, &in_n, nullptr);
    if (LZ4F_isError(ret)) {
      LZ4F_freeDecompressionContext(ctx);
      throw InputError(where + ": lz4: " + LZ4F_getErrorName(ret));
    }
    in_pos += in_n;
    out.produced(out_n);
    if (in_n == 0 && out_n == 0) break;  // input used up, or output full
  }
  LZ4F_freeDecompressionContext(ctx);
  if (ret != 0 || out.used() != out_size) {
    throw InputError(where + ": lz4 data ends early or has the wrong size (" + std::to_string(out.used()) +
                     " of " + std::to_string(out_size) + " bytes)");
  }
  return out.take();
}

std::vector<std::uint8_t> decompressZstd(const std::uint8_t* in, std::size_t size, std::size_t out_size,
                                         const std::string& where) {
  GrowingOutput out(out_size, size);
  ZSTD_DCtx* ctx = ZSTD_createDCtx();
  if (!ctx) throw InputError(where + ": cannot create a zstd decompression context");
  ZSTD_inBuffer input{in, size, 0};
  std::size_t ret = 1;
  while (ret != 0) {
    ZSTD_outBuffer output{out.free(), out.room(), 0};
    ret = ZSTD_decompressStream(ctx, &output, &input);
    if (ZSTD_isError(ret)) {
      ZSTD_freeDCtx(ctx);
      throw InputError(where + ": zstd: " + ZSTD_getErrorName(ret));
    }
    out.produced(output.pos);
    if (output.pos == 0 && (input.pos == input.size || output.size == 0)) break;
  }
  ZSTD_freeDCtx(ctx);
  if (ret != 0 || out.used() != out_size) {
    throw InputError(where + ": zstd data ends early or has the wrong size (" + std::to_string(out.used()) +
                     " of " + std::to_string(out_size) + " bytes)");
  }
  return out.take();
}

}  // namespace

McapReader::McapReader(const std::string& path, TopicNames topics) : path_(path), topics_(std::move(topics)) {
  file_.reset(std::fopen(path.c_str(), "rb"));
  if (!file_) throw InputError(path + ": cannot open: " + std::strerror(errno));
  std::fseek(file_.get(), 0, SEEK_END);
  file_size_ = static_cast<std::uint64_t>(std::ftell(file_.get()));
  if (file_size_ < 2 * sizeof(kMagic) + kFooterRecord) fail("too short for an MCAP file (" + std::to_string(file_size_) + " bytes)");

  std::uint8_t magic[8];
  readAt(0, magic, sizeof(magic), "the leading magic");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) fail("bad magic: not an MCAP file");
  readAt(file_size_ - sizeof(kMagic), magic, sizeof(magic), "the trailing magic");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0)
    fail("truncated: does not end with the MCAP footer and magic");

  std::uint8_t prefix[kRecordPrefix];
  readAt(sizeof(kMagic), prefix, kRecordPrefix, "the Header record");
  std::uint64_t header_length = 0;
  std::memcpy(&header_length, prefix + 1, 8);
  if (prefix[0] != kHeader) fail("the first record is not a Header (opcode " + std::to_string(prefix[0]) + ")");
  if (header_length > file_size_) fail("truncated Header record");
  data_start_ = sizeof(kMagic) + kRecordPrefix + header_length;

  const std::uint64_t footer_at = file_size_ - sizeof(kMagic) - kFooterRecord;
  std::uint8_t footer[kFooterRecord];
  readAt(footer_at, footer, kFooterRecord, "the Footer record");
  if (footer[0] != kFooter) fail("truncated: no Footer record before the trailing magic");
  std::uint64_t summary_start = 0, summary_offset_start = 0;
  std::memcpy(&summary_start, footer + kRecordPrefix, 8);
  std::memcpy(&summary_offset_start, footer + kRecordPrefix + 8, 8);

  if (summary_start != 0) {
    const std::uint64_t end = summary_offset_start != 0 ? summary_offset_start : footer_at;
    if (summary_start < data_start_ || end > footer_at || summary_start > end) fail("bad summary offsets in the Footer");
    readSummary(summary_start, end);
  }
  if (channels_.empty()) {
    // No summary: one pass over the data section for the channels and the time span.
    offset_ = data_start_;
    while (readRecord(Pass::kChannelsOnly)) {}
  }
  if (duration_s_ == 0.0 && last_log_time_ > first_log_time_)
    duration_s_ = static_cast<double>(last_log_time_ - first_log_time_) * 1e-9;
  checkTopics();
  offset_ = data_start_;
  ended_ = false;
}

void McapReader::fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

void McapReader::readAt(std::uint64_t offset, void* into, std::size_t size, const char* what) {
  if (size > file_size_ || offset > file_size_ - size) fail(std::string("truncated at ") + what);
  if (std::fseek(file_.get(), static_cast<long>(offset), SEEK_SET) != 0 || std::fread(into, 1, size, file_.get()) != size)
    fail(std::string("cannot read ") + what);
}

void McapReader::readSummary(std::uint64_t start, std::uint64_t end) {
  std::vector<std::uint8_t> summary(end - start);
  readAt(start, summary.data(), summary.size(), "the summary section");
  const std::string where = path_ + ": summary section";
  Cursor c(summary.data(), summary.size(), where);
  while (c.left() > 0) {
    const auto op = c.read<std::uint8_t>();
    const auto length = c.read<std::uint64_t>();
    const std::uint8_t* content = c.here();
    c.skip(length);
    if (op == kStatistics) {
      Cursor s(content, length, where);
      s.skip(8 + 2 + 4 + 4 + 4 + 4);
      const auto start_time = s.read<std::uint64_t>();
      const auto end_time = s.read<std::uint64_t>();
      if (end_time > start_time) duration_s_ = static_cast<double>(end_time - start_time) * 1e-9;
    } else {
      handleRecord(op, content, length, Pass::kChannelsOnly, nullptr);
    }
  }
}

void McapReader::checkTopics() const {
  std::string present;
  for (const auto& [id, ch] : channels_) present += (present.empty() ? "" : ", ") + ch.topic + " (" + ch.schema_name + ")";
  if (present.empty()) present = "none";
  const std::pair<const std::string*, const char*> wanted[] = {{&topics_.cloud, kPointCloud2Ros2},
                                                               {&topics_.odometry, kOdometryRos2}};
  for (const auto& [topic, type] : wanted) {
    if (topic->empty()) continue;
    bool found = false;
    for (const auto& [id, ch] : channels_) {
      if (ch.topic != *topic) continue;
      found = true;
      if (ch.message_encoding != "cdr")
        fail("topic " + *topic + " has message encoding '" + ch.message_encoding + "', not cdr");
      if (ch.schema_name != type)
        fail("topic " + *topic + " has schema '" + ch.schema_name + "', expected " + type);
    }
    if (!found) fail("topic " + *topic + " is not in the file; topics there: " + present);
  }
}

bool McapReader::readRecord(Pass pass) {
  if (ended_) return false;
  std::uint8_t prefix[kRecordPrefix];
  if (offset_ + kRecordPrefix > file_size_ - sizeof(kMagic)) fail("truncated: the data section has no DataEnd record");
  readAt(offset_, prefix, kRecordPrefix, "a record");
  const std::uint8_t op = prefix[0];
  std::uint64_t length = 0;
  std::memcpy(&length, prefix + 1, 8);
  const std::uint64_t content_at = offset_ + kRecordPrefix;
  if (length > file_size_ - sizeof(kMagic) - content_at)
    fail("truncated record (opcode " + std::to_string(op) + " at byte " + std::to_string(offset_) + " claims " +
         std::to_string(length) + " bytes)");
  offset_ = content_at + length;
  if (op == kDataEnd || op == kFooter) {
    ended_ = true;
    return false;
  }
  if (op != kChunk && op != kMessage && op != kSchema && op != kChannel) return true;
  if (length > kMaxRecordBytes) fail("record of " + std::to_string(length) + " bytes is larger than supported");
  std::vector<std::uint8_t> content(length);
  readAt(content_at, content.data(), content.size(), "a record");
  if (op == kChunk) {
    readChunk(content, pass);
  } else {
    std::vector<Pending> messages;
    handleRecord(op, content.data(), content.size(), pass, &messages);
    for (auto& m : messages) pending_.push_back(std::move(m));
  }
  return true;
}

void McapReader::readChunk(const std::vector<std::uint8_t>& content, Pass pass) {
  const std::string where = path_ + ": chunk";
  Cursor c(content.data(), content.size(), where);
  const auto start_time = c.read<std::uint64_t>();
  const auto end_time = c.read<std::uint64_t>();
  const auto uncompressed_size = c.read<std::uint64_t>();
  const auto uncompressed_crc = c.read<std::uint32_t>();
  const std::string compression = c.string();
  const auto records_size = c.read<std::uint64_t>();
  if (records_size > c.left()) throw InputError(where + " is truncated (records claim " + std::to_string(records_size) + " bytes)");
  if (uncompressed_size > kMaxRecordBytes) fail("chunk of " + std::to_string(uncompressed_size) + " bytes uncompressed is larger than supported");
  first_log_time_ = std::min(first_log_time_, start_time);
  last_log_time_ = std::max(last_log_time_, end_time);

  std::vector<std::uint8_t> records;
  if (compression.empty()) {
    if (records_size != uncompressed_size) fail("uncompressed chunk of " + std::to_string(records_size) + " bytes declares " + std::to_string(uncompressed_size));
    records.assign(c.here(), c.here() + records_size);
  } else if (compression == "lz4") {
    records = decompressLz4(c.here(), records_size, uncompressed_size, where);
  } else if (compression == "zstd") {
    records = decompressZstd(c.here(), records_size, uncompressed_size, where);
  } else {
    fail("unknown chunk compression '" + compression + "' (supported: none, lz4, zstd)");
  }
  if (uncompressed_crc != 0 && crc32(records.data(), records.size()) != uncompressed_crc) fail("chunk CRC mismatch");

  std::vector<Pending> messages;
  Cursor r(records.data(), records.size(), where);
  while (r.left() > 0) {
    const auto op = r.read<std::uint8_t>();
    const auto length = r.read<std::uint64_t>();
    const std::uint8_t* record = r.here();
    r.skip(length);
    handleRecord(op, record, length, pass, &messages);
  }
  std::stable_sort(messages.begin(), messages.end(),
                   [](const Pending& a, const Pending& b) { return a.log_time < b.log_time; });
  for (auto& m : messages) pending_.push_back(std::move(m));
}

void McapReader::handleRecord(std::uint8_t op, const std::uint8_t* data, std::size_t size, Pass pass,
                              std::vector<Pending>* out) {
  const std::string where = path_ + ": record " + std::to_string(op);
  Cursor c(data, size, where);
  if (op == kSchema) {
    const auto id = c.read<std::uint16_t>();
    schemas_[id] = c.string();
  } else if (op == kChannel) {
    const auto id = c.read<std::uint16_t>();
    const auto schema_id = c.read<std::uint16_t>();
    Channel ch;
    ch.topic = c.string();
    ch.message_encoding = c.string();
    if (schema_id != 0) {
      const auto s = schemas_.find(schema_id);
      if (s == schemas_.end()) fail("channel " + ch.topic + " refers to schema " + std::to_string(schema_id) + " before it is defined");
      ch.schema_name = s->second;
    }
    channels_[id] = ch;
  } else if (op == kMessage) {
    const auto channel = c.read<std::uint16_t>();
    c.skip(4);  // sequence
    const auto log_time = c.read<std::uint64_t>();
    c.skip(8);  // publish_time
    first_log_time_ = std::min(first_log_time_, log_time);
    last_log_time_ = std::max(last_log_time_, log_time);
    if (pass != Pass::kMessages || !out) return;
    const auto ch = channels_.find(channel);
    if (ch == channels_.end()) fail("message on channel " + std::to_string(channel) + " before its Channel record");
    const std::string& topic = ch->second.topic;
    if (topic != topics_.cloud && (topics_.odometry.empty() || topic != topics_.odometry)) return;
    out->push_back({log_time, channel, std::vector<std::uint8_t>(c.here(), c.here() + c.left())});
  }
}

RosMessage McapReader::decode(const Pending& m) const {
  const Channel& ch = channels_.at(m.channel);
  const std::string where = path_ + " topic " + ch.topic;
  if (ch.topic == topics_.cloud) return decodePointCloud2Cdr(m.data.data(), m.data.size(), where);
  return decodeOdometryCdr(m.data.data(), m.data.size(), where);
}

std::optional<RosMessage> McapReader::next() {
  while (pending_.empty()) {
    if (!readRecord(Pass::kMessages)) return std::nullopt;
  }
  Pending m = std::move(pending_.front());
  pending_.pop_front();
  return decode(m);
}

}  // namespace sgraphs::input::ros
