// McapWriter: files read back by the project's McapReader (every message, its time and channel),
// and walked record by record from the spec (every summary offset, index, length and CRC); a
// writer killed mid-run leaves its finished chunks readable; bad use is an error naming the file.
#include "common/viz/mcap_writer.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "agent/input/ros/input_error.hpp"
#include "agent/input/ros/mcap_reader.hpp"
#include "common/crc32.hpp"
#include "test/input/ros_fixtures.hpp"
#include "test/viz/mcap_walk.hpp"

namespace sgraphs::viz {

// Test names and failures print the compression by name.
void PrintTo(McapWriterOptions::Compression c, std::ostream* os) {
  *os << (c == McapWriterOptions::Compression::kZstd ? "zstd" : "none");
}

namespace {

namespace fs = std::filesystem;
using input::ros::McapReader;
using Compression = McapWriterOptions::Compression;

constexpr int kSteps = 20;  // odometry and a cloud per step, a scene every 4th
constexpr std::uint64_t kStepNs = 100'000'000;
constexpr std::uint64_t kCloudDelayNs = 50'000'000;

std::string bytesOf(const test::Bytes& b) { return std::string(b.begin(), b.end()); }

class McapWriterTest : public ::testing::TestWithParam<Compression> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sgraphs-mcap-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    path_ = (dir_ / "w.mcap").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Three channels (two ROS 2 in CDR, one JSON) in chunks of about 512 bytes: one chunk per
  // few messages. Returns the number of messages per topic.
  std::map<std::string, int> writeSample() {
    McapWriterOptions options;
    options.compression = GetParam();
    options.chunk_bytes = 512;
    McapWriter w(path_, options);
    const auto cloud_schema = w.addSchema(input::ros::kPointCloud2Ros2, "ros2msg", "");
    const auto odom_schema = w.addSchema(input::ros::kOdometryRos2, "ros2msg", "");
    const auto scene_schema =
        w.addSchema("foxglove.SceneUpdate", "jsonschema", R"({"type":"object"})");
    const auto points = w.addChannel(cloud_schema, "/points", "cdr");
    const auto odom = w.addChannel(odom_schema, "/odom", "cdr");
    const auto scene = w.addChannel(scene_schema, "/a/map/scene", "json", {{"agent", "a"}});
    std::map<std::string, int> counts;
    for (int k = 0; k < kSteps; ++k) {
      const std::uint64_t t = k * kStepNs;
      w.write(odom, t, bytesOf(test::serialise(test::odometryAt(t * 1e-9, {double(k), 0, 0}, 0))));
      ++counts["/odom"];
      w.write(points, t + kCloudDelayNs,
              bytesOf(test::serialise(
                  test::xyzCloud({{float(k), 2.0f * k, 3}}, (t + kCloudDelayNs) * 1e-9))));
      ++counts["/points"];
      if (k % 4 == 0) {
        w.write(scene, t, "{\"k\":" + std::to_string(k) + "}");
        ++counts["/a/map/scene"];
      }
    }
    w.close();
    EXPECT_GE(w.stats().chunks, 5u);
    EXPECT_EQ(w.stats().bytes, fs::file_size(path_));
    return counts;
  }

