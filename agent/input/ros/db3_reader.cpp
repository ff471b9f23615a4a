#include "agent/input/ros/db3_reader.hpp"

#include <sqlite3.h>

#include <filesystem>
#include <vector>

#include "agent/input/ros/cdr.hpp"
#include "agent/input/ros/input_error.hpp"

namespace sgraphs::input::ros {

namespace fs = std::filesystem;

std::string db3File(const std::string& path) {
  if (!fs::is_directory(path)) return path;
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(path)) {
    if (entry.is_regular_file() && entry.path().extension() == ".db3") found.push_back(entry.path().string());
  }
  if (found.size() == 1) return found.front();
  throw InputError(path + ": a rosbag2 directory needs exactly one .db3 file, found " + std::to_string(found.size()));
}

Db3Reader::Db3Reader(const std::string& path, TopicNames topics) : path_(db3File(path)), topics_(std::move(topics)) {
  if (!fs::is_regular_file(path_)) fail("no such file");
  sqlite3* db = nullptr;
  const int opened = sqlite3_open_v2(path_.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  db_.reset(db);
  if (opened != SQLITE_OK) fail(std::string("cannot open as sqlite3: ") + sqlite3_errmsg(db));

  sqlite3_stmt* list = nullptr;
  if (sqlite3_prepare_v2(db_.get(), "SELECT name, type FROM topics ORDER BY id", -1, &list, nullptr) != SQLITE_OK)
    fail(std::string("not a rosbag2 sqlite3 database (topics table: ") + sqlite3_errmsg(db_.get()) + ")");
  std::string present;
  while (sqlite3_step(list) == SQLITE_ROW) {
    const auto* name = reinterpret_cast<const char*>(sqlite3_column_text(list, 0));
    const auto* type = reinterpret_cast<const char*>(sqlite3_column_text(list, 1));
    present += (present.empty() ? "" : ", ") + std::string(name ? name : "") + " (" + (type ? type : "") + ")";
  }
  sqlite3_finalize(list);
  if (present.empty()) present = "none";

  cloud_id_ = topicId(topics_.cloud, kPointCloud2Ros2, present);
  if (!topics_.odometry.empty()) odometry_id_ = topicId(topics_.odometry, kOdometryRos2, present);

  sqlite3_stmt* span = nullptr;
  if (sqlite3_prepare_v2(db_.get(), "SELECT MIN(timestamp), MAX(timestamp) FROM messages", -1, &span, nullptr) != SQLITE_OK)
    fail(std::string("not a rosbag2 sqlite3 database (messages table: ") + sqlite3_errmsg(db_.get()) + ")");
  // In double: the span of two int64 stamps of a damaged file need not fit an int64.
  if (sqlite3_step(span) == SQLITE_ROW && sqlite3_column_type(span, 0) != SQLITE_NULL) {
    duration_s_ = (static_cast<double>(sqlite3_column_int64(span, 1)) -
                   static_cast<double>(sqlite3_column_int64(span, 0))) * 1e-9;
  }
  sqlite3_finalize(span);

  const char* sql = "SELECT topic_id, data FROM messages WHERE topic_id = ?1 OR topic_id = ?2 ORDER BY timestamp, id";
  sqlite3_stmt* messages = nullptr;
  const int prepared = sqlite3_prepare_v2(db_.get(), sql, -1, &messages, nullptr);
  messages_.reset(messages);
  if (prepared != SQLITE_OK) fail(std::string("cannot read the messages table: ") + sqlite3_errmsg(db_.get()));
  sqlite3_bind_int64(messages_.get(), 1, cloud_id_);
  sqlite3_bind_int64(messages_.get(), 2, odometry_id_);
}

void Db3Reader::Close::operator()(sqlite3* db) const { sqlite3_close(db); }
void Db3Reader::Close::operator()(sqlite3_stmt* statement) const { sqlite3_finalize(statement); }

void Db3Reader::fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

std::int64_t Db3Reader::topicId(const std::string& topic, const char* type, const std::string& present) {
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db_.get(), "SELECT id, type, serialization_format FROM topics WHERE name = ?1", -1, &q, nullptr) != SQLITE_OK)
    fail(std::string("cannot read the topics table: ") + sqlite3_errmsg(db_.get()));
  sqlite3_bind_text(q, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(q) != SQLITE_ROW) {
    sqlite3_finalize(q);
    fail("topic " + topic + " is not in the file; topics there: " + present);
  }
  const std::int64_t id = sqlite3_column_int64(q, 0);
  const auto* t = reinterpret_cast<const char*>(sqlite3_column_text(q, 1));
  const auto* f = reinterpret_cast<const char*>(sqlite3_column_text(q, 2));
  const std::string actual_type = t ? t : "", format = f ? f : "";
  sqlite3_finalize(q);
  if (actual_type != type) fail("topic " + topic + " has type '" + actual_type + "', expected " + type);
  if (format != "cdr") fail("topic " + topic + " has serialization_format '" + format + "', not cdr");
  return id;
}

std::optional<RosMessage> Db3Reader::next() {
  const int rc = sqlite3_step(messages_.get());
  if (rc == SQLITE_DONE) return std::nullopt;
  if (rc != SQLITE_ROW) fail(std::string("reading messages: ") + sqlite3_errmsg(db_.get()));
  const std::int64_t topic_id = sqlite3_column_int64(messages_.get(), 0);
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(messages_.get(), 1));
  const auto size = static_cast<std::size_t>(sqlite3_column_bytes(messages_.get(), 1));
  if (topic_id == cloud_id_) return decodePointCloud2Cdr(data, size, path_ + " topic " + topics_.cloud);
  return decodeOdometryCdr(data, size, path_ + " topic " + topics_.odometry);
}

}  // namespace sgraphs::input::ros
