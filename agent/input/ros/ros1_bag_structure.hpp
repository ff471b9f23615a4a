// The record structure of a ROS 1 bag (format 2.0), checked before rosbag_storage reads it:
// that library parses record headers without checking field lengths against the record (a
// corrupt length reads past its buffer), so a damaged file could crash the process instead of
// failing. This walk checks what the library relies on:
//   - every record (int32 header_len, header, int32 data_len, data) and every header field
//     (int32 field_len, "name=value") lies within the file, and each record has a known op;
//   - uncompressed chunks: the same for the records inside, and their size field;
//   - compressed chunks (bz2, lz4): left to the library, whose decompressors check the data;
//   - index data entries point into their chunk (at a record start if uncompressed), chunk info
//     records at a chunk, the bag header's index_pos at a record, with the counts it declares.
// One sequential pass; the data of compressed chunks is skipped, that of uncompressed chunks read.
#pragma once

#include <string>

namespace sgraphs::input::ros {

// Throws InputError naming the file, the byte offset and what is wrong.
void checkRos1BagStructure(const std::string& path);

}  // namespace sgraphs::input::ros
