// rosbag2 recordings in the sqlite3 storage (.db3): the cloud and odometry messages, by their
// recorded timestamp, as a MessageStream. Tables of rosbag2_storage_sqlite3:
//   topics(id, name, type, serialization_format, ...), messages(id, topic_id, timestamp, data)
// with data the CDR-serialised message. The path is the .db3 file, or a bag directory
// (metadata.yaml beside it) holding exactly one .db3.
//
// Opening checks: the file is a sqlite3 database with those tables, each wanted topic is there
// (the error lists those that are), its type is the ROS 2 type and its format cdr. Errors are
// InputError naming the file and topic.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "agent/input/ros/message_stream.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace sgraphs::input::ros {

class Db3Reader final : public MessageStream {
 public:
  Db3Reader(const std::string& path, TopicNames topics);

  std::optional<RosMessage> next() override;
  const std::string& name() const override { return path_; }
  double duration_s() const override { return duration_s_; }

 private:
  std::int64_t topicId(const std::string& topic, const char* type, const std::string& present);
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  TopicNames topics_;
  struct Close {
    void operator()(sqlite3* db) const;
    void operator()(sqlite3_stmt* statement) const;
  };
  // Members, so that both are released however the constructor ends (statement first).
  std::unique_ptr<sqlite3, Close> db_;
  std::unique_ptr<sqlite3_stmt, Close> messages_;
  std::int64_t cloud_id_ = -1, odometry_id_ = -1;
  double duration_s_ = 0.0;
};

// The .db3 of a path: the path itself when it is a file, else the one .db3 in the directory.
// Throws InputError when the directory holds none or several.
std::string db3File(const std::string& path);

}  // namespace sgraphs::input::ros
