#pragma once
// The length fields of a bag's records, checked against the file before rosbag_storage reads it:
// rosbag reserves a buffer of whatever size a record or chunk header says (4 GiB for 0xfffffff0
// in a 300 KB file) and, when the allocation fails, ends the process on an assertion in
// Buffer::ensureCapacity.
#include <cstdint>
#include <optional>
#include <string>

namespace gaittrust::bag::detail {

// What a chunk's uncompressed size may say at most: the stored size for "none"; for bz2 and lz4
// 1000 times the stored size (64 MiB at least), and never more than 1 GiB.
inline constexpr std::uint64_t kMaxChunkExpansion = 1000;
inline constexpr std::uint64_t kMinChunkBound = 64ull << 20;
inline constexpr std::uint64_t kMaxChunkBytes = 1ull << 30;

// Walks every record of a ROS bag 1.2 or 2.0 (both frame a record as: uint32 header length,
// header, uint32 data length, data) and returns what is wrong with the first length that does not
// fit the bytes left in the file, naming its byte offset; none when every length fits (or the
// file is no bag of those versions: rosbag says so itself).
std::optional<std::string> bag_length_problem(const std::string& path);

}  // namespace gaittrust::bag::detail
