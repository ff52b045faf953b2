#include "bag_record_lengths.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace gaittrust::bag::detail {

namespace {

constexpr unsigned char kOpChunk = 0x05;

std::uint32_t u32_of(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

// The header's fields "name=value", each after its uint32 length; `op`, `compression` and
// `size` are what the check needs. A field that does not fit is left to rosbag to report.
struct RecordHeader {
  int op = -1;
  std::string compression;
  std::optional<std::uint32_t> size;
};

RecordHeader parse_header(const std::vector<unsigned char>& h) {
  RecordHeader out;
  std::size_t at = 0;
  while (at + 4 <= h.size()) {
    const std::uint32_t len = u32_of(&h[at]);
    if (len > h.size() - at - 4) {
      break;
    }
    const auto* field = reinterpret_cast<const char*>(&h[at + 4]);
    const char* eq = static_cast<const char*>(std::memchr(field, '=', len));
    if (eq != nullptr) {
      const std::string name(field, eq);
      const std::size_t value_len = len - static_cast<std::size_t>(eq - field) - 1;
      const auto* value = reinterpret_cast<const unsigned char*>(eq + 1);
      if (name == "op" && value_len == 1) {
        out.op = value[0];
      } else if (name == "compression") {
        out.compression.assign(eq + 1, value_len);
      } else if (name == "size" && value_len == 4) {
        out.size = u32_of(value);
      }
    }
    at += 4 + len;
  }
  return out;
}

std::string at_byte(std::uint64_t offset) {
  return "the record at byte " + std::to_string(offset);
}

}  // namespace

std::optional<std::string> bag_length_problem(const std::string& path) {
  std::error_code ec;
  // rosbag seeks in the file, and opening a FIFO nobody writes to would wait forever.
  const auto status = std::filesystem::status(path, ec);
  if (!ec && !std::filesystem::is_regular_file(status)) {
    return std::string("a regular file: a bag is read by seeking, got ") +
           (std::filesystem::is_fifo(status)        ? "a FIFO"
            : std::filesystem::is_directory(status) ? "a folder"
                                                    : "a device");
  }
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) {
    return std::nullopt;  // rosbag names the failure to open
  }
  std::string version;
  std::getline(in, version);
  if (version != "#ROSBAG V2.0" && version != "#ROSBAG V1.2") {
    return std::nullopt;
  }
  std::uint64_t offset = version.size() + 1;
  const std::string of_file = " (the file has " + std::to_string(file_size) + " bytes)";
  while (offset < file_size) {
    unsigned char len[4];
    if (file_size - offset < 4 || !in.seekg(static_cast<std::streamoff>(offset)) ||
        !in.read(reinterpret_cast<char*>(len), 4)) {
      return at_byte(offset) + " ends before its header length" + of_file;
    }
    const std::uint64_t header_len = u32_of(len);
    if (header_len > file_size - offset - 4) {
      return at_byte(offset) + " says its header has " + std::to_string(header_len) +
             " bytes, more than the file has left" + of_file;
    }
    std::vector<unsigned char> header(header_len);
    if (!in.read(reinterpret_cast<char*>(header.data()),
                 static_cast<std::streamsize>(header_len))) {
      return at_byte(offset) + " ends inside its header" + of_file;
    }
    const std::uint64_t data_len_at = offset + 4 + header_len;
    if (file_size - data_len_at < 4 || !in.read(reinterpret_cast<char*>(len), 4)) {
      return at_byte(offset) + " ends before its data length" + of_file;
    }
    const std::uint64_t data_len = u32_of(len);
    if (data_len > file_size - data_len_at - 4) {
      return at_byte(offset) + " says its data has " + std::to_string(data_len) +
             " bytes, more than the file has left" + of_file;
    }
    const RecordHeader h = parse_header(header);
    if (h.op == kOpChunk && h.size) {
      const std::uint64_t most =
          h.compression == "none"
              ? data_len
              : std::min(kMaxChunkBytes, std::max(kMinChunkBound, kMaxChunkExpansion * data_len));
      if (*h.size > most) {
        return at_byte(offset) + " is a chunk (" + h.compression + ") of " +
               std::to_string(data_len) + " bytes that says it holds " + std::to_string(*h.size) +
               ", more than " + std::to_string(most) + of_file;
      }
    }
    offset = data_len_at + 4 + data_len;
  }
  return std::nullopt;
}

}  // namespace gaittrust::bag::detail
