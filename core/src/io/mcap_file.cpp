#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <gaittrust/error.hpp>
#include <gaittrust/io/mcap_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <map>
#include <memory>
#include <set>

namespace gaittrust::io {

namespace {

constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kDataEnd = 0x0F,
};

std::string record_name(std::uint8_t op) {
  static constexpr std::array<const char*, 16> kNames{
      "",           "Header",           "Footer",
      "Schema",     "Channel",          "Message",
      "Chunk",      "Message Index",    "Chunk Index",
      "Attachment", "Attachment Index", "Statistics",
      "Metadata",   "Metadata Index",   "Summary Offset",
      "Data End"};
  return op < kNames.size() && op > 0 ? std::string(kNames[op]) + " record"
                                      : "record of opcode " + std::to_string(op);
}

std::string without_slash(std::string_view topic) {
  return std::string(!topic.empty() && topic.front() == '/' ? topic.substr(1) : topic);
}

// Reads forward through one record's content; never past its end.
class Fields {
 public:
  Fields(std::string_view bytes, const std::string& source, const std::string& where)
      : bytes_(bytes), source_(source), where_(where) {}

  std::uint64_t uint(std::size_t n) {
    need(n, "a number");
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) {
      v |= std::uint64_t{static_cast<unsigned char>(bytes_[off_ + i])} << (8 * i);  // LE
    }
    off_ += n;
    return v;
  }
  std::string_view bytes(std::uint64_t n, const char* what) {
    need(n, what);
    const std::string_view v = bytes_.substr(off_, static_cast<std::size_t>(n));
    off_ += static_cast<std::size_t>(n);
    return v;
  }
  std::string str() { return std::string(bytes(uint(4), "a string")); }
  std::string_view rest() { return bytes(bytes_.size() - off_, "data"); }

 private:
  void need(std::uint64_t n, const char* what) const {
    if (n > bytes_.size() - off_) {
      throw InputError(source_, where_,
                       std::string("expected ") + what + " of " + std::to_string(n) +
                           " bytes within the record, which has " +
                           std::to_string(bytes_.size() - off_) + " bytes left");
    }
  }
  std::string_view bytes_;
  const std::string& source_;
  const std::string& where_;
  std::size_t off_ = 0;
};

struct Schema {
  std::string name, encoding, text;
  bool operator==(const Schema&) const = default;
};
struct Channel {
  std::uint16_t schema_id = 0;
  std::string topic, encoding;
  bool operator==(const Channel&) const = default;
};

struct LZ4FDelete {
  void operator()(LZ4F_dctx* c) const { LZ4F_freeDecompressionContext(c); }
};

std::string lz4_frame(std::string_view stored, std::uint64_t size, const std::string& source,
                      const std::string& where) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION))) {
    throw std::runtime_error("lz4: no decompression context");
  }
  const std::unique_ptr<LZ4F_dctx, LZ4FDelete> ctx(raw);
  std::string out(static_cast<std::size_t>(size), '\0');
  std::size_t in_at = 0, out_at = 0, hint = 1;
  while (hint != 0) {
    std::size_t dst = out.size() - out_at, src = stored.size() - in_at;
    hint =
        LZ4F_decompress(ctx.get(), out.data() + out_at, &dst, stored.data() + in_at, &src, nullptr);
    if (LZ4F_isError(hint)) {
      throw InputError(source, where,
                       std::string("expected an lz4 frame (lz4: ") + LZ4F_getErrorName(hint) + ")");
    }
    in_at += src;
    out_at += dst;
    if (hint != 0 && src == 0 && dst == 0) {
      break;  // no progress: the input ended, or the frame holds more than `size`
    }
  }
  if (hint != 0 || out_at != out.size() || in_at != stored.size()) {
    throw InputError(source, where,
                     "expected an lz4 frame of " + std::to_string(stored.size()) +
                         " bytes that decompresses to uncompressed_size " + std::to_string(size) +
                         ", got " + std::to_string(out_at) + " bytes from " +
                         std::to_string(in_at) + (hint != 0 ? " (the frame is cut short)" : ""));
  }
  return out;
}

