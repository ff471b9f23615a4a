// McapReader and Db3Reader on small recordings made here: messages in order, all three MCAP
// compressions, and each broken recording an InputError naming the file (and the topic).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "agent/input/ros/db3_reader.hpp"
#include "agent/input/ros/input_error.hpp"
#include "agent/input/ros/mcap_reader.hpp"
#include "agent/input/ros/recording.hpp"
#include "test/input/ros_fixtures.hpp"

namespace sgraphs::input::ros {
namespace {

namespace fs = std::filesystem;

const TopicNames kTopics{"/points", "/odom"};

class Dir : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests: "Name/0"
    dir_ = fs::temp_directory_path() / ("sgraphs-rec-" + std::to_string(::getpid()) + "-" + name);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// Two chunks: odometry at 0, 0.1, 0.2 s and clouds at 0.05, 0.15 s (the second chunk's messages
// written out of log-time order).
test::Bytes twoChunks(const std::string& compression) {
  test::McapFile f;
  f.channel(1, "/points", kPointCloud2Ros2);
  f.channel(2, "/odom", kOdometryRos2);
  f.channel(3, "/imu", "sensor_msgs/msg/Imu");
  const auto ns = [](double s) { return static_cast<std::uint64_t>(std::llround(s * 1e9)); };
  f.message(2, ns(0.0), test::serialise(test::odometryAt(0.0, {0, 0, 0}, 0)));
  f.message(1, ns(0.05), test::serialise(test::xyzCloud({{1, 2, 3}}, 0.05)));
  f.message(3, ns(0.06), {1, 2, 3});
  f.chunk(compression);
  f.message(2, ns(0.2), test::serialise(test::odometryAt(0.2, {2, 0, 0}, 0)));
  f.message(1, ns(0.15), test::serialise(test::xyzCloud({{4, 5, 6}}, 0.15)));
  f.message(2, ns(0.1), test::serialise(test::odometryAt(0.1, {1, 0, 0}, 0)));
  f.chunk(compression);
  return f.finish();
}

std::vector<double> stamps(MessageStream& s) {
  std::vector<double> out;
  while (auto m = s.next()) {
    out.push_back(std::visit([](const auto& msg) { return msg.header.stamp.seconds(); }, *m));
  }
  return out;
}

class Compressions : public Dir, public ::testing::WithParamInterface<std::string> {};

TEST_P(Compressions, McapMessagesInLogTimeOrderWithinChunks) {
  test::writeFile(path("r.mcap"), twoChunks(GetParam()));
  McapReader reader(path("r.mcap"), kTopics);
  EXPECT_NEAR(reader.duration_s(), 0.2, 1e-9);
  const auto got = stamps(reader);
  ASSERT_EQ(got.size(), 5u);
  const double expected[] = {0.0, 0.05, 0.1, 0.15, 0.2};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(got[i], expected[i], 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Mcap, Compressions, ::testing::Values("", "lz4", "zstd"),
                         [](const auto& info) { return info.param.empty() ? std::string("none") : info.param; });

void expectError(const std::function<void()>& f, const std::vector<std::string>& words) {
  try {
    f();
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
  }
}

TEST_F(Dir, BrokenMcapFilesAreInputErrors) {
  const test::Bytes good = twoChunks("lz4");
  test::writeFile(path("cut.mcap"), test::Bytes(good.begin(), good.begin() + good.size() / 2));
  expectError([&] { McapReader(path("cut.mcap"), kTopics); }, {"cut.mcap", "truncated"});

  test::Bytes bad_magic = good;
  bad_magic[1] = 'X';
  test::writeFile(path("magic.mcap"), bad_magic);
  expectError([&] { McapReader(path("magic.mcap"), kTopics); }, {"magic.mcap", "bad magic"});

  test::writeFile(path("lz5.mcap"), twoChunks("lz5"));
  expectError([&] { McapReader(path("lz5.mcap"), kTopics); }, {"lz5.mcap", "unknown chunk compression 'lz5'"});

  test::writeFile(path("ok.mcap"), good);
  expectError([&] { McapReader(path("ok.mcap"), {"/velodyne_points", "/odom"}); },
              {"ok.mcap", "topic /velodyne_points is not in the file", "/points (sensor_msgs/msg/PointCloud2)",
               "/imu (sensor_msgs/msg/Imu)"});
  expectError([&] { McapReader(path("ok.mcap"), {"/imu", "/odom"}); },
              {"ok.mcap", "topic /imu has schema 'sensor_msgs/msg/Imu', expected sensor_msgs/msg/PointCloud2"});

  // A record inside the data section whose length runs past the end of the file.
  test::Bytes long_record = good;
  const std::size_t first_record = 8 + 9 + (long_record[9]);  // after magic and the Header record
  long_record[first_record + 8] = 0x7F;
  test::writeFile(path("long.mcap"), long_record);
  expectError([&] { McapReader(path("long.mcap"), kTopics); }, {"long.mcap", "truncated record"});

  expectError([&] { openRecording(path("nothing.mcap"), kTopics); }, {"nothing.mcap", "no such recording"});
}

// Every truncation and every single-byte corruption of a small file: an InputError or a
// readable file, never a crash (the decoders' bounds checks, seen through the reader).
TEST_F(Dir, McapCorruptionsNeverCrash) {
  // Thousands of small files: in memory where the system has a tmpfs.
  const fs::path dir = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") / dir_.filename() : dir_;
  fs::create_directories(dir);
  const auto path = [&](const std::string& name) { return (dir / name).string(); };
  for (const std::string compression : {"", "lz4", "zstd"}) {
    const test::Bytes good = twoChunks(compression);
    for (std::size_t k = 0; k < good.size(); ++k) {
      test::Bytes bad = good;
      bad[k] ^= 0xA5;
      test::writeFile(path("bad.mcap"), bad);
      try {
        McapReader reader(path("bad.mcap"), kTopics);
        while (reader.next()) {}
      } catch (const InputError&) {
      }
      test::writeFile(path("cut.mcap"), test::Bytes(good.begin(), good.begin() + k));
      EXPECT_THROW(McapReader(path("cut.mcap"), kTopics), InputError) << k << " bytes";
    }
  }
  fs::remove_all(dir);
}

TEST_F(Dir, McapOdometryTopicNotReadWhenEmpty) {
  test::writeFile(path("r.mcap"), twoChunks("zstd"));
  McapReader reader(path("r.mcap"), {"/points", ""});
  EXPECT_EQ(stamps(reader).size(), 2u);
}

// A rosbag2 sqlite3 file in the rosbag2_storage_sqlite3 schema, messages inserted out of order.
void writeDb3(const std::string& file, const std::string& cloud_type = kPointCloud2Ros2) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  const std::string sql =
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
      "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
      "data BLOB NOT NULL);"
      "INSERT INTO topics VALUES (1, '/points', '" + cloud_type + "', 'cdr', '');"
      "INSERT INTO topics VALUES (2, '/odom', 'nav_msgs/msg/Odometry', 'cdr', '');"
      "INSERT INTO topics VALUES (3, '/tf', 'tf2_msgs/msg/TFMessage', 'cdr', '');";
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES (?, ?, ?)", -1, &insert, nullptr);
  const auto add = [&](int topic, double s, const test::Bytes& data) {
    sqlite3_bind_int(insert, 1, topic);
    sqlite3_bind_int64(insert, 2, std::llround(s * 1e9));
    sqlite3_bind_blob(insert, 3, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
    sqlite3_step(insert);
    sqlite3_reset(insert);
  };
  add(2, 0.1, test::serialise(test::odometryAt(0.1, {1, 0, 0}, 0)));
  add(2, 0.0, test::serialise(test::odometryAt(0.0, {0, 0, 0}, 0)));
  add(1, 0.05, test::serialise(test::xyzCloud({{1, 2, 3}}, 0.05)));
  add(3, 0.07, {1, 2});
  sqlite3_finalize(insert);
  sqlite3_close(db);
}

TEST_F(Dir, Db3MessagesByTimestampFromFileOrDirectory) {
  fs::create_directories(dir_ / "bag");
  writeDb3(path("bag/bag_0.db3"));
  { std::ofstream(path("bag/metadata.yaml")) << "rosbag2_bagfile_information: {}\n"; }
  for (const auto& p : {path("bag/bag_0.db3"), path("bag")}) {
    auto stream = openRecording(p, kTopics);
    EXPECT_NEAR(stream->duration_s(), 0.1, 1e-9);
    const auto got = stamps(*stream);
    ASSERT_EQ(got.size(), 3u);
    EXPECT_NEAR(got[0], 0.0, 1e-9);
    EXPECT_NEAR(got[1], 0.05, 1e-9);
    EXPECT_NEAR(got[2], 0.1, 1e-9);
  }
}

// A file the fuzzer made (fuzz/regressions/fuzz_ros2_db3; its first byte is the target's mode):
// stamps from -7.6e18 to 1.7e18 ns, whose span does not fit an int64. The duration is taken in
// double, so it is the true span, not a wrapped negative one.
TEST_F(Dir, Db3StampsWhoseSpanOverflowsAnInt64) {
  std::ifstream in(std::string(SGRAPHS_SOURCE_DIR) + "/fuzz/regressions/fuzz_ros2_db3/timestamp_span_overflow",
                   std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1u);
  { std::ofstream(path("span.db3"), std::ios::binary) << bytes.substr(1); }
  Db3Reader reader(path("span.db3"), kTopics);
  EXPECT_NEAR(reader.duration_s(), (1700000000200000000.0 + 7559400833673739776.0) * 1e-9, 1.0);
}

TEST_F(Dir, BrokenDb3FilesAreInputErrors) {
  writeDb3(path("r.db3"));
  expectError([&] { Db3Reader(path("r.db3"), {"/scan", "/odom"}); },
              {"r.db3", "topic /scan is not in the file", "/tf (tf2_msgs/msg/TFMessage)"});
  writeDb3(path("ros1.db3"), "sensor_msgs/PointCloud2");
  expectError([&] { Db3Reader(path("ros1.db3"), kTopics); },
              {"ros1.db3", "topic /points has type 'sensor_msgs/PointCloud2', expected sensor_msgs/msg/PointCloud2"});
  { std::ofstream(path("text.db3")) << "not a database at all, just some text that is long enough\n"; }
  expectError([&] { Db3Reader(path("text.db3"), kTopics); }, {"text.db3"});
  fs::create_directories(dir_ / "empty");
  expectError([&] { openRecording(path("empty"), kTopics); }, {"empty", "exactly one .db3 file, found 0"});
}

std::size_t openDescriptors() {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator("/proc/self/fd"), fs::directory_iterator()));
}

TEST_F(Dir, ReadersThatFailToOpenReleaseTheirFiles) {
  test::writeFile(path("lz5.mcap"), twoChunks("lz5"));
  writeDb3(path("r.db3"));
  const std::size_t before = openDescriptors();
  for (int k = 0; k < 20; ++k) {
    EXPECT_THROW(McapReader(path("lz5.mcap"), kTopics), InputError);
    EXPECT_THROW(Db3Reader(path("r.db3"), {"/scan", "/odom"}), InputError);
  }
  EXPECT_EQ(openDescriptors(), before);
}

}  // namespace
}  // namespace sgraphs::input::ros
