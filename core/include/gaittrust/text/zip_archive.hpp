#pragma once
// A ZIP archive of stored (uncompressed) entries, as Python's zipfile.ZipFile(path, "w") writes
// by default: local headers, data, central directory, end record; CRC-32 of each entry. Entry
// times are the DOS epoch (1980-01-01 00:00), so the same entries give the same bytes.
#include <string>
#include <utility>
#include <vector>

namespace gaittrust::io {

struct ZipEntry {
  std::string name;  // '/'-separated path inside the archive
  std::string data;
};

// Throws OutputError when an entry or the archive is beyond the classic 4 GiB / 65535 limits.
std::string format_zip_stored(const std::vector<ZipEntry>& entries);

// The CRC-32 (ISO-HDLC, as zlib's crc32) of `data`.
unsigned long crc32_of(const std::string& data);

}  // namespace gaittrust::io