std::string decompressed(const std::string& compression, std::string_view stored,
                         std::uint64_t size, const std::string& source, const std::string& where) {
  if (compression.empty()) {
    if (size != stored.size()) {
      throw InputError(source, where,
                       "expected uncompressed_size " + std::to_string(size) +
                           " to equal the records' length " + std::to_string(stored.size()));
    }
    return std::string(stored);
  }
  // Bounded before the buffer is made: a 4 GiB uncompressed_size is refused, not reserved.
  const std::uint64_t bound =
      std::min<std::uint64_t>(kMcapMaxChunkBytes, 1000 * std::uint64_t{stored.size()} + 65536);
  if (size > bound) {
    throw InputError(source, where,
                     "expected uncompressed_size at most " + std::to_string(bound) +
                         " (1000 times the stored " + std::to_string(stored.size()) +
                         " bytes, 1 GiB at most), got " + std::to_string(size));
  }
  if (compression == "lz4") {
    return lz4_frame(stored, size, source, where);
  }
  if (compression != "zstd") {
    throw InputError(source, where,
                     "expected compression \"\", \"zstd\" or \"lz4\", got \"" + compression + "\"");
  }
  std::string out(static_cast<std::size_t>(size), '\0');
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), stored.data(), stored.size());
  if (ZSTD_isError(n) || n != size) {
    throw InputError(source, where,
                     "expected a zstd frame that decompresses to uncompressed_size " +
                         std::to_string(size) + " (" +
                         (ZSTD_isError(n) ? std::string("zstd: ") + ZSTD_getErrorName(n)
                                          : "got " + std::to_string(n) + " bytes") +
                         ")");
  }
  return out;
}

class Reader {
 public:
  Reader(const std::string& source, const std::string& topic)
      : source_(source), wanted_(without_slash(topic)) {}

  McapTopic read(std::string_view file);

 private:
  // The records in `data` (the file, or a chunk's records at `chunk_at`).
  std::size_t records(std::string_view data, std::size_t from, std::int64_t chunk_at);
  void record(std::uint8_t op, std::string_view content, const std::string& where);
  void chunk(std::string_view content, std::size_t at, const std::string& where);
  void footer(std::string_view file, std::size_t at, std::string_view content,
              const std::string& where);
  McapTopic result() const;

  const std::string& source_;
  std::string wanted_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::set<std::uint16_t> wanted_channels_;
  std::vector<McapMessage> messages_;
  bool footer_seen_ = false;
};

std::string where_at(std::int64_t chunk_at, std::size_t off, std::uint8_t op) {
  return (chunk_at < 0 ? "byte " + std::to_string(off)
                       : "chunk at byte " + std::to_string(chunk_at) + ", byte " +
                             std::to_string(off) + " of its records") +
         " (" + record_name(op) + ")";
}

McapTopic Reader::read(std::string_view file) {
  if (file.size() < kMagic.size() || file.substr(0, kMagic.size()) != kMagic) {
    throw InputError(source_, "byte 0", "expected the MCAP magic \\x89MCAP0\\r\\n");
  }
  if (file.size() < 9 || static_cast<std::uint8_t>(file[8]) != kHeader) {
    throw InputError(source_, "byte 8", "expected a Header record after the magic");
  }
  const std::size_t end = records(file, kMagic.size(), -1);
  if (!footer_seen_) {
    throw InputError(source_, "byte " + std::to_string(end),
                     "expected a Footer record and the closing magic, the file ends there (cut "
                     "short?)");
  }
  return result();
}

