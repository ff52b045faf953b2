#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <gaittrust/error.hpp>
#include <gaittrust/io/text_file.hpp>

namespace gaittrust::io {

namespace {

constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

std::string size_text(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 30) && bytes % (std::size_t{1} << 30) == 0) {
    return std::to_string(bytes >> 30) + " GiB";
  }
  return std::to_string(bytes >> 20) + " MiB";
}

[[noreturn]] void nul_byte(std::string_view text, std::size_t at, const std::string& source) {
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
  throw InputError(source, "line " + std::to_string(line),
                   "expected text, got a NUL byte (byte " + std::to_string(at) + ")");
}

struct Fd {
  int fd;
  ~Fd() { ::close(fd); }
};

}  // namespace

std::string_view checked_text(std::string_view text, const std::string& source) {
  if (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    nul_byte(text, nul, source);
  }
  return text;
}

namespace {

// The whole file in chunks; after each chunk is appended, `check(out, chunk)` returns the limit in
// force (at most max_bytes), so a file past its limit ends within one chunk.
std::string read_whole(
    const std::string& path, std::size_t max_bytes,
    const std::function<std::size_t(std::string_view, std::string_view)>& check) {
  const Fd file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) {
    throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  }
  auto too_large = [&](std::size_t limit) {
    throw InputError(
        path, "",
        limit == max_bytes
            ? "expected a file of at most " + size_text(max_bytes) + " for this format"
            : "expected " + std::to_string(limit) + " bytes as its header declares, got more");
  };
  std::string out;
  struct stat st {};
  if (::fstat(file.fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    throw InputError(path, "", "expected a file, got a directory");
  }
  if (S_ISREG(st.st_mode)) {
    if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
      too_large(max_bytes);
    }
    // One read into a buffer of the file's size: a stringstream copies a large file several times.
    out.reserve(static_cast<std::size_t>(st.st_size));
  }
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(file.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) {
      break;
    }
    const std::string_view chunk(buf, static_cast<std::size_t>(n));
    if (out.size() + chunk.size() > max_bytes) {
      too_large(max_bytes);
    }
    out.append(chunk);
    const std::size_t limit = std::min(max_bytes, check(out, chunk));
    if (out.size() > limit) {
      too_large(limit);
    }
  }
  return out;
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::string out = read_whole(path, max_bytes, [&](std::string_view all, std::string_view chunk) {
    // Checked as it arrives, so /dev/zero stops at its first block.
    if (const auto nul = chunk.find('\0'); nul != std::string_view::npos) {
      nul_byte(all, all.size() - chunk.size() + nul, path);
    }
    return max_bytes;
  });
  if (std::string_view(out).substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    out.erase(0, kByteOrderMark.size());
  }
  return out;
}

std::string read_binary_file(const std::string& path, std::size_t max_bytes,
                             const std::function<std::size_t(std::string_view)>& limit) {
  return read_whole(path, max_bytes, [&](std::string_view all, std::string_view) {
    return limit ? limit(all) : max_bytes;
  });
}

}  // namespace gaittrust::io
