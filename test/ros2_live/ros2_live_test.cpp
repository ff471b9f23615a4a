// The live ROS 2 stream (agent/input/ros/ros2_live) against a publisher of another vendor: a
// Cyclone DDS program (cyclone_ros2_publisher) plays robot a of construction_site, exported at
// 1 Hz scans, on loopback, with each of the QoS a ROS 2 publisher may use. What arrives must be
// the dataset: every stamp, every odometry pose, the first cloud's points at float32.
// Domains 195-198; the tests of the stop flag and the first wait read topics nobody publishes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <future>
#include <map>

#include "agent/input/ros/ros2_live.hpp"
#include "sim/dataset_io.hpp"
#include "sim/export.hpp"
#include "sim/scenario.hpp"
#include "sim/simulation.hpp"
#include "test/ros2_live/publisher_process.hpp"
#include "test/support/test_domain.hpp"

namespace sgraphs::input::ros {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr long kClouds = 5;               // published: frames 0, 10, ..., 40
constexpr double kStampBaseS = 1.7e9;     // stamps as a ROS clock gives them (Unix time)
constexpr double kRate = 10.0;            // robot seconds per wall second

dds::DdsConfig loopback(int domain) {
  dds::DdsConfig config;
  config.domain_id = test::testDomain(domain);
  config.shared_memory = false;  // Cyclone has no Fast DDS SHM: UDP on loopback, as with a robot
  return config;
}

struct TumPose {
  double t;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

std::vector<TumPose> readTum(const fs::path& path) {
  std::ifstream in(path);
  std::vector<TumPose> poses;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    TumPose pose;
    double qx, qy, qz, qw;
    s >> pose.t >> pose.p.x() >> pose.p.y() >> pose.p.z() >> qx >> qy >> qz >> qw;
    pose.q = Eigen::Quaterniond(qw, qx, qy, qz);
    poses.push_back(pose);
  }
  return poses;
}

class Ros2Live : public ::testing::TestWithParam<std::pair<std::string, int>> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("sgraphs-ros2-live-" + std::to_string(getpid())));
    sim::Simulation sim(sim::loadScenario(std::string(SGRAPHS_SOURCE_DIR) + "/configs/scenarios/construction_site.yaml"),
                        1, "a");
    sim::ExportOptions options;
    options.scan_hz = 1.0;
    const auto result = sim::exportDataset(sim, dir_->string(), options);
    ASSERT_TRUE(result.ok) << result.error;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path robotDir() { return *dir_ / "a"; }

 private:
  static fs::path* dir_;
};
fs::path* Ros2Live::dir_ = nullptr;

Stamp stampOf(double seconds) {
  const double whole = std::floor(seconds);
  return {static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(std::lround((seconds - whole) * 1e9))};
}