  fs::path dir_;
  std::string path_;
};

TEST(Crc32, KnownValueAndPiecesEqualOneCall) {
  const std::string text = "123456789";
  EXPECT_EQ(crc32(text.data(), text.size()), 0xCBF43926u);
  Crc32 pieces;
  pieces.update(text.data(), 4);
  pieces.update(text.data() + 4, text.size() - 4);
  EXPECT_EQ(pieces.value(), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
}

TEST_P(McapWriterTest, ProjectReaderGetsEveryMessageWithItsTimeAndChannel) {
  writeSample();
  McapReader reader(path_, {"/points", "/odom"});
  // Channels and the time span come from the summary (Channel and Statistics records).
  std::map<std::string, std::pair<std::string, std::string>> channels;
  for (const auto& [id, ch] : reader.channels())
    channels[ch.topic] = {ch.message_encoding, ch.schema_name};
  ASSERT_EQ(channels.size(), 3u);
  EXPECT_EQ(channels["/points"],
            std::make_pair(std::string("cdr"), std::string(input::ros::kPointCloud2Ros2)));
  EXPECT_EQ(channels["/odom"],
            std::make_pair(std::string("cdr"), std::string(input::ros::kOdometryRos2)));
  EXPECT_EQ(channels["/a/map/scene"],
            std::make_pair(std::string("json"), std::string("foxglove.SceneUpdate")));
  EXPECT_NEAR(reader.duration_s(), ((kSteps - 1) * kStepNs + kCloudDelayNs) * 1e-9, 1e-9);

  int k_odom = 0, k_cloud = 0;
  double last_s = -1.0;
  while (auto m = reader.next()) {
    if (const auto* o = std::get_if<input::ros::Odometry>(&*m)) {
      EXPECT_NEAR(o->header.stamp.seconds(), k_odom * kStepNs * 1e-9, 1e-9);
      EXPECT_DOUBLE_EQ(o->position.x(), k_odom);
      EXPECT_GE(o->header.stamp.seconds(), last_s);
      last_s = o->header.stamp.seconds();
      ++k_odom;
    } else {
      const auto& c = std::get<input::ros::PointCloud2>(*m);
      EXPECT_NEAR(c.header.stamp.seconds(), (k_cloud * kStepNs + kCloudDelayNs) * 1e-9, 1e-9);
      ASSERT_EQ(c.width, 1u);
      float xy[2];
      std::memcpy(xy, c.data.data(), sizeof(xy));
      EXPECT_EQ(xy[0], float(k_cloud));
      EXPECT_EQ(xy[1], 2.0f * k_cloud);
      EXPECT_GE(c.header.stamp.seconds(), last_s);
      last_s = c.header.stamp.seconds();
      ++k_cloud;
    }
  }
  EXPECT_EQ(k_odom, kSteps);
  EXPECT_EQ(k_cloud, kSteps);
}

TEST_P(McapWriterTest, SummaryOffsetsIndexesAndCrcsPointAtWhatTheyDescribe) {
  const auto counts = writeSample();
  const std::string file = test::readWholeFile(path_);
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(file.size(), 2 * magic.size() + 29);
  ASSERT_EQ(file.substr(0, 8), magic);
  ASSERT_EQ(file.substr(file.size() - 8), magic);

  // Footer: the summary's place and its CRC (summary start .. summary_offset_start field).
  const std::size_t footer_at = file.size() - 8 - 29;
  test::McapCursor footer(file, footer_at);
  ASSERT_EQ(footer.get<std::uint8_t>(), 0x02);
  ASSERT_EQ(footer.get<std::uint64_t>(), 20u);
  const auto summary_start = footer.get<std::uint64_t>();
  const auto summary_offset_start = footer.get<std::uint64_t>();
  const auto summary_crc = footer.get<std::uint32_t>();
  ASSERT_LT(summary_start, summary_offset_start);
  ASSERT_LT(summary_offset_start, footer_at);
  EXPECT_EQ(summary_crc, crc32(file.data() + summary_start, footer_at + 9 + 16 - summary_start));

  // Data section: Header first, DataEnd last with the CRC of every byte before it.
  const auto data = test::walkRecords(file, 8, summary_start);
  ASSERT_GE(data.size(), 3u);
  ASSERT_EQ(data.front().op, 0x01);
  test::McapCursor header(data.front().content);
  EXPECT_EQ(header.string(), "");
  EXPECT_EQ(header.string(), "sgraphs");
  ASSERT_EQ(data.back().op, 0x0F);
  EXPECT_EQ(test::McapCursor(data.back().content).get<std::uint32_t>(),
            crc32(file.data(), data.back().offset));
  std::map<std::uint64_t, const test::McapRecord*> at;
  for (const auto& r : data) at[r.offset] = &r;

  // Summary: one Summary Offset per opcode group, each covering exactly that group's records.
  const auto summary = test::walkRecords(file, summary_start, summary_offset_start);
  const auto offsets = test::walkRecords(file, summary_offset_start, footer_at);
  std::map<std::uint8_t, int> groups;
  std::size_t covered = 0;
  for (const auto& o : offsets) {
    ASSERT_EQ(o.op, 0x0E);
    test::McapCursor c(o.content);
    const auto op = c.get<std::uint8_t>();
    const auto start = c.get<std::uint64_t>();
    const auto length = c.get<std::uint64_t>();
    const auto records = test::walkRecords(file, start, start + length);
    for (const auto& r : records) EXPECT_EQ(r.op, op) << "group " << int(op);
    groups[op] = static_cast<int>(records.size());
    covered += records.size();
  }
  EXPECT_EQ(covered, summary.size());
  EXPECT_EQ(groups[0x03], 3);  // schemas
  EXPECT_EQ(groups[0x04], 3);  // channels
  EXPECT_EQ(groups[0x0B], 1);  // statistics

  // Chunk Indexes: the chunk and its Message Indexes where they say, and every index entry at a
  // Message record of its channel and time inside the decompressed chunk.
  const std::string compression = GetParam() == Compression::kZstd ? "zstd" : "";
  std::map<std::uint16_t, std::uint64_t> indexed;
  int chunk_records = 0;
  for (const auto& r : data) chunk_records += r.op == 0x06;
  int chunk_indexes = 0;
  for (const auto& r : summary) {
    if (r.op != 0x08) continue;
    ++chunk_indexes;
    test::McapCursor c(r.content);
    const auto start_time = c.get<std::uint64_t>(), end_time = c.get<std::uint64_t>();
    const auto chunk_offset = c.get<std::uint64_t>(), chunk_length = c.get<std::uint64_t>();
    const std::string index_map_bytes = c.string();
    test::McapCursor index_map(index_map_bytes);
    const auto index_length = c.get<std::uint64_t>();
    EXPECT_EQ(c.string(), compression);
    const auto compressed_size = c.get<std::uint64_t>(), uncompressed_size = c.get<std::uint64_t>();

    ASSERT_TRUE(at.count(chunk_offset)) << "no record at chunk offset " << chunk_offset;
    const test::McapRecord& chunk_record = *at[chunk_offset];
    ASSERT_EQ(chunk_record.op, 0x06);
    EXPECT_EQ(chunk_record.length, chunk_length);
    const test::McapChunk chunk = test::parseChunk(chunk_record.content);
    EXPECT_EQ(chunk.start_time, start_time);
    EXPECT_EQ(chunk.end_time, end_time);
    EXPECT_EQ(chunk.compression, compression);
    EXPECT_EQ(chunk.compressed_size, compressed_size);
    EXPECT_EQ(chunk.uncompressed_size, uncompressed_size);
    EXPECT_EQ(chunk.crc, crc32(chunk.records.data(), chunk.records.size()));

    std::uint64_t next = chunk_offset + chunk_length, index_bytes = 0;
    while (!index_map.done()) {
      const auto channel = index_map.get<std::uint16_t>();
      const auto offset = index_map.get<std::uint64_t>();
      EXPECT_EQ(offset, next) << "Message Index records follow the chunk, in channel order";
      ASSERT_TRUE(at.count(offset));
      const test::McapRecord& mi = *at[offset];
      ASSERT_EQ(mi.op, 0x07);
      test::McapCursor m(mi.content);
      EXPECT_EQ(m.get<std::uint16_t>(), channel);
      const auto n = m.get<std::uint32_t>() / 16;
      for (std::uint32_t i = 0; i < n; ++i) {
        const auto log_time = m.get<std::uint64_t>();
        const auto in_chunk = m.get<std::uint64_t>();
        const auto records = test::walkRecords(
            chunk.records, in_chunk,
            in_chunk + 9 + test::McapCursor(chunk.records, in_chunk + 1).get<std::uint64_t>());
        ASSERT_EQ(records.size(), 1u);
        ASSERT_EQ(records[0].op, 0x05);
        const auto message = test::parseMessage(records[0].content);
        EXPECT_EQ(message.channel, channel);
        EXPECT_EQ(message.log_time, log_time);
        EXPECT_EQ(message.publish_time, log_time);
        EXPECT_GE(log_time, start_time);
        EXPECT_LE(log_time, end_time);
        ++indexed[channel];
      }
      index_bytes += mi.length;
      next += mi.length;
    }
    EXPECT_EQ(index_bytes, index_length);
  }
  EXPECT_EQ(chunk_indexes, chunk_records);
  EXPECT_EQ(groups[0x08], chunk_indexes);

  // Statistics: the counts and time span of what was written.
  for (const auto& r : summary) {
    if (r.op != 0x0B) continue;
    test::McapCursor c(r.content);
    EXPECT_EQ(c.get<std::uint64_t>(), 2u * kSteps + (kSteps + 3) / 4);
    EXPECT_EQ(c.get<std::uint16_t>(), 3u);
    EXPECT_EQ(c.get<std::uint32_t>(), 3u);
    EXPECT_EQ(c.get<std::uint32_t>(), 0u);
    EXPECT_EQ(c.get<std::uint32_t>(), 0u);
    EXPECT_EQ(c.get<std::uint32_t>(), static_cast<std::uint32_t>(chunk_records));
    EXPECT_EQ(c.get<std::uint64_t>(), 0u);
    EXPECT_EQ(c.get<std::uint64_t>(), (kSteps - 1) * kStepNs + kCloudDelayNs);
    const std::string per_channel_bytes = c.string();
    test::McapCursor per_channel(per_channel_bytes);
    std::map<std::uint16_t, std::uint64_t> stated;
    while (!per_channel.done()) {
      const auto id = per_channel.get<std::uint16_t>();
      stated[id] = per_channel.get<std::uint64_t>();
    }
    EXPECT_EQ(stated, indexed);
    // Channel ids follow addChannel's order: /points, /odom, /a/map/scene.
    EXPECT_EQ(stated[1], std::uint64_t(counts.at("/points")));
    EXPECT_EQ(stated[2], std::uint64_t(counts.at("/odom")));
    EXPECT_EQ(stated[3], std::uint64_t(counts.at("/a/map/scene")));
  }
}

TEST_P(McapWriterTest, KilledWriterLeavesItsFinishedChunks) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      McapWriterOptions options;
      options.compression = GetParam();
      McapWriter w(path_, options);
      const auto odom =
          w.addChannel(w.addSchema(input::ros::kOdometryRos2, "ros2msg", ""), "/odom", "cdr");
      for (int k = 0; k < 6; ++k) {
        w.write(odom, k * kStepNs,
                bytesOf(test::serialise(test::odometryAt(k * 0.1, {double(k), 0, 0}, 0))));
        if (k == 2 || k == 4) w.flush();  // chunks of 3 and 2 messages; the 6th stays open
      }
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
    }
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the writer did not get to the kill";

