#include "common/crc32.hpp"

#include <array>

namespace sgraphs {
namespace {

const std::array<std::uint32_t, 256>& table() {
  static const std::array<std::uint32_t, 256> t = [] {
    std::array<std::uint32_t, 256> entries{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      entries[i] = c;
    }
    return entries;
  }();
  return t;
}

}  // namespace

void Crc32::update(const void* data, std::size_t size) {
  const auto& t = table();
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::uint32_t c = state_;
  for (std::size_t i = 0; i < size; ++i) c = t[(c ^ bytes[i]) & 0xFF] ^ (c >> 8);
  state_ = c;
}

}  // namespace sgraphs