std::size_t Reader::records(std::string_view data, std::size_t off, std::int64_t chunk_at) {
  while (off < data.size()) {
    const auto op = static_cast<std::uint8_t>(data[off]);
    const std::string where = where_at(chunk_at, off, op);
    if (data.size() - off < 9) {
      throw InputError(source_, where,
                       "expected an opcode and an 8-byte length, " +
                           std::to_string(data.size() - off) + " bytes are left");
    }
    Fields head(data.substr(off + 1, 8), source_, where);
    const std::uint64_t length = head.uint(8);
    if (length > data.size() - off - 9) {
      throw InputError(source_, where,
                       "expected a record of " + std::to_string(length) + " bytes within the " +
                           (chunk_at < 0 ? "file" : "chunk") + ", which has " +
                           std::to_string(data.size() - off - 9) + " bytes left");
    }
    const std::string_view content = data.substr(off + 9, static_cast<std::size_t>(length));
    if (chunk_at < 0 && op == kFooter) {
      footer(data, off, content, where);
      return off + 9 + static_cast<std::size_t>(length);
    }
    if (chunk_at < 0 && op == kChunk) {
      chunk(content, off, where);
    } else if (chunk_at < 0 && op == kDataEnd) {
      const auto crc = static_cast<std::uint32_t>(Fields(content, source_, where).uint(4));
      if (crc != 0 && crc != mcap_crc32(data.substr(0, off))) {
        throw InputError(source_, where,
                         "expected data_section_crc " + std::to_string(crc) +
                             " to be the CRC-32 of the bytes before it, it is " +
                             std::to_string(mcap_crc32(data.substr(0, off))));
      }
    } else {
      record(op, content, where);
    }
    off += 9 + static_cast<std::size_t>(length);
  }
  return off;
}

void Reader::record(std::uint8_t op, std::string_view content, const std::string& where) {
  Fields f(content, source_, where);
  if (op == kSchema) {
    const auto id = static_cast<std::uint16_t>(f.uint(2));
    Schema s;
    s.name = f.str();
    s.encoding = f.str();
    s.text = std::string(f.bytes(f.uint(4), "the schema data"));
    if (id == 0) {
      return;  // the specification: an id of zero is invalid and ignored
    }
    const auto [it, inserted] = schemas_.emplace(id, s);
    if (!inserted && !(it->second == s)) {
      throw InputError(source_, where,
                       "expected schema " + std::to_string(id) + " to equal its first record (" +
                           it->second.name + "), got " + s.name);
    }
  } else if (op == kChannel) {
    const auto id = static_cast<std::uint16_t>(f.uint(2));
    Channel c;
    c.schema_id = static_cast<std::uint16_t>(f.uint(2));
    c.topic = f.str();
    c.encoding = f.str();
    f.bytes(f.uint(4), "the metadata");
    if (c.schema_id != 0 && schemas_.count(c.schema_id) == 0) {
      throw InputError(source_, where,
                       "expected schema " + std::to_string(c.schema_id) + " of topic " + c.topic +
                           " before its channel");
    }
    const auto [it, inserted] = channels_.emplace(id, c);
    if (!inserted && !(it->second == c)) {
      throw InputError(source_, where,
                       "expected channel " + std::to_string(id) + " to equal its first record (" +
                           it->second.topic + "), got " + c.topic);
    }
    if (inserted && without_slash(c.topic) == wanted_) {
      wanted_channels_.insert(id);
    }
  } else if (op == kMessage) {
    const auto channel = static_cast<std::uint16_t>(f.uint(2));
    f.uint(4);  // sequence
    McapMessage m;
    m.log_time_ns = f.uint(8);
    m.publish_time_ns = f.uint(8);
    if (channels_.count(channel) == 0) {
      throw InputError(source_, where,
                       "expected a message on a channel defined before it, got channel " +
                           std::to_string(channel));
    }
    if (wanted_channels_.count(channel) != 0) {
      m.where = "message " + std::to_string(messages_.size()) + " (" + where + ")";
      m.data = std::string(f.rest());
      messages_.push_back(std::move(m));
    }
  } else if (op == kHeader) {
    f.str();  // profile
    f.str();  // library
  }
  // Index, attachment, statistics and metadata records are not needed to read in order.
}

void Reader::chunk(std::string_view content, std::size_t at, const std::string& where) {
  Fields f(content, source_, where);
  f.uint(8);  // message_start_time
  f.uint(8);  // message_end_time
  const std::uint64_t size = f.uint(8);
  const auto crc = static_cast<std::uint32_t>(f.uint(4));
  const std::string compression = f.str();
  const std::string_view stored = f.bytes(f.uint(8), "the records");
  const std::string records_bytes = decompressed(compression, stored, size, source_, where);
  if (crc != 0 && mcap_crc32(records_bytes) != crc) {
    throw InputError(source_, where,
                     "expected uncompressed_crc " + std::to_string(crc) +
                         " to be the CRC-32 of the chunk's records, it is " +
                         std::to_string(mcap_crc32(records_bytes)));
  }
  records(records_bytes, 0, static_cast<std::int64_t>(at));
}

