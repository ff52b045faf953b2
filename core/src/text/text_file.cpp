#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <gaittrust/error.hpp>
#include <gaittrust/text/text_file.hpp>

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

std::string_view without_byte_order_marks(std::string_view text) {
  // Every leading mark, not one: a second one would stay at the start of the first line, which
  // our writers never write, so a file read and written would read back different (the g2o
  // fuzz target found it, 2026-12-22).
  while (text.substr(0, kByteOrderMark.size()) == kByteOrderMark) {
    text.remove_prefix(kByteOrderMark.size());
  }
  return text;
}

std::string_view checked_text(std::string_view text, const std::string& source) {
  text = without_byte_order_marks(text);
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    nul_byte(text, nul, source);
  }
  return text;
}

namespace {

constexpr int kWriterWaitMs = 2000;

// An input opened without blocking: open() of a FIFO with no writer would wait forever. A FIFO
// gets kWriterWaitMs for a writer to appear (bytes, or a writer that has not written yet); a
// terminal is refused. `first` holds bytes already read while waiting.
struct OpenInput {
  Fd file;
  struct stat st;
  std::string first;
};

OpenInput open_input(const std::string& path) {
  OpenInput in{Fd{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY)}, {}, {}};
  if (in.file.fd < 0) {
    throw InputError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  }
  if (::fstat(in.file.fd, &in.st) != 0) {
    throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(errno));
  }
  if (S_ISDIR(in.st.st_mode)) {
    throw InputError(path, "", "expected a file, got a directory");
  }
  if (::isatty(in.file.fd) == 1) {
    throw InputError(path, "", "expected a file, got a terminal");
  }
  if (S_ISFIFO(in.st.st_mode)) {
    char buf[1 << 16];
    for (int waited_ms = 0;;) {
      const ssize_t n = ::read(in.file.fd, buf, sizeof buf);
      if (n > 0) {
        in.first.assign(buf, static_cast<std::size_t>(n));
        break;
      }
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        break;  // a writer is there: it writes or ends, as `<(cmd)` does
      }
      if (n < 0 && errno != EINTR) {
        throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(errno));
      }
      if (n == 0) {
        if (waited_ms >= kWriterWaitMs) {
          throw InputError(path, "",
                           "expected a file, or a FIFO with a writer, got a FIFO that no program "
                           "wrote to within " +
                               std::to_string(kWriterWaitMs / 1000) + " s");
        }
        ::usleep(20 * 1000);
        waited_ms += 20;
      }
    }
  }
  // From here on reads wait for the data as usual (a writer is there, or it is a file or device).
  const int flags = ::fcntl(in.file.fd, F_GETFL);
  if (flags >= 0) {
    ::fcntl(in.file.fd, F_SETFL, flags & ~O_NONBLOCK);
  }
  return in;
}

// The whole file in chunks; after each chunk is appended, `check(out, chunk)` returns the limit in
// force (at most max_bytes), so a file past its limit ends within one chunk.
std::string read_whole(
    const std::string& path, std::size_t max_bytes,
    const std::function<std::size_t(std::string_view, std::string_view)>& check) {
  OpenInput in = open_input(path);
  auto too_large = [&](std::size_t limit) {
    throw InputError(
        path, "",
        limit == max_bytes
            ? "expected a file of at most " + size_text(max_bytes) + " for this format"
            : "expected " + std::to_string(limit) + " bytes as its header declares, got more");
  };
  std::string out;
  if (S_ISREG(in.st.st_mode)) {
    if (static_cast<unsigned long long>(in.st.st_size) > max_bytes) {
      too_large(max_bytes);
    }
    // One read into a buffer of the file's size: a stringstream copies a large file several times.
    out.reserve(static_cast<std::size_t>(in.st.st_size));
  }
  auto take = [&](std::string_view chunk) {
    if (out.size() + chunk.size() > max_bytes) {
      too_large(max_bytes);
    }
    out.append(chunk);
    const std::size_t limit = std::min(max_bytes, check(out, chunk));
    if (out.size() > limit) {
      too_large(limit);
    }
  };
  if (!in.first.empty()) {
    take(in.first);
  }
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(in.file.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) {
      break;
    }
    take(std::string_view(buf, static_cast<std::size_t>(n)));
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

std::string read_file_head(const std::string& path, std::size_t max_bytes) {
  OpenInput in = open_input(path);
  std::string out = in.first.substr(0, max_bytes);
  while (out.size() < max_bytes) {
    char buf[1 << 16];
    const ssize_t n = ::read(in.file.fd, buf, std::min(sizeof buf, max_bytes - out.size()));
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      throw InputError(path, "", std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (n == 0) {
      break;
    }
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

}  // namespace gaittrust::io
