#pragma once
// MCAP files (ROS 2 bags; formats.md "MCAP"), read from the published specification
// (github.com/foxglove/mcap, website/docs/spec): the records are read in file order, Schema,
// Channel and Message records at the top level and inside Chunks (uncompressed, zstd or lz4);
// the index and the summary are not needed. The file is read a record at a time (a bag that also
// holds images is never in memory whole; a record read whole, such as a chunk, is at most 1 GiB).
// Every length is checked against the bytes it lies in before anything is allocated, and every CRC
// that is not zero is checked (a chunk's records, the data section at Data End, the summary at the
// Footer).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

// A chunk's records, uncompressed, are at most this (and at most 1000 times their stored size, or
// 64 MiB when that is more).
inline constexpr std::uint64_t kMcapMaxChunkBytes = std::uint64_t{1} << 30;

// The 8 magic bytes, "\x89MCAP0\r\n", that begin and end an MCAP file.
bool is_mcap(std::string_view first_bytes);
// Whether the file begins with them (false when it cannot be read: its reader will say why).
bool is_mcap_file(const std::string& path);

// A rosbag2 folder (`ros2 bag record -o run` writes run/metadata.yaml and run/run_0.mcap) names
// its one .mcap file; any other path is returned as it is. InputError naming the folder when it
// holds no .mcap file, or several (a split bag: pass one file).
std::string mcap_file_of_folder(const std::string& path);

struct McapMessage {
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::string where;  // "message K (record at byte B)", for messages
  std::string data;
};

// One topic's messages in file order, with the channel's and the schema's description.
struct McapTopic {
  std::string topic, message_encoding, schema_name, schema_encoding, schema_text;
  std::vector<McapMessage> messages;
};

// The messages of `topic` ("/x" and "x" name the same topic). InputError naming `source`, the
// byte offset and the record for a missing or wrong magic, a length past its end, a chunk that
// does not decompress to its size, a wrong CRC, a message on an unknown channel, or two channels
// or schemas with one id that differ; naming the topic when it is missing (the file's topics
// listed), has no messages, or has channels of different schemas.
McapTopic parse_mcap_topic(std::string_view bytes, const std::string& source,
                           const std::string& topic);
// The file must be a regular file (it is read by seeking).
McapTopic read_mcap_topic(const std::string& path, const std::string& topic);

// CRC-32 (ISO-HDLC, as zlib's crc32), the checksum MCAP uses.
std::uint32_t mcap_crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace gaittrust::io
