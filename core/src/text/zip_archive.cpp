#include <array>
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/text/zip_archive.hpp>

namespace gaittrust::io {

namespace {

std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) {
      c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    t[n] = c;
  }
  return t;
}

void put16(std::string& out, std::uint32_t v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>((v >> 8) & 0xff);
}

void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

constexpr std::uint32_t kVersion = 20;                       // 2.0: stored entries
constexpr std::uint32_t kMadeBy = (3 << 8) | 20;             // Unix, 2.0 (as Python's zipfile)
constexpr std::uint32_t kDosDate = (0 << 9) | (1 << 5) | 1;  // 1980-01-01
constexpr std::uint32_t kDosTime = 0;
constexpr std::uint32_t kMode0600 = 0100600u << 16;  // a regular file, rw-------, as writestr

}  // namespace

unsigned long crc32_of(const std::string& data) {
  static const auto table = crc_table();
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : data) {
    c = table[(c ^ b) & 0xff] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFu;
}

std::string format_zip_stored(const std::vector<ZipEntry>& entries) {
  if (entries.size() > 0xFFFF) {
    throw OutputError("a zip archive holds at most 65535 entries here");
  }
  std::string out, central;
  for (const auto& e : entries) {
    if (e.data.size() >= 0xFFFFFFFFull || e.name.size() > 0xFFFF || out.size() >= 0xFFFFFFFFull) {
      throw OutputError("zip entry " + e.name + " is beyond 4 GiB (no ZIP64 here)");
    }
    const auto crc = static_cast<std::uint32_t>(crc32_of(e.data));
    const auto offset = static_cast<std::uint32_t>(out.size());
    const auto size = static_cast<std::uint32_t>(e.data.size());
    // Local file header.
    put32(out, 0x04034b50);
    put16(out, kVersion);
    put16(out, 0);  // flags
    put16(out, 0);  // stored
    put16(out, kDosTime);
    put16(out, kDosDate);
    put32(out, crc);
    put32(out, size);
    put32(out, size);
    put16(out, static_cast<std::uint32_t>(e.name.size()));
    put16(out, 0);  // extra
    out += e.name;
    out += e.data;
    // Its central directory record.
    put32(central, 0x02014b50);
    put16(central, kMadeBy);
    put16(central, kVersion);
    put16(central, 0);
    put16(central, 0);
    put16(central, kDosTime);
    put16(central, kDosDate);
    put32(central, crc);
    put32(central, size);
    put32(central, size);
    put16(central, static_cast<std::uint32_t>(e.name.size()));
    put16(central, 0);  // extra
    put16(central, 0);  // comment
    put16(central, 0);  // disk
    put16(central, 0);  // internal attributes
    put32(central, kMode0600);
    put32(central, offset);
    central += e.name;
  }
  if (out.size() + central.size() >= 0xFFFFFFFFull) {
    throw OutputError("zip archive is beyond 4 GiB (no ZIP64 here)");
  }
  const auto cd_offset = static_cast<std::uint32_t>(out.size());
  out += central;
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<std::uint32_t>(entries.size()));
  put16(out, static_cast<std::uint32_t>(entries.size()));
  put32(out, static_cast<std::uint32_t>(central.size()));
  put32(out, cd_offset);
  put16(out, 0);  // comment
  return out;
}

}  // namespace gaittrust::io
