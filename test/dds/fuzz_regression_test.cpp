// Inputs found by fuzz/fuzz_dds_sample, fed to the type support the endpoints register: each is
// rejected (deserialize returns false) where the generated type support alone throws.
#include "common/dds/sample_type.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "idl/sgraphsPubSubTypes.h"

namespace sgraphs::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

// A fuzz input: one byte that picks the type, then the payload (fuzz/fuzz_dds_sample.cpp).
SerializedPayload_t payloadOf(const std::string& file) {
  std::ifstream in(std::string(SGRAPHS_SOURCE_DIR) + "/fuzz/" + file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_GT(bytes.size(), 1u) << file;
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (bytes.size() > 1) std::memcpy(payload.data, bytes.data() + 1, bytes.size() - 1);
  payload.length = bytes.size() > 1 ? static_cast<std::uint32_t>(bytes.size() - 1) : 0;
  return payload;
}

TEST(DdsFuzzRegression, BadEncapsulationByteIsRejectedNotThrown) {
  // RoomGeometry whose encapsulation header starts with 0x53: fastcdr's BadParamException.
  SerializedPayload_t payload = payloadOf("regressions/fuzz_dds_sample/bad_encapsulation");
  msg::RoomGeometry sample;
  msg::RoomGeometryPubSubType generated;
  EXPECT_THROW(generated.deserialize(&payload, &sample), eprosima::fastcdr::exception::Exception);
  SampleType<msg::RoomGeometryPubSubType> registered;
  EXPECT_FALSE(registered.deserialize(&payload, &sample));
}

TEST(DdsFuzzRegression, SeedSampleStillDeserialises) {
  // The seed the crash was mutated from: a synthetic RoomGeometry of 40 points.
  SerializedPayload_t payload = payloadOf("corpus/fuzz_dds_sample/room_geometry");
  msg::RoomGeometry sample;
  SampleType<msg::RoomGeometryPubSubType> registered;
  ASSERT_TRUE(registered.deserialize(&payload, &sample));
  EXPECT_EQ(sample.owner().to_string(), "robot_b");
  EXPECT_EQ(sample.points_room().size(), 3u * 40u);
}

TEST(DdsFuzzRegression, AlignmentSeedDeserialisesWithItsWithdrawnFlag) {
  SerializedPayload_t payload = payloadOf("corpus/fuzz_dds_sample/alignment");
  msg::Alignment sample;
  SampleType<msg::AlignmentPubSubType> registered;
  ASSERT_TRUE(registered.deserialize(&payload, &sample));
  EXPECT_FALSE(sample.self_agent().to_string().empty());
  EXPECT_FALSE(sample.withdrawn());
  // Without the flag's byte (the seed as the type was before it) the sample is refused, not thrown.
  payload.length -= 1;
  EXPECT_FALSE(registered.deserialize(&payload, &sample));
}

}  // namespace
}  // namespace sgraphs::dds
