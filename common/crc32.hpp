// CRC-32 as zip, PNG and MCAP use it (reflected polynomial 0xEDB88320, initial value and final
// XOR 0xFFFFFFFF). Crc32 takes the bytes in pieces; crc32() is the one-call form.
#pragma once

#include <cstddef>
#include <cstdint>

namespace sgraphs {

class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

inline std::uint32_t crc32(const void* data, std::size_t size) {
  Crc32 c;
  c.update(data, size);
  return c.value();
}

}  // namespace sgraphs
