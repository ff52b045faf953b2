#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/bag_topic_rows.hpp>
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
  // Bounded before the buffer is made: a 4 GiB uncompressed_size is refused, not reserved. The
  // ROS 1 bags' rule: 1000 times the stored bytes, 64 MiB at least (a chunk of black camera
  // images compresses far better than 1000:1), 1 GiB at most.
  const std::uint64_t bound = std::min<std::uint64_t>(
      kMcapMaxChunkBytes,
      std::max<std::uint64_t>(std::uint64_t{64} << 20, 1000 * std::uint64_t{stored.size()}));
  if (size > bound) {
    throw InputError(source, where,
                     "expected uncompressed_size at most " + std::to_string(bound) +
                         " (1000 times the stored " + std::to_string(stored.size()) +
                         " bytes, 64 MiB at least, 1 GiB at most), got " + std::to_string(size));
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

// Where the bytes come from: the file, read a record at a time (a bag that also holds camera
// images is never held whole), or bytes already in memory (tests, the fuzz target).
class Bytes {
 public:
  virtual ~Bytes() = default;
  virtual std::uint64_t size() const = 0;
  virtual std::string read(std::uint64_t at, std::size_t n) = 0;  // exactly n bytes
};

class MemoryBytes final : public Bytes {
 public:
  explicit MemoryBytes(std::string_view b) : b_(b) {}
  std::uint64_t size() const override { return b_.size(); }
  std::string read(std::uint64_t at, std::size_t n) override {
    return std::string(b_.substr(static_cast<std::size_t>(at), n));
  }

 private:
  std::string_view b_;
};

class FileBytes final : public Bytes {
 public:
  explicit FileBytes(const std::string& path) : path_(path), f_(path, std::ios::binary) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::is_regular_file(status) || !f_) {
      throw InputError(path, "",
                       "expected a readable regular file (an MCAP file is read by seeking)");
    }
    size_ = std::filesystem::file_size(path, ec);
    if (ec) {
      throw InputError(path, "", "expected a readable regular file: " + ec.message());
    }
  }
  std::uint64_t size() const override { return size_; }
  std::string read(std::uint64_t at, std::size_t n) override {
    std::string out(n, '\0');
    f_.clear();
    f_.seekg(static_cast<std::streamoff>(at));
    f_.read(out.data(), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(f_.gcount()) != n) {
      throw InputError(path_, "byte " + std::to_string(at),
                       "expected " + std::to_string(n) +
                           " bytes to read there (the file changed "
                           "while it was read?)");
    }
    return out;
  }

 private:
  const std::string& path_;
  std::ifstream f_;
  std::uint64_t size_ = 0;
};

// Records read whole (Schema, Channel, Message, Chunk...) are at most this; others are read
// past in blocks.
constexpr std::uint64_t kMaxWholeRecordBytes = std::uint64_t{1} << 30;
constexpr std::size_t kBlockBytes = std::size_t{1} << 20;

class Reader {
 public:
  Reader(const std::string& source, const std::string& topic)
      : source_(source), wanted_(without_leading_slash(topic)) {}

  McapTopic read(Bytes& in);

 private:
  // One top-level record at `off` of `length` bytes after its 9-byte head.
  void top_record(Bytes& in, std::uint64_t off, std::uint8_t op, std::uint64_t length,
                  const std::string& where);
  // The records inside a chunk's (decompressed) records.
  void chunk_records(std::string_view data, std::uint64_t chunk_at);
  void record(std::uint8_t op, std::string_view content, const std::string& where);
  void chunk(std::string_view content, std::uint64_t at, const std::string& where);
  void footer(Bytes& in, std::uint64_t at, std::uint64_t length, const std::string& where);
  // The CRC of the data section so far (until Data End).
  void sum(std::string_view b) {
    if (!data_ended_) {
      crc_ = mcap_crc32(b, crc_);
    }
  }
  McapTopic result() const;

