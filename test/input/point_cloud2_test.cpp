// PointCloud2 -> TimedScan: fields by name at any datatype, offset and byte order, organised
// clouds with NaNs, the time unit rule, and the errors.
#include "agent/input/ros/point_cloud2.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <vector>
#include <limits>

#include "agent/input/ros/cdr.hpp"
#include "agent/input/ros/input_error.hpp"
#include "test/input/ros_fixtures.hpp"

namespace sgraphs::input::ros {
namespace {

using test::put;
using PF = PointField;

struct Layout {
  bool big_endian = false;
  std::uint8_t xyz_type = PF::kFloat32;
};

// Three points (and one NaN, one zero) written in the layout: ring uint16 at 0, then x y z of
// xyz_type, intensity float32, time float32 seconds.
PointCloud2 cloudIn(const Layout& layout, const std::vector<Eigen::Vector3d>& points) {
  PointCloud2 c;
  c.header.stamp = {100, 500'000'000};
  c.is_bigendian = layout.big_endian;
  const std::uint32_t size = static_cast<std::uint32_t>(datatypeSize(layout.xyz_type));
  c.fields = {{"ring", 0, PF::kUint16, 1},
              {"x", 2, layout.xyz_type, 1},
              {"y", 2 + size, layout.xyz_type, 1},
              {"z", 2 + 2 * size, layout.xyz_type, 1},
              {"intensity", 2 + 3 * size, PF::kFloat32, 1},
              {"time", 6 + 3 * size, PF::kFloat32, 1}};
  c.point_step = 10 + 3 * size + 3;  // three bytes of padding
  c.width = static_cast<std::uint32_t>(points.size());
  c.row_step = c.point_step * c.width;
  for (std::size_t k = 0; k < points.size(); ++k) {
    put(c.data, static_cast<std::uint16_t>(k + 1), layout.big_endian);
    for (int i = 0; i < 3; ++i) {
      const double v = points[k][i];
      const double whole = points[k].allFinite() ? v : 0.0;  // integers hold no NaN: a zero point
      switch (layout.xyz_type) {
        case PF::kFloat64: put(c.data, v, layout.big_endian); break;
        case PF::kInt16: put(c.data, static_cast<std::int16_t>(whole), layout.big_endian); break;
        case PF::kInt32: put(c.data, static_cast<std::int32_t>(whole), layout.big_endian); break;
        default: put(c.data, static_cast<float>(v), layout.big_endian);
      }
    }
    put(c.data, static_cast<float>(10 * k), layout.big_endian);
    put(c.data, static_cast<float>(0.01 * k), layout.big_endian);
    c.data.insert(c.data.end(), 3, 0xAB);
  }
  return c;
}

class Layouts : public ::testing::TestWithParam<Layout> {};

TEST_P(Layouts, ReadsEveryFieldAndDropsNanAndZeroPoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool integer = GetParam().xyz_type != PF::kFloat32 && GetParam().xyz_type != PF::kFloat64;
  const std::vector<Eigen::Vector3d> points{{integer ? 1.0 : 1.5, -2.0, 3.0}, {nan, 1, 1}, {0, 0, 0}, {-4.0, integer ? 5.0 : 5.25, -300.0},
                                            {std::numeric_limits<double>::infinity(), 0, 0}};
  const DecodedCloud d = decodePointCloud2(cloudIn(GetParam(), points), "test");
  ASSERT_EQ(d.scan.points_sensor.size(), 2u);
  EXPECT_EQ(d.dropped, 3u);
  EXPECT_TRUE(d.scan.points_sensor[0].isApprox(points[0], 1e-6));
  EXPECT_TRUE(d.scan.points_sensor[1].isApprox(points[3], 1e-6));
  ASSERT_EQ(d.ring.size(), 2u);
  EXPECT_EQ(d.ring[0], 1);
  EXPECT_EQ(d.ring[1], 4);
  ASSERT_EQ(d.intensity.size(), 2u);
  EXPECT_FLOAT_EQ(d.intensity[1], 30.f);
  ASSERT_EQ(d.scan.time_s.size(), 2u);  // float time: seconds after the stamp
  EXPECT_NEAR(d.scan.time_s[0], 0.0, 1e-7);
  EXPECT_NEAR(d.scan.time_s[1], 0.03, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(ByteOrderAndType, Layouts,
                         ::testing::Values(Layout{false, PF::kFloat32}, Layout{true, PF::kFloat32},
                                           Layout{false, PF::kFloat64}, Layout{true, PF::kFloat64},
                                           Layout{false, PF::kInt16}, Layout{true, PF::kInt32}),
                         [](const auto& info) {
                           return std::string(info.param.big_endian ? "BigEndian" : "LittleEndian") + "Type" +
                                  std::to_string(info.param.xyz_type);
                         });

TEST(PointCloud2, OrganisedCloudWithRowPaddingAndNans) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  PointCloud2 c;
  c.height = 2;
  c.width = 3;
  c.fields = {{"x", 0, PF::kFloat32, 1}, {"y", 4, PF::kFloat32, 1}, {"z", 8, PF::kFloat32, 1}};
  c.point_step = 12;
  c.row_step = 40;  // 36 bytes of points, 4 of padding per row
  int expected = 0;
  for (std::uint32_t r = 0; r < c.height; ++r) {
    for (std::uint32_t k = 0; k < c.width; ++k) {
      const bool hole = (r + k) % 2 == 1;
      expected += !hole;
      put(c.data, hole ? nan : float(r + 1));
      put(c.data, float(k));
      put(c.data, 1.0f);
    }
    c.data.insert(c.data.end(), 4, 0);
  }
  const DecodedCloud d = decodePointCloud2(c, "test");
  ASSERT_EQ(static_cast<int>(d.scan.points_sensor.size()), expected);
  EXPECT_TRUE(d.scan.points_sensor.back().isApprox(Eigen::Vector3d(2, 1, 1)));
  EXPECT_TRUE(d.scan.time_s.empty());
  EXPECT_TRUE(d.ring.empty());
}

TEST(PointCloud2, IntegerTimesAreNanosecondsAndAbsoluteTimesLoseTheStamp) {
  PointCloud2 ouster = test::xyzCloud({{1, 2, 3}, {4, 5, 6}}, 1700000000.25);  // t: uint32 ns
  DecodedCloud d = decodePointCloud2(ouster, "test");
  ASSERT_EQ(d.scan.time_s.size(), 2u);
  EXPECT_NEAR(d.scan.time_s[1], 1e-6, 1e-9);

  PointCloud2 absolute = ouster;
  absolute.fields.back() = {"timestamp", 12, PF::kFloat64, 1};
  absolute.point_step = 20;
  absolute.row_step = 40;
  absolute.data.clear();
  for (int k = 0; k < 2; ++k) {
    for (int i = 0; i < 3; ++i) put(absolute.data, float(k + i + 1));
    put(absolute.data, 1700000000.25 + 0.05 * k);
  }
  d = decodePointCloud2(absolute, "test");
  ASSERT_EQ(d.scan.time_s.size(), 2u);
  EXPECT_NEAR(d.scan.time_s[0], 0.0, 1e-6);
  EXPECT_NEAR(d.scan.time_s[1], 0.05, 1e-6);
}

void expectError(const PointCloud2& c, const std::string& words) {
  try {
    decodePointCloud2(c, "rec.mcap topic /points");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rec.mcap topic /points"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(PointCloud2, ErrorsNameWhatIsWrong) {
  expectError(test::xyzCloud({{1, 2, 3}}, 1.0, false), "no 'x' field (fields: t)");
  PointCloud2 short_step = test::xyzCloud({{1, 2, 3}}, 1.0);
  short_step.point_step = 14;
  short_step.row_step = 14;
  expectError(short_step, "field 't' ends at byte 16 past point_step 14");
  PointCloud2 short_data = test::xyzCloud({{1, 2, 3}, {4, 5, 6}}, 1.0);
  short_data.data.resize(20);
  expectError(short_data, "data has 20 bytes, row_step * height needs 32");
  PointCloud2 bad_type = test::xyzCloud({{1, 2, 3}}, 1.0);
  bad_type.fields[1].datatype = 9;
  expectError(bad_type, "field 'y' has unknown datatype 9");
  PointCloud2 short_row = test::xyzCloud({{1, 2, 3}, {4, 5, 6}}, 1.0);
  short_row.row_step = 16;
  expectError(short_row, "row_step 16 is shorter than width * point_step = 32");
}

// Inputs the fuzzer found (fuzz/regressions/fuzz_ros_recording): CDR clouds of zero width that
// claim up to 2^32 - 3 rows. They are empty clouds, decoded as such without walking the rows
// (walking them took minutes).
TEST(PointCloud2, ZeroWidthWithBillionsOfRowsIsAnEmptyCloud) {
  for (const char* name : {"empty_rows_1", "empty_rows_2", "empty_rows_3"}) {
    std::ifstream in(std::string(SGRAPHS_SOURCE_DIR) + "/fuzz/regressions/fuzz_ros_recording/" + name,
                     std::ios::binary);
    const std::vector<std::uint8_t> input((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(input.size(), 1u) << name;
    ASSERT_EQ(input[0] % 3, 0) << name << ": the fuzzer's mode byte is not 'a CDR cloud'";
    const PointCloud2 cloud = decodePointCloud2Cdr(input.data() + 1, input.size() - 1, name);
    EXPECT_EQ(cloud.width, 0u) << name;
    EXPECT_GT(cloud.height, 800000000u) << name;
    const DecodedCloud decoded = decodePointCloud2(cloud, name);
    EXPECT_TRUE(decoded.scan.points_sensor.empty()) << name;
    EXPECT_EQ(decoded.dropped, 0u) << name;
  }
}

}  // namespace
}  // namespace sgraphs::input::ros
