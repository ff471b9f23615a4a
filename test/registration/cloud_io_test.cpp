#include "common/io/cloud_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace sgraphs {
namespace {

class CloudIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sgraphs_cloud_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    for (int i = 0; i < 1000; ++i) points_.emplace_back(u(rng), u(rng), u(rng));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Stored as float32: |x| <= 50 keeps about 4e-6 m; compare at 1e-5 m.
  void expectSameCloud(const PointCloud& read) const {
    ASSERT_EQ(read.size(), points_.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
      EXPECT_LT((read[i] - points_[i]).norm(), 1e-5) << i;
    }
  }

  std::filesystem::path dir_;
  PointCloud points_;
};

TEST_F(CloudIo, PcdRoundTripInEveryEncoding) {
  for (auto format : {CloudFileFormat::kAscii, CloudFileFormat::kBinary,
                      CloudFileFormat::kBinaryCompressed}) {
    const std::string file = path("cloud_" + std::to_string(static_cast<int>(format)) + ".pcd");
    const CloudWriteResult written = writePcd(file, points_, format);
    ASSERT_TRUE(written.ok) << written.error;
    const CloudReadResult read = readPointCloud(file);
    ASSERT_TRUE(read.ok) << read.error;
    EXPECT_EQ(read.num_dropped, 0u);
    expectSameCloud(read.points);
  }
}

TEST_F(CloudIo, PlyRoundTripAsciiAndBinary) {
  for (auto format : {CloudFileFormat::kAscii, CloudFileFormat::kBinary}) {
    const std::string file = path("cloud_" + std::to_string(static_cast<int>(format)) + ".PLY");
    const CloudWriteResult written = writePly(file, points_, format);
    ASSERT_TRUE(written.ok) << written.error;
    const CloudReadResult read = readPointCloud(file);
    ASSERT_TRUE(read.ok) << read.error;
    expectSameCloud(read.points);
  }
}

TEST_F(CloudIo, ReadsTheRealLidarScan) {
  // Binary little-endian PLY with an extra intensity property (see the data's README).
  const CloudReadResult read =
      readPointCloud(std::string(SGRAPHS_SHARED_DATA) + "/lidar_pair/source.ply");
  ASSERT_TRUE(read.ok) << read.error;
  EXPECT_EQ(read.points.size() + read.num_dropped, 69792u);
  EXPECT_EQ(read.num_dropped, 0u);
  // Median horizontal range about 3.5 m per the README: most points within 20 m.
  std::size_t near = 0;
  for (const auto& p : read.points) near += p.head<2>().norm() < 20.0 ? 1 : 0;
  EXPECT_GT(near, read.points.size() * 9 / 10);
}

TEST_F(CloudIo, NonFinitePointsAreDroppedAndCounted) {
  const std::string file = path("with_nan.pcd");
  std::ofstream out(file);
  out << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
         "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
         "1 2 3\nnan nan nan\n4 5 6\n";
  out.close();
  const CloudReadResult read = readPointCloud(file);
  ASSERT_TRUE(read.ok) << read.error;
  ASSERT_EQ(read.points.size(), 2u);
  EXPECT_EQ(read.num_dropped, 1u);
  EXPECT_LT((read.points[1] - Eigen::Vector3d(4.0, 5.0, 6.0)).norm(), 1e-6);
}

TEST_F(CloudIo, FailuresAreReportedNotThrown) {
  CloudReadResult read = readPointCloud(path("missing.pcd"));
  EXPECT_FALSE(read.ok);
  EXPECT_NE(read.error.find("no such file"), std::string::npos);

  read = readPointCloud(path("cloud.xyz"));
  EXPECT_FALSE(read.ok);
  EXPECT_NE(read.error.find("unsupported"), std::string::npos);

  // Garbage must give an error, not a crash (PCL's own reader segfaults on the .pcd one).
  for (const char* name : {"garbage.pcd", "garbage.ply"}) {
    const std::string garbage = path(name);
    std::ofstream(garbage) << "this is not a point cloud\n";
    read = readPointCloud(garbage);
    EXPECT_FALSE(read.ok) << name;
    EXPECT_FALSE(read.error.empty()) << name;
  }

  const CloudWriteResult written = writePcd(path("no_dir/cloud.pcd"), points_);
  EXPECT_FALSE(written.ok);
  EXPECT_FALSE(written.error.empty());
}

}  // namespace
}  // namespace sgraphs