  // The project's reader wants the Footer: an unfinished file is an InputError naming it.
  try {
    McapReader reader(path_, {"", "/odom"});
    FAIL() << "McapReader opened an unfinished file";
  } catch (const input::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  // What is on disk is whole records: the two finished chunks, with their 5 messages.
  const std::string file = test::readWholeFile(path_);
  const auto records = test::walkRecords(file, 8);
  std::vector<std::uint64_t> times;
  for (const auto& r : records) {
    if (r.op != 0x06) continue;
    const auto chunk = test::parseChunk(r.content);
    EXPECT_EQ(chunk.crc, crc32(chunk.records.data(), chunk.records.size()));
    for (const auto& inner : test::walkRecords(chunk.records, 0)) {
      if (inner.op == 0x05) times.push_back(test::parseMessage(inner.content).log_time);
    }
  }
  EXPECT_EQ(times, (std::vector<std::uint64_t>{0, kStepNs, 2 * kStepNs, 3 * kStepNs, 4 * kStepNs}));
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapWriterTest,
                         ::testing::Values(Compression::kNone, Compression::kZstd),
                         [](const auto& info) {
                           return info.param == Compression::kZstd ? "zstd" : "none";
                         });

TEST(McapWriter, BadUseIsAnErrorNamingTheFile) {
  const auto expectError = [](const std::function<void()>& f, const std::string& words) {
    try {
      f();
      ADD_FAILURE() << "no McapWriteError";
    } catch (const McapWriteError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectError([] { McapWriter("/nonexistent-dir/x.mcap"); },
              "/nonexistent-dir/x.mcap: cannot open");
  const std::string path =
      (fs::temp_directory_path() / ("sgraphs-mcap-bad-" + std::to_string(::getpid()))).string();
  {
    McapWriter w(path);
    expectError([&] { w.addChannel(7, "/t", "json"); }, path + ": channel /t refers to schema 7");
    expectError([&] { w.write(3, 0, "x"); }, path + ": message on channel 3");
    w.close();
    expectError([&] { w.write(1, 0, "x"); }, "after close()");
  }
  // A full disk: the chunk's write fails, naming the file, and the writer takes nothing more.
  if (fs::exists("/dev/full")) {
    McapWriter full("/dev/full");
    const auto channel = full.addChannel(0, "/t", "json");
    full.write(channel, 0, "{}");
    expectError([&] { full.flush(); }, "/dev/full: ");
    expectError([&] { full.write(channel, 1, "{}"); }, "after a failed write");
    full.close();  // does nothing more (the destructor neither)
  }
  // An empty file that was closed is still a whole MCAP file (Header .. Footer).
  const std::string file = test::readWholeFile(path);
  EXPECT_EQ(file.substr(file.size() - 8), std::string("\x89MCAP0\r\n", 8));
  fs::remove(path);
}

}  // namespace
}  // namespace sgraphs::viz
