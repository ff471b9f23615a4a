// MCAP recordings (https://mcap.dev/spec) of ROS 2 topics: the cloud and odometry messages, in
// the file's order, as a MessageStream.
//
// Read sequentially, one chunk decompressed at a time (compression "", "lz4" frame format,
// "zstd"); the index records are not needed and skipped. Messages come in file order, and by
// log time within a chunk; recordings whose chunks overlap in time are not reordered across
// chunks (RosSource reports a stamp that goes backwards on a topic).
//
// Opening checks the whole file's structure first: both magics, the Header, the Footer; the
// channels and schemas from the summary section, or, without a summary, from one pass over the
// data section. A topic that is not there (the error lists those that are), a channel that is not
// "cdr" or whose schema is not the topic's ROS 2 type, a truncated file or record, an unknown
// compression, a chunk whose CRC does not match: InputError naming the file (and topic).
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent/input/ros/message_stream.hpp"

namespace sgraphs::input::ros {

class McapReader final : public MessageStream {
 public:
  McapReader(const std::string& path, TopicNames topics);

  std::optional<RosMessage> next() override;
  const std::string& name() const override { return path_; }
  double duration_s() const override { return duration_s_; }

  struct Channel {
    std::string topic, message_encoding, schema_name;
  };
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }

 private:
  enum class Pass { kChannelsOnly, kMessages };
  struct Pending {
    std::uint64_t log_time = 0;
    std::uint16_t channel = 0;
    std::vector<std::uint8_t> data;
  };

  void readSummary(std::uint64_t summary_start, std::uint64_t summary_end);
  void checkTopics() const;
  // Reads one top-level record of the data section; false at DataEnd / Footer.
  bool readRecord(Pass pass);
  void readChunk(const std::vector<std::uint8_t>& content, Pass pass);
  // A record inside a chunk or the data section (Schema, Channel, Message); others are skipped.
  void handleRecord(std::uint8_t op, const std::uint8_t* data, std::size_t size, Pass pass,
                    std::vector<Pending>* out);
  void readAt(std::uint64_t offset, void* into, std::size_t size, const char* what);
  RosMessage decode(const Pending& message) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  TopicNames topics_;
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Closer> file_;  // closed however the constructor ends
  std::uint64_t file_size_ = 0;
  std::uint64_t data_start_ = 0;  // after the magic and the Header record
  std::uint64_t offset_ = 0;      // next top-level record
  double duration_s_ = 0.0;
  bool ended_ = false;
  std::map<std::uint16_t, std::string> schemas_;  // id -> name (ROS type)
  std::map<std::uint16_t, Channel> channels_;
  std::deque<Pending> pending_;
  std::uint64_t first_log_time_ = UINT64_MAX, last_log_time_ = 0;  // seen while scanning
};

}  // namespace sgraphs::input::ros