TEST_P(Ros2Live, ReceivesTheDatasetFromACycloneDdsPublisher) {
  const auto& [qos, domain] = GetParam();
  Ros2LiveOptions options;
  options.wait_s = 20.0;  // the publisher gives up after 10 s without a match
  options.idle_s = 1.0;
  options.max_clouds = 64;  // nothing may be dropped here
  auto stream = openRos2Live(loopback(domain), {"/points", "/odom"}, options);
  EXPECT_NE(stream->name().find("rt/points"), std::string::npos) << stream->name();
  test::PublisherProcess publisher(test::testDomain(domain), robotDir(), kRate, qos, kClouds, kStampBaseS,
                                   robotDir().parent_path() / "publisher.json");

  std::vector<PointCloud2> clouds;
  std::vector<Odometry> odometry;
  while (auto message = stream->next()) {
    if (auto* cloud = std::get_if<PointCloud2>(&*message)) clouds.push_back(std::move(*cloud));
    else odometry.push_back(std::get<Odometry>(std::move(*message)));
  }
  ASSERT_EQ(publisher.wait(10s), 0) << publisher.output();
  const Ros2LiveCounters counters = stream->counters();
  std::cout << qos << ": " << counters.clouds << " clouds, " << counters.odometry << " odometry, lost "
            << counters.lost << ", publisher " << publisher.output();

  // Frames 0 .. 40 at 10 Hz, a scan every 10th.
  const auto frames = sim::readFrameIndex((robotDir() / "frames.txt").string());
  const auto tum = readTum(robotDir() / "odometry.tum");
  const std::size_t frames_played = 10 * (kClouds - 1) + 1;
  ASSERT_EQ(clouds.size(), static_cast<std::size_t>(kClouds));
  ASSERT_EQ(odometry.size(), frames_played);
  EXPECT_EQ(counters.clouds_dropped + counters.odometry_dropped, 0u);

  for (std::size_t k = 0; k < frames_played; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const Stamp expected = stampOf(kStampBaseS + frames[k].stamp_s);
    EXPECT_EQ(odometry[k].header.stamp.sec, expected.sec);
    EXPECT_EQ(odometry[k].header.stamp.nanosec, expected.nanosec);
    EXPECT_EQ(odometry[k].header.frame_id, "odom");
    EXPECT_EQ(odometry[k].child_frame_id, "base_link");
    EXPECT_EQ(odometry[k].position, tum[k].p);
    EXPECT_EQ(odometry[k].orientation.coeffs(), tum[k].q.coeffs());
  }
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    const auto& cloud = clouds[i];
    const Stamp expected = stampOf(kStampBaseS + frames[10 * i].stamp_s);
    EXPECT_EQ(cloud.header.stamp.sec, expected.sec) << "cloud " << i;
    EXPECT_EQ(cloud.header.stamp.nanosec, expected.nanosec) << "cloud " << i;
    EXPECT_EQ(cloud.header.frame_id, "velodyne");
  }

  // The first cloud: the layout of the KITTI scan and its points.
  const auto& cloud = clouds.front();
  ASSERT_EQ(cloud.fields.size(), 4u);
  const char* names[] = {"x", "y", "z", "intensity"};
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_EQ(cloud.fields[f].name, names[f]);
    EXPECT_EQ(cloud.fields[f].offset, 4 * f);
    EXPECT_EQ(cloud.fields[f].datatype, PointField::kFloat32);
    EXPECT_EQ(cloud.fields[f].count, 1u);
  }
  sim::Scan scan;
  ASSERT_TRUE(sim::readKittiScan((robotDir() / "scans" / sim::scanFileName(0)).string(), scan));
  ASSERT_GT(scan.points_sensor.size(), 1000u);
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_EQ(cloud.width, scan.points_sensor.size());
  EXPECT_EQ(cloud.point_step, 16u);
  EXPECT_EQ(cloud.row_step, 16u * cloud.width);
  EXPECT_FALSE(cloud.is_bigendian);
  EXPECT_TRUE(cloud.is_dense);
  ASSERT_EQ(cloud.data.size(), 16u * scan.points_sensor.size());
  std::size_t mismatched = 0;
  for (std::size_t p = 0; p < scan.points_sensor.size(); ++p) {
    float xyzi[4];
    std::memcpy(xyzi, cloud.data.data() + 16 * p, sizeof xyzi);
    const Eigen::Vector3f expected = scan.points_sensor[p].cast<float>();
    if (xyzi[0] != expected.x() || xyzi[1] != expected.y() || xyzi[2] != expected.z() ||
        xyzi[3] != scan.intensity[p]) {
      ++mismatched;
    }
  }
  EXPECT_EQ(mismatched, 0u) << "of " << scan.points_sensor.size() << " points";
}

// ROS 2 publishers: a driver's sensor-data profile (clouds best effort, odometry reliable), the
// default profile on both, best effort on both.
INSTANTIATE_TEST_SUITE_P(PublisherQos, Ros2Live,
                         ::testing::Values(std::make_pair(std::string("sensor"), 195),
                                           std::make_pair(std::string("reliable"), 196),
                                           std::make_pair(std::string("best_effort"), 197)),
                         [](const auto& info) { return info.param.first; });