  const std::string& source_;
  std::string wanted_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::set<std::uint16_t> wanted_channels_;
  std::vector<McapMessage> messages_;
  std::uint32_t crc_ = 0;
  bool data_ended_ = false;
};

std::string where_at(std::int64_t chunk_at, std::uint64_t off, std::uint8_t op) {
  return (chunk_at < 0 ? "byte " + std::to_string(off)
                       : "chunk at byte " + std::to_string(chunk_at) + ", byte " +
                             std::to_string(off) + " of its records") +
         " (" + record_name(op) + ")";
}

std::uint64_t le64(std::string_view b) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) {
    v |= std::uint64_t{static_cast<unsigned char>(b[i])} << (8 * i);
  }
  return v;
}

McapTopic Reader::read(Bytes& in) {
  const std::uint64_t size = in.size();
  if (size < kMagic.size() || in.read(0, kMagic.size()) != kMagic) {
    throw InputError(source_, "byte 0", "expected the MCAP magic \\x89MCAP0\\r\\n");
  }
  sum(kMagic);
  for (std::uint64_t off = kMagic.size(); off < size;) {
    if (size - off < 9) {
      throw InputError(source_, "byte " + std::to_string(off),
                       "expected a record's opcode and 8-byte length, " +
                           std::to_string(size - off) + " bytes are left");
    }
    const std::string head = in.read(off, 9);
    const auto op = static_cast<std::uint8_t>(head[0]);
    const std::uint64_t length = le64(std::string_view(head).substr(1));
    const std::string where = where_at(-1, off, op);
    if (off == kMagic.size() && op != kHeader) {
      throw InputError(source_, where, "expected a Header record after the magic");
    }
    if (length > size - off - 9) {
      throw InputError(source_, where,
                       "expected a record of " + std::to_string(length) +
                           " bytes within the file, which has " + std::to_string(size - off - 9) +
                           " bytes left");
    }
    if (op == kFooter) {
      footer(in, off, length, where);
      return result();
    }
    if (op != kDataEnd) {
      sum(head);  // the data section's CRC covers every byte before the Data End record
    }
    top_record(in, off, op, length, where);
    off += 9 + length;
  }
  throw InputError(source_, "byte " + std::to_string(size),
                   "expected a Footer record and the closing magic, the file ends there (cut "
                   "short?)");
}

void Reader::top_record(Bytes& in, std::uint64_t off, std::uint8_t op, std::uint64_t length,
                        const std::string& where) {
  const bool whole = op == kHeader || op == kSchema || op == kChannel || op == kMessage ||
                     op == kChunk || op == kDataEnd;
  if (!whole) {  // read past; in blocks while the data section's CRC needs its bytes
    for (std::uint64_t done = 0; !data_ended_ && done < length;) {
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBlockBytes, length - done));
      sum(in.read(off + 9 + done, n));
      done += n;
    }
    return;
  }
  if (length > kMaxWholeRecordBytes) {
    throw InputError(
        source_, where,
        "expected a record of at most 1 GiB, got " + std::to_string(length) + " bytes");
  }
  const std::string content = in.read(off + 9, static_cast<std::size_t>(length));
  if (op == kDataEnd) {
    const auto crc = static_cast<std::uint32_t>(Fields(content, source_, where).uint(4));
    if (crc != 0 && !data_ended_ && crc != crc_) {
      throw InputError(source_, where,
                       "expected data_section_crc " + std::to_string(crc) +
                           " to be the CRC-32 of the bytes before it, it is " +
                           std::to_string(crc_));
    }
    data_ended_ = true;
    return;
  }
  sum(content);
  if (op == kChunk) {
    chunk(content, off, where);
  } else {
    record(op, content, where);
  }
}

