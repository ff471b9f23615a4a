// The room-geometry codec (broker/room_geometry): decodeRoomCloud on a peer's quantised cloud.
// Input: the quantum (float32), then int16 coordinates.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "broker/broker_config.hpp"
#include "broker/room_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs::broker;
  if (size < sizeof(float)) return 0;
  CompactRoomCloud cloud;
  std::memcpy(&cloud.resolution_m, data, sizeof(float));
  data += sizeof(float);
  size -= sizeof(float);
  cloud.xyz.resize(size / sizeof(std::int16_t));
  if (!cloud.xyz.empty()) std::memcpy(cloud.xyz.data(), data, cloud.xyz.size() * sizeof(std::int16_t));
  (void)decodeRoomCloud(cloud, BrokerConfig{}.max_geometry_bytes);
  return 0;
}
