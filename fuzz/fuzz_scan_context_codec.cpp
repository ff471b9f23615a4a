// The Scan Context codec (common/descriptor/scan_context_codec): both decoders of descriptors that
// come from peers. Input: a mode byte, then rings and sectors (uint16 each), the radius and the
// scale (float32 each), then the cells (uint8 for the compact form, float32 for the raw form).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "common/descriptor/scan_context_codec.hpp"

namespace {

template <class T>
T take(const std::uint8_t*& data, std::size_t& size) {
  T value{};
  if (size >= sizeof(T)) {
    std::memcpy(&value, data, sizeof(T));
    data += sizeof(T);
    size -= sizeof(T);
  }
  return value;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sgraphs;
  const auto mode = take<std::uint8_t>(data, size);
  CompactScanContext compact;
  compact.rings = take<std::uint16_t>(data, size);
  compact.sectors = take<std::uint16_t>(data, size);
  compact.max_radius_m = take<float>(data, size);
  compact.scale_m = take<float>(data, size);
  if (mode % 2 == 0) {
    compact.cells.assign(data, data + size);
    (void)decodeScanContext(compact);
  } else {
    std::vector<float> cells(size / sizeof(float));
    if (!cells.empty()) std::memcpy(cells.data(), data, cells.size() * sizeof(float));
    (void)decodeScanContextCells(compact.rings, compact.sectors, compact.max_radius_m, cells);
  }
  return 0;
}
