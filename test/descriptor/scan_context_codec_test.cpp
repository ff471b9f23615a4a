#include "common/descriptor/scan_context_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_room.hpp"

namespace sgraphs {
namespace {

ScanContext officeDescriptor() {
  return ScanContext::fromPoints(test::sampleRoom(test::officeRoom()), ScanContextConfig{});
}

TEST(ScanContextCodec, RoundTripKeepsCellsWithinHalfAStep) {
  const ScanContext sc = officeDescriptor();
  const CompactScanContext compact = encodeScanContext(sc);
  EXPECT_EQ(compact.cells.size(), 1200u);
  const ScanContextDecode decoded = decodeScanContext(compact);
  ASSERT_TRUE(decoded.ok) << decoded.reason;
  const Eigen::MatrixXd diff = decoded.descriptor.cells() - sc.cells();
  EXPECT_LE(diff.cwiseAbs().maxCoeff(), 0.5 * compact.scale_m + 1e-9);
  // Occupancy survives quantisation exactly.
  EXPECT_TRUE(((decoded.descriptor.cells().array() > 0) == (sc.cells().array() > 0)).all());
  const ScanContextMatch m = distance(sc, decoded.descriptor);
  EXPECT_LT(m.distance, 1e-3);
  EXPECT_EQ(m.shift, 0);
}

TEST(ScanContextCodec, RejectsWrongSize) {
  CompactScanContext compact = encodeScanContext(officeDescriptor());
  compact.cells.pop_back();
  EXPECT_EQ(decodeScanContext(compact).reason, "descriptor_size");
  compact = encodeScanContext(officeDescriptor());
  compact.rings = 10;
  compact.cells.resize(600);
  EXPECT_EQ(decodeScanContext(compact).reason, "descriptor_size");
}

TEST(ScanContextCodec, RejectsNonFiniteAndOutOfRange) {
  CompactScanContext compact = encodeScanContext(officeDescriptor());
  compact.scale_m = std::nanf("");
  EXPECT_EQ(decodeScanContext(compact).reason, "descriptor_non_finite");
  compact.scale_m = -0.01f;
  EXPECT_EQ(decodeScanContext(compact).reason, "descriptor_range");
  compact = encodeScanContext(officeDescriptor());
  compact.max_radius_m = INFINITY;
  EXPECT_EQ(decodeScanContext(compact).reason, "descriptor_non_finite");

  std::vector<float> cells(1200, 1.0f);
  EXPECT_TRUE(decodeScanContextCells(20, 60, 8.0, cells).ok);
  cells[345] = std::nanf("");
  EXPECT_EQ(decodeScanContextCells(20, 60, 8.0, cells).reason, "descriptor_non_finite");
  cells[345] = -2.0f;
  EXPECT_EQ(decodeScanContextCells(20, 60, 8.0, cells).reason, "descriptor_range");
  EXPECT_EQ(decodeScanContextCells(20, 61, 8.0, cells).reason, "descriptor_size");
}

}  // namespace
}  // namespace sgraphs
