#include <cmath>
#include <cstdio>
#include <gaittrust/io/evo_result_file.hpp>
#include <gaittrust/text/npy_array.hpp>
#include <gaittrust/text/python_float.hpp>
#include <gaittrust/text/zip_archive.hpp>

namespace gaittrust::io {

namespace {

void append_u16_escape(std::string& out, unsigned v) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\u%04x", v);
  out += buf;
}

// The code point of the UTF-8 sequence at text[i] (advancing i), or -1 for a byte that starts no
// valid sequence (i advances by one).
long decode_utf8(const std::string& text, std::size_t& i) {
  const auto b0 = static_cast<unsigned char>(text[i]);
  int len = b0 < 0x80 ? 1 : (b0 >> 5) == 6 ? 2 : (b0 >> 4) == 14 ? 3 : (b0 >> 3) == 30 ? 4 : 0;
  if (len == 0 || i + static_cast<std::size_t>(len) > text.size()) {
    ++i;
    return -1;
  }
  long cp = len == 1 ? b0 : b0 & (0x7F >> len);
  for (int k = 1; k < len; ++k) {
    const auto b = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
    if ((b >> 6) != 2) {
      ++i;
      return -1;
    }
    cp = (cp << 6) | (b & 0x3F);
  }
  static const long kMin[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMin[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
    ++i;
    return -1;
  }
  i += static_cast<std::size_t>(len);
  return cp;
}

std::string stats_json(const ErrorStatistics& s) {
  // evo's StatisticsType order.
  const std::pair<const char*, double> items[] = {
      {"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
      {"min", s.min},   {"max", s.max},   {"sse", s.sse}};
  std::string out = "{";
  for (const auto& [name, v] : items) {
    out += (out.size() > 1 ? ", " : "") + python_json_string(name) + ": ";
    // json.dumps writes NaN and Infinity for the non-finite floats.
    out += std::isnan(v)   ? "NaN"
           : std::isinf(v) ? (v < 0 ? "-Infinity" : "Infinity")
                           : format_python_float(v);
  }
  return out + "}";
}

}  // namespace

std::string python_json_string(const std::string& text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = i;
    const long cp = decode_utf8(text, i);
    if (cp < 0) {
      append_u16_escape(out, 0xDC00 + static_cast<unsigned char>(text[at]));
      continue;
    }
    switch (cp) {
      case '"':
        out += "\\\"";
        continue;
      case '\\':
        out += "\\\\";
        continue;
      case '\n':
        out += "\\n";
        continue;
      case '\r':
        out += "\\r";
        continue;
      case '\t':
        out += "\\t";
        continue;
      case '\b':
        out += "\\b";
        continue;
      case '\f':
        out += "\\f";
        continue;
      default:
        break;
    }
    if (cp < 0x20 || cp > 0x7E) {
      if (cp >= 0x10000) {
        const long v = cp - 0x10000;
        append_u16_escape(out, static_cast<unsigned>(0xD800 + (v >> 10)));
        append_u16_escape(out, static_cast<unsigned>(0xDC00 + (v & 0x3FF)));
      } else {
        append_u16_escape(out, static_cast<unsigned>(cp));
      }
    } else {
      out += static_cast<char>(cp);
    }
  }
  return out + "\"";
}

std::string format_evo_statistics(const EvoResult& r) {
  std::string out = r.title + "\n\n";
  const std::pair<const char*, double> sorted[] = {
      {"max", r.stats.max}, {"mean", r.stats.mean}, {"median", r.stats.median},
      {"min", r.stats.min}, {"rmse", r.stats.rmse}, {"sse", r.stats.sse},
      {"std", r.stats.std}};
  char line[128];
  for (const auto& [name, v] : sorted) {
    std::snprintf(line, sizeof line, "%10s\t%.6f\n", name, v);
    out += line;
  }
  return out;
}

std::string format_evo_result_zip(const EvoResult& r, const EvoOptions& o) {
  std::vector<ZipEntry> entries;
  entries.push_back({"info.json", "{\"title\": " + python_json_string(r.title) +
                                      ", \"ref_name\": " + python_json_string(o.ref_name) +
                                      ", \"est_name\": " + python_json_string(o.est_name) +
                                      ", \"label\": " + python_json_string(r.label) + "}"});
  entries.push_back({"stats.json", stats_json(r.stats)});
  auto vec = [&](const char* name, const std::vector<double>& v) {
    entries.push_back({std::string(name) + ".npy", format_npy_float64(v, {v.size()})});
  };
  vec("error_array", r.error);
  if (r.stamped) {
    vec("seconds_from_start", r.seconds_from_start);
    vec("timestamps", r.timestamps);
    vec("distances_from_start", r.distances_from_start);
    vec("distances", r.distances);
  }
  if (r.alignment) {
    std::vector<double> m;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        m.push_back((*r.alignment)(i, j));
      }
    }
    entries.push_back({"alignment_transformation_sim3.npy", format_npy_float64(m, {4, 4})});
  }
  return format_zip_stored(entries);
}

}  // namespace gaittrust::io