void Reader::footer(std::string_view file, std::size_t at, std::string_view content,
                    const std::string& where) {
  Fields f(content, source_, where);
  const std::uint64_t summary_start = f.uint(8);
  f.uint(8);  // summary_offset_start
  const auto crc = static_cast<std::uint32_t>(f.uint(4));
  const std::size_t end = at + 9 + content.size();
  if (file.size() - end != kMagic.size() || file.substr(end) != kMagic) {
    throw InputError(source_, "byte " + std::to_string(end),
                     "expected the closing magic right after the Footer, the file's last bytes");
  }
  if (crc != 0 && summary_start != 0) {
    if (summary_start > at) {
      throw InputError(
          source_, where,
          "expected summary_start before the Footer, got " + std::to_string(summary_start));
    }
    // From the summary's start through the footer's summary_offset_start field.
    const std::string_view summed =
        file.substr(static_cast<std::size_t>(summary_start),
                    at + 9 + 16 - static_cast<std::size_t>(summary_start));
    if (mcap_crc32(summed) != crc) {
      throw InputError(source_, where,
                       "expected summary_crc " + std::to_string(crc) +
                           " to be the CRC-32 of the summary, it is " +
                           std::to_string(mcap_crc32(summed)));
    }
  }
  footer_seen_ = true;
}

McapTopic Reader::result() const {
  const std::string where = "topic /" + wanted_;
  if (wanted_channels_.empty()) {
    std::set<std::string> topics;
    for (const auto& [id, c] : channels_) {
      const auto s = schemas_.find(c.schema_id);
      topics.insert(c.topic + " (" + (s == schemas_.end() ? "no schema" : s->second.name) + ")");
    }
    std::string list;
    for (const auto& t : topics) {
      list += (list.empty() ? "" : ", ") + t;
    }
    throw InputError(source_, where,
                     "expected the topic in the file, which has " +
                         (list.empty() ? std::string("no topics") : list));
  }
  McapTopic out;
  const Channel& first = channels_.at(*wanted_channels_.begin());
  for (const std::uint16_t id : wanted_channels_) {
    const Channel& c = channels_.at(id);
    if (c.schema_id != first.schema_id || c.encoding != first.encoding) {
      throw InputError(source_, where, "expected one schema and encoding on the topic, got two");
    }
  }
  out.topic = first.topic;
  out.message_encoding = first.encoding;
  if (const auto s = schemas_.find(first.schema_id); s != schemas_.end()) {
    out.schema_name = s->second.name;
    out.schema_encoding = s->second.encoding;
    out.schema_text = s->second.text;
  }
  out.messages = messages_;
  if (out.messages.empty()) {
    throw InputError(source_, where, "expected messages on the topic, got none");
  }
  return out;
}

}  // namespace

std::uint32_t mcap_crc32(std::string_view bytes, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> kTable = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) {
        c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      }
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (const char ch : bytes) {
    crc = kTable[(crc ^ static_cast<unsigned char>(ch)) & 0xFFu] ^ (crc >> 8);
  }
  return ~crc;
}

bool is_mcap(std::string_view first_bytes) {
  return first_bytes.substr(0, kMagic.size()) == kMagic;
}

bool is_mcap_file(const std::string& path) {
  try {
    return is_mcap(read_file_head(path, kMagic.size()));
  } catch (const InputError&) {
    return false;
  }
}

McapTopic parse_mcap_topic(std::string_view bytes, const std::string& source,
                           const std::string& topic) {
  return Reader(source, topic).read(bytes);
}

McapTopic read_mcap_topic(const std::string& path, const std::string& topic) {
  const std::string bytes = read_binary_file(path, kMcapMaxBytes);
  return parse_mcap_topic(bytes, path, topic);
}

}  // namespace gaittrust::io