// An agent that does not keep up: the queue holds max_clouds clouds, the oldest go first.
TEST_F(Ros2Live, AFullQueueDropsTheOldestCloudsAndCountsThem) {
  Ros2LiveOptions options;
  options.wait_s = 20.0;
  options.idle_s = 1.0;
  options.max_clouds = 2;
  auto stream = openRos2Live(loopback(198), {"/points", "/odom"}, options);
  test::PublisherProcess publisher(test::testDomain(198), robotDir(), kRate, "reliable", kClouds, 0.0,
                                   robotDir().parent_path() / "publisher.json");
  ASSERT_EQ(publisher.wait(20s), 0) << publisher.output();
  std::vector<double> cloud_stamps;
  std::size_t odometry = 0;
  while (auto message = stream->next()) {
    if (auto* cloud = std::get_if<PointCloud2>(&*message)) cloud_stamps.push_back(cloud->header.stamp.seconds());
    else ++odometry;
  }
  const auto counters = stream->counters();
  EXPECT_EQ(counters.clouds, static_cast<std::uint64_t>(kClouds));
  EXPECT_EQ(counters.clouds_dropped, static_cast<std::uint64_t>(kClouds - 2));
  EXPECT_EQ(counters.odometry_dropped, 0u);
  EXPECT_EQ(odometry, static_cast<std::size_t>(10 * (kClouds - 1) + 1));
  // The last two: frames 30 and 40.
  ASSERT_EQ(cloud_stamps.size(), 2u);
  EXPECT_NEAR(cloud_stamps[0], 3.0, 1e-9);
  EXPECT_NEAR(cloud_stamps[1], 4.0, 1e-9);
}

TEST(Ros2LiveStop, AWaitingNextReturnsOnceTheStopFlagIsSet) {
  std::atomic<bool> stop{false};
  Ros2LiveOptions options;
  options.stop = &stop;
  // Topics nobody publishes: other tests may publish on the same domain meanwhile.
  auto stream = openRos2Live(loopback(198), {"/stop_test/points", "/stop_test/odom"}, options);
  auto waiting = std::async(std::launch::async, [&] { return stream->next(); });
  EXPECT_EQ(waiting.wait_for(500ms), std::future_status::timeout) << "next() returned without a message";
  stop = true;
  ASSERT_EQ(waiting.wait_for(5s), std::future_status::ready) << "next() ignores the stop flag";
  EXPECT_FALSE(waiting.get().has_value());
}

TEST(Ros2LiveStop, NoMessageWithinTheWaitIsAnErrorNamingTheTopics) {
  Ros2LiveOptions options;
  options.wait_s = 0.3;
  auto stream = openRos2Live(loopback(198), {"/wait_test/points", ""}, options);
  try {
    stream->next();
    FAIL() << "no error without a publisher";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rt/wait_test/points"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("input.ros2_wait_s"), std::string::npos) << e.what();
  }
}

TEST(Ros2DdsTopic, RosNamesBecomeRtTopics) {
  EXPECT_EQ(ros2DdsTopic("/points", "k"), "rt/points");
  EXPECT_EQ(ros2DdsTopic("points", "k"), "rt/points");
  EXPECT_EQ(ros2DdsTopic("/robot_1/velodyne/points", "k"), "rt/robot_1/velodyne/points");
}

TEST(Ros2DdsTopic, BadNamesAreRefusedNamingTheKey) {
  for (const std::string bad : {"", "/", "//points", "/points/", "~/points", "/po ints", "/1points", "/a/2b", "rt-x"}) {
    SCOPED_TRACE("'" + bad + "'");
    try {
      ros2DdsTopic(bad, "input.cloud_topic");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("input.cloud_topic"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sgraphs::input::ros
