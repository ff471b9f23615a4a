// The constants of the MCAP file format (spec: foxglove/mcap, "MCAP Format Specification"), shared
// by the project's writer (common/viz/mcap_writer) and reader (agent/input/ros/mcap_reader).
#pragma once

#include <cstddef>
#include <cstdint>

namespace sgraphs::mcap {

// At the start and at the end of every MCAP file.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Every record: opcode (u8), content length (u64), content.
inline constexpr std::size_t kRecordPrefix = 9;

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

}  // namespace sgraphs::mcap