void Reader::chunk_records(std::string_view data, std::uint64_t chunk_at) {
  for (std::size_t off = 0; off < data.size();) {
    const auto op = static_cast<std::uint8_t>(data[off]);
    const std::string where = where_at(static_cast<std::int64_t>(chunk_at), off, op);
    if (data.size() - off < 9) {
      throw InputError(source_, where,
                       "expected an opcode and an 8-byte length, " +
                           std::to_string(data.size() - off) + " bytes are left");
    }
    const std::uint64_t length = le64(data.substr(off + 1, 8));
    if (length > data.size() - off - 9) {
      throw InputError(source_, where,
                       "expected a record of " + std::to_string(length) +
                           " bytes within the chunk, which has " +
                           std::to_string(data.size() - off - 9) + " bytes left");
    }
    record(op, data.substr(off + 9, static_cast<std::size_t>(length)), where);
    off += 9 + static_cast<std::size_t>(length);
  }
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
    if (inserted && without_leading_slash(c.topic) == wanted_) {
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

void Reader::chunk(std::string_view content, std::uint64_t at, const std::string& where) {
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
  chunk_records(records_bytes, at);
}

void Reader::footer(Bytes& in, std::uint64_t at, std::uint64_t length, const std::string& where) {
  if (length > 4096) {
    throw InputError(source_, where,
                     "expected a Footer of 20 bytes, got " + std::to_string(length));
  }
  const std::string content = in.read(at + 9, static_cast<std::size_t>(length));
  Fields f(content, source_, where);
  const std::uint64_t summary_start = f.uint(8);
  f.uint(8);  // summary_offset_start
  const auto crc = static_cast<std::uint32_t>(f.uint(4));
  const std::uint64_t end = at + 9 + length;
  if (in.size() - end != kMagic.size() || in.read(end, kMagic.size()) != kMagic) {
    throw InputError(source_, "byte " + std::to_string(end),
                     "expected the closing magic right after the Footer, the file's last bytes");
  }
  if (crc == 0 || summary_start == 0) {
    return;
  }
  if (summary_start > at) {
    throw InputError(
        source_, where,
        "expected summary_start before the Footer, got " + std::to_string(summary_start));
  }
  // From the summary's start through the footer's summary_offset_start field.
  std::uint32_t sum = 0;
  for (std::uint64_t p = summary_start; p < at;) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBlockBytes, at - p));
    sum = mcap_crc32(in.read(p, n), sum);
    p += n;
  }
  sum = mcap_crc32(in.read(at, 9 + 16), sum);
  if (sum != crc) {
    throw InputError(source_, where,
                     "expected summary_crc " + std::to_string(crc) +
                         " to be the CRC-32 of the summary, it is " + std::to_string(sum));
  }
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
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return false;  // a bag is a regular file: the ROS 1 reader says so
  }
  try {
    return is_mcap(read_file_head(path, kMagic.size()));
  } catch (const InputError&) {
    return false;
  }
}

std::string mcap_file_of_folder(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) {
    return path;
  }
  std::vector<std::string> found;
  for (const auto& e : std::filesystem::directory_iterator(path, ec)) {
    if (e.path().extension() == ".mcap" && e.is_regular_file(ec)) {
      found.push_back(e.path().string());
    }
  }
  std::sort(found.begin(), found.end());
  if (found.size() == 1) {
    return found.front();
  }
  std::string list;
  for (const auto& f : found) {
    list += (list.empty() ? "" : ", ") + f;
  }
  throw InputError(path, "",
                   found.empty() ? std::string("expected a bag file, or a rosbag2 folder with "
                                               "its .mcap file, got a folder without one")
                                 : "expected one .mcap file in the rosbag2 folder (a split bag is "
                                   "not joined: pass one file), got " +
                                       list);
}

McapTopic parse_mcap_topic(std::string_view bytes, const std::string& source,
                           const std::string& topic) {
  MemoryBytes in(bytes);
  return Reader(source, topic).read(in);
}

McapTopic read_mcap_topic(const std::string& path, const std::string& topic) {
  FileBytes in(path);
  return Reader(path, topic).read(in);
}

}  // namespace gaittrust::io
