// openRos1Bag on bags written by Debian's python3-rosbag with the real sensor_msgs / nav_msgs
// classes (write_bag.py) from a simulator export, against that export: message counts, stamps,
// the first cloud's points, the odometry poses; then broken bags, each an InputError.
#include "agent/input/ros/ros1_bag.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "sim/dataset_io.hpp"
#include "sim/ground_truth.hpp"

namespace sgraphs::input::ros {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kStampOffset = 1700000000;  // write_bag.py's default --stamp-offset
constexpr double kDuration = 10.0;                 // s of the dataset in the plain and lz4 bags
constexpr double kShortDuration = 2.0;             // s in the bz2 bag
const TopicNames kTopics{"/velodyne_points", "/odom"};

bool run(const std::string& command) { return std::system(command.c_str()) == 0; }
std::string quoted(const std::string& s) { return "'" + s + "'"; }

// One export and three bags for the whole binary (about 8 s), removed at the end.
class BagFiles : public ::testing::Environment {
 public:
  void SetUp() override {
    const std::string python = SGRAPHS_ROS1_PYTHON;
    if (!run(quoted(python) + " -c 'import rosbag, sensor_msgs.msg, nav_msgs.msg' 2>/dev/null")) {
      skip_reason =
          python +
          " cannot import rosbag, sensor_msgs, nav_msgs: python3-rosbag, python3-sensor-msgs "
          "and python3-nav-msgs are not installed (scripts/setup installs them)";
      return;
    }
    dir = fs::temp_directory_path() / ("sgraphs_ros1_bag_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string scenario =
        std::string(SGRAPHS_SOURCE_DIR) + "/configs/scenarios/construction_site.yaml";
    ASSERT_TRUE(run(quoted(std::string(SGRAPHS_BIN_DIR) + "/sgraphs-sim") + " export --scenario " +
                    quoted(scenario) + " --out " + quoted(dir / "ds") +
                    " --scan-hz 0.5 >/dev/null"));
    const auto write = [&](const char* name, const char* compression, double duration) {
      ASSERT_TRUE(run(quoted(python) + " " + quoted(SGRAPHS_ROS1_WRITE_BAG) + " " +
                      quoted(robotDir()) + " " + quoted(bag(name)) + " --compression " +
                      compression + " --duration " + std::to_string(duration) + " >/dev/null"));
    };
    write("plain", "none", kDuration);
    write("lz4", "lz4", kDuration);
    write("bz2", "bz2", kShortDuration);
    ASSERT_TRUE(run(quoted(python) + " " + quoted(SGRAPHS_ROS1_WRITE_BAG) + " " +
                    quoted(robotDir()) + " " + quoted(bag("finished")) +
                    " --duration 1 --unfinished " + quoted(bag("unfinished")) + " >/dev/null"));
  }
  void TearDown() override {
    if (!dir.empty()) fs::remove_all(dir);
  }

  std::string robotDir() const { return (dir / "ds" / "a").string(); }
  std::string bag(const std::string& name) const { return (dir / (name + ".bag")).string(); }

  fs::path dir;
  std::string skip_reason;
};

BagFiles* const files = static_cast<BagFiles*>(::testing::AddGlobalTestEnvironment(new BagFiles));

class Ros1Bags : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!files->skip_reason.empty()) GTEST_SKIP() << files->skip_reason;
  }

  static std::string robotDir() { return files->robotDir(); }
  static std::string bag(const std::string& name) { return files->bag(name); }

  static std::vector<char> bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static std::string writeBag(const std::string& name, const std::vector<char>& bytes) {
    const std::string path = bag(name);
    std::ofstream(path, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

  // A copy of the plain bag's first `bytes` bytes.
  static std::string truncatedBag(std::size_t bytes) {
    std::ifstream in(bag("plain"), std::ios::binary);
    std::vector<char> head(bytes);
    in.read(head.data(), static_cast<std::streamsize>(bytes));
    const std::string path = bag("truncated");
    std::ofstream(path, std::ios::binary).write(head.data(), in.gcount());
    return path;
  }
};

struct Messages {
  std::vector<PointCloud2> clouds;
  std::vector<Odometry> odometry;
  std::vector<double> stamps_in_order;  // both topics, as the stream yields them
};

Messages readAll(const std::string& path, const TopicNames& topics) {
  Messages m;
  auto stream = openRos1Bag(path, topics);
  EXPECT_EQ(stream->name(), path);
  while (auto message = stream->next()) {
    if (auto* cloud = std::get_if<PointCloud2>(&*message)) {
      m.stamps_in_order.push_back(cloud->header.stamp.seconds());
      m.clouds.push_back(std::move(*cloud));
    } else {
      auto& odometry = std::get<Odometry>(*message);
      m.stamps_in_order.push_back(odometry.header.stamp.seconds());
      m.odometry.push_back(std::move(odometry));
    }
  }
  return m;
}

// stamp_s of the dataset as the bag's header stamp: offset + whole seconds, nanoseconds rounded.
void expectStamp(const Stamp& stamp, double stamp_s, const std::string& what) {
  const double whole = std::floor(stamp_s);
  EXPECT_EQ(stamp.sec, kStampOffset + static_cast<std::int64_t>(whole)) << what;
  EXPECT_NEAR(static_cast<double>(stamp.nanosec), (stamp_s - whole) * 1e9, 1.0) << what;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

struct BagCase {
  const char* name;
  double duration;
};

class Ros1BagContents : public Ros1Bags, public ::testing::WithParamInterface<BagCase> {};

TEST_P(Ros1BagContents, EveryMessageOfBothTopicsWithTheDatasetStampsInTimeOrder) {
  const auto frames = sim::readFrameIndex(robotDir() + "/frames.txt");
  const Messages m = readAll(bag(GetParam().name), kTopics);
  std::vector<double> scan_stamps, frame_stamps;
  for (const auto& frame : frames) {
    if (frame.stamp_s > GetParam().duration) break;
    frame_stamps.push_back(frame.stamp_s);
    if (frame.has_scan) scan_stamps.push_back(frame.stamp_s);
  }
  ASSERT_EQ(m.odometry.size(), frame_stamps.size());
  ASSERT_EQ(m.clouds.size(), scan_stamps.size());
  ASSERT_GE(m.clouds.size(), 2u);
  for (std::size_t i = 0; i < m.odometry.size(); ++i) {
    expectStamp(m.odometry[i].header.stamp, frame_stamps[i], "odometry " + std::to_string(i));
  }
  for (std::size_t i = 0; i < m.clouds.size(); ++i) {
    expectStamp(m.clouds[i].header.stamp, scan_stamps[i], "cloud " + std::to_string(i));
  }
  for (std::size_t i = 1; i < m.stamps_in_order.size(); ++i) {
    EXPECT_LE(m.stamps_in_order[i - 1], m.stamps_in_order[i]) << "message " << i;
  }
}

TEST_P(Ros1BagContents, FirstCloudHoldsTheDatasetScan) {
  const Messages m = readAll(bag(GetParam().name), kTopics);
  ASSERT_FALSE(m.clouds.empty());
  const PointCloud2& cloud = m.clouds.front();
  sim::Scan scan;
  ASSERT_TRUE(sim::readKittiScan(robotDir() + "/scans/" + sim::scanFileName(0), scan));
  ASSERT_GT(scan.points_sensor.size(), 1000u);

  EXPECT_EQ(cloud.header.frame_id, "velodyne");
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_EQ(cloud.width, scan.points_sensor.size());
  EXPECT_FALSE(cloud.is_bigendian);
  EXPECT_TRUE(cloud.is_dense);
  EXPECT_EQ(cloud.point_step, 22u);
  EXPECT_EQ(cloud.row_step, 22u * cloud.width);
  ASSERT_EQ(cloud.data.size(), std::size_t{cloud.row_step});
  const std::vector<std::tuple<std::string, std::uint32_t, std::uint8_t>> fields{
      {"x", 0, PointField::kFloat32},    {"y", 4, PointField::kFloat32},
      {"z", 8, PointField::kFloat32},    {"intensity", 12, PointField::kFloat32},
      {"ring", 16, PointField::kUint16}, {"time", 18, PointField::kFloat32}};
  ASSERT_EQ(cloud.fields.size(), fields.size());
  for (std::size_t f = 0; f < fields.size(); ++f) {
    EXPECT_EQ(cloud.fields[f].name, std::get<0>(fields[f]));
    EXPECT_EQ(cloud.fields[f].offset, std::get<1>(fields[f]));
    EXPECT_EQ(cloud.fields[f].datatype, std::get<2>(fields[f]));
    EXPECT_EQ(cloud.fields[f].count, 1u);
  }

  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < cloud.width; ++i) {
    const std::uint8_t* p = cloud.data.data() + i * cloud.point_step;
    float xyzi[4];
    std::uint16_t ring = 0;
    float time = 0;
    std::memcpy(xyzi, p, sizeof(xyzi));
    std::memcpy(&ring, p + 16, sizeof(ring));
    std::memcpy(&time, p + 18, sizeof(time));
    const auto& expected = scan.points_sensor[i];
    // The dataset's float32 values, through double and back: equal bit for bit.
    if (xyzi[0] != static_cast<float>(expected.x()) ||
        xyzi[1] != static_cast<float>(expected.y()) ||
        xyzi[2] != static_cast<float>(expected.z()) || xyzi[3] != scan.intensity[i] || ring > 15 ||
        !(time >= 0.0f && time <= 0.1f)) {
      ++mismatched;
    }
  }
  EXPECT_EQ(mismatched, 0u) << "of " << cloud.width << " points";
}

TEST_P(Ros1BagContents, OdometryPosesAreTheTumPoses) {
  const auto poses = sim::readTum(robotDir() + "/odometry.tum");
  const Messages m = readAll(bag(GetParam().name), kTopics);
  ASSERT_LE(m.odometry.size(), poses.size());
  ASSERT_FALSE(m.odometry.empty());
  for (std::size_t i = 0; i < m.odometry.size(); ++i) {
    const Odometry& o = m.odometry[i];
    EXPECT_EQ(o.header.frame_id, "odom");
    EXPECT_EQ(o.child_frame_id, "velodyne");
    expectStamp(o.header.stamp, poses[i].stamp_s, "pose " + std::to_string(i));
    // Both sides parse the same %.9f text: equal to rounding.
    EXPECT_LT((o.position - poses[i].pose.translation()).norm(), 1e-12) << "pose " << i;
    const Eigen::Quaterniond expected(poses[i].pose.rotation());
    EXPECT_LT(o.orientation.angularDistance(expected), 1e-8) << "pose " << i;
    EXPECT_NEAR(o.orientation.norm(), 1.0, 1e-8) << "pose " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Compression, Ros1BagContents,
                         ::testing::Values(BagCase{"plain", kDuration}, BagCase{"lz4", kDuration},
                                           BagCase{"bz2", kShortDuration}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(Ros1Bags, WithoutAnOdometryTopicOnlyClouds) {
  const Messages m = readAll(bag("lz4"), {"/velodyne_points", ""});
  EXPECT_TRUE(m.odometry.empty());
  EXPECT_EQ(m.clouds.size(), readAll(bag("plain"), kTopics).clouds.size());
}

TEST_F(Ros1Bags, DurationIsTheSpanOfTheTopicsMessages) {
  EXPECT_NEAR(openRos1Bag(bag("plain"), kTopics)->duration_s(), kDuration, 1e-6);
  EXPECT_NEAR(openRos1Bag(bag("bz2"), kTopics)->duration_s(), kShortDuration, 1e-6);
}

TEST_F(Ros1Bags, ReadingToTheEndStaysAtTheEnd) {
  auto stream = openRos1Bag(bag("bz2"), kTopics);
  while (stream->next()) {
  }
  EXPECT_FALSE(stream->next().has_value());
}

TEST_F(Ros1Bags, MissingTopicListsTheTopicsPresent) {
  const std::string path = bag("plain");
  const std::string e = messageOf([&] { openRos1Bag(path, {"/points", "/odom"}); });
  expectContains(e, path);
  expectContains(e, "'/points' is not in the bag");
  expectContains(e, "/imu (sensor_msgs/Imu)");
  expectContains(e, "/odom (nav_msgs/Odometry)");
  expectContains(e, "/velodyne_points (sensor_msgs/PointCloud2)");
  expectContains(messageOf([&] {
                   openRos1Bag(path, {"/velodyne_points", "/odometry"});
                 }),
                 "'/odometry'");
}

TEST_F(Ros1Bags, TopicOfAnotherTypeNamesBothTypes) {
  const std::string path = bag("plain");
  const std::string cloud = messageOf([&] { openRos1Bag(path, {"/odom", ""}); });
  expectContains(cloud, path);
  expectContains(cloud,
                 "topic '/odom' has type nav_msgs/Odometry, expected sensor_msgs/PointCloud2");
  const std::string odometry = messageOf([&] { openRos1Bag(path, {"/velodyne_points", "/imu"}); });
  expectContains(odometry, "topic '/imu' has type sensor_msgs/Imu, expected nav_msgs/Odometry");
}

TEST_F(Ros1Bags, TextFileIsNotABag) {
  const std::string path = bag("text");
  std::ofstream(path) << "x y z\n1 2 3\n";
  const std::string e = messageOf([&] { openRos1Bag(path, kTopics); });
  expectContains(e, path);
  expectContains(e, "not a readable ROS 1 bag");
  expectContains(e, "'/velodyne_points'");
}

TEST_F(Ros1Bags, MissingFile) {
  const std::string path = bag("absent");
  const std::string e = messageOf([&] { openRos1Bag(path, kTopics); });
  expectContains(e, path);
  expectContains(e, "not a readable ROS 1 bag");
}

// A recording cut off anywhere (the index is at the end): an InputError when opening or reading,
// never a crash or another exception.
TEST_F(Ros1Bags, TruncatedAnywhereIsAnInputError) {
  const auto size = fs::file_size(bag("plain"));
  for (std::size_t cut : {std::size_t{0}, std::size_t{13}, std::size_t{100}, std::size_t{4096}}) {
    const std::string path = truncatedBag(cut);
    expectContains(messageOf([&] { openRos1Bag(path, kTopics); }), path);
  }
  for (int k = 1; k < 20; ++k) {
    const std::size_t cut = size * static_cast<std::size_t>(k) / 20;
    const std::string path = truncatedBag(cut);
    const std::string e = messageOf([&] { readAll(path, kTopics); });
    expectContains(e, path);
    expectContains(e, "'/velodyne_points'");
  }
  const std::string path = truncatedBag(size - 1);
  expectContains(messageOf([&] { readAll(path, kTopics); }), "not a readable ROS 1 bag");
}

TEST_F(Ros1Bags, UnfinishedRecordingHasNoIndex) {
  const std::string path = bag("unfinished");
  const std::string e = messageOf([&] { openRos1Bag(path, kTopics); });
  expectContains(e, path);
  expectContains(e, "no index");
  expectContains(e, "'/velodyne_points'");
}

TEST_F(Ros1Bags, RecordLengthPastTheEndOfTheFile) {
  auto bytes = bytesOf(bag("plain"));
  const std::uint32_t huge = 0x7FFFFFF0u;
  std::memcpy(bytes.data() + 13, &huge, sizeof(huge));  // the bag header record's header_len
  const std::string path = writeBag("corrupt", bytes);
  const std::string e = messageOf([&] { openRos1Bag(path, kTopics); });
  expectContains(e, path);
  expectContains(e, "byte 13: record header of 2147483632 bytes runs past the end of the file");
}

// Damaged bytes in the record headers after the bag header's padding (the first chunk) and at
// the end (the index): an InputError, or the bag reads (a value changed), never a crash or a read
// past a buffer (the sanitizer run checks the latter). rosbag_storage alone over-reads on some of
// these.
TEST_F(Ros1Bags, DamagedRecordHeadersAreInputErrors) {
  std::mt19937 rng(7);
  for (const auto& [name, variants] : {std::pair<const char*, int>{"plain", 60}, {"lz4", 30}}) {
    const auto original = bytesOf(bag(name));
    int errors = 0;
    for (int k = 0; k < variants; ++k) {
      auto bytes = original;
      for (int j = 0; j < 4; ++j) {
        const std::size_t at = rng() % 2 ? 4096 + rng() % 4096 : bytes.size() - 1 - rng() % 4096;
        bytes[at] = static_cast<char>(rng());
      }
      const std::string path = writeBag("damaged", bytes);
      try {
        readAll(path, kTopics);
      } catch (const InputError& e) {
        ++errors;
        expectContains(e.what(), path);
      }
    }
    EXPECT_GT(errors, variants / 10)
        << name;  // much of the damage is found; the rest hits padding or values
  }
}

}  // namespace
}  // namespace sgraphs::input::ros
