#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/output_path.hpp>
#include <optional>

namespace gaittrust::io {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& step, int err) {
  throw OutputError("cannot write " + path + ": " + step + (step.empty() ? "" : ": ") +
                    std::strerror(err));
}

// The file a write to `path` lands in: symlinks followed (a dangling link's target is created).
std::string landing_path(const std::string& path) {
  std::error_code ec;
  fs::path p = path;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) {
      break;
    }
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

// Fault injection for the output-safety tests: with GAITTRUST_FAIL_OUTPUT_AFTER=N in the
// environment, every output after the first N this process stages fails as a full disk would,
// after its temporary file was opened and written.
bool injected_failure() {
  static const long limit = [] {
    const char* v = std::getenv("GAITTRUST_FAIL_OUTPUT_AFTER");
    return v != nullptr ? std::atol(v) : -1L;
  }();
  static std::atomic<long> staged{0};
  return limit >= 0 && staged.fetch_add(1) >= limit;
}

bool write_all(int fd, std::string_view content) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return true;
}

// A device, FIFO or socket takes the bytes in place: replacing /dev/null by a file would be wrong.
void write_in_place(const std::string& shown, const std::string& target, std::string_view content) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    fail(shown, "", errno);
  }
  if (!write_all(fd, content)) {
    const int err = errno;
    ::close(fd);
    fail(shown, "write", err);
  }
  ::close(fd);
}

// One staged output: a flushed temporary beside its target, or a special file written at commit.
struct Staged {
  std::string shown;   // the path the user gave
  std::string target;  // where it lands
  std::string tmp;     // "" for a special file
  std::string_view special_content;
};

Staged stage(const std::string& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  Staged s{path, landing_path(normalize_output_path(path)), "", {}};
  struct stat st {};
  const bool exists = ::stat(s.target.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) {
    throw OutputError("cannot write " + path + ": it is a folder");
  }
  if (exists && !S_ISREG(st.st_mode)) {
    s.special_content = content;
    return s;
  }
  s.tmp =
      s.target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
  const int fd = ::open(s.tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    fail(path, "", errno);
  }
  auto undo = [&](const char* step) {
    const int err = errno;
    ::close(fd);
    ::unlink(s.tmp.c_str());
    fail(path, step, err);
  };
  if (exists) {
    // Keep what the user set on the file they had: mode bits, and the owner where we may.
    if (::fchmod(fd, st.st_mode & 07777) != 0) {
      undo("fchmod");
    }
    if (::geteuid() == 0 && ::fchown(fd, st.st_uid, st.st_gid) != 0) {
      undo("fchown");
    }
  }
  if (!write_all(fd, content)) {
    undo("write");
  }
  if (injected_failure()) {
    errno = ENOSPC;
    undo("write (injected failure)");
  }
  if (::fsync(fd) != 0) {
    undo("fsync");
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(s.tmp.c_str());
    fail(path, "close", err);
  }
  return s;
}

void discard(const std::vector<Staged>& staged) {
  for (const auto& s : staged) {
    if (!s.tmp.empty()) {
      ::unlink(s.tmp.c_str());
    }
  }
}

void land(const std::vector<Staged>& staged) {
  for (std::size_t i = 0; i < staged.size(); ++i) {
    const Staged& s = staged[i];
    if (s.tmp.empty()) {
      write_in_place(s.shown, s.target, s.special_content);
    } else if (::rename(s.tmp.c_str(), s.target.c_str()) != 0) {
      const int err = errno;
      discard({staged.begin() + static_cast<long>(i), staged.end()});
      fail(s.shown, "rename", err);
    }
  }
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view content) {
  land({stage(path, content)});
}

void check_output_path(const std::string& path) {
  const std::string target = landing_path(normalize_output_path(path));
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      throw OutputError("cannot write " + path + ": it is a folder");
    }
    if (!S_ISREG(st.st_mode)) {
      if (::access(target.c_str(), W_OK) != 0) {
        fail(path, "", errno);
      }
      return;
    }
  }
  fs::path dir = fs::path(target).parent_path();
  if (dir.empty()) {
    dir = ".";
  }
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0) {
    throw OutputError("cannot write " + path + ": its folder " + dir.string() + " does not exist");
  }
  if (!S_ISDIR(ds.st_mode)) {
    throw OutputError("cannot write " + path + ": " + dir.string() + " is not a folder");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    fail(path, "its folder " + dir.string(), errno);
  }
}

void OutputBatch::add(std::string path, std::string content) {
  files_.emplace_back(std::move(path), std::move(content));
}

void OutputBatch::commit() {
  std::vector<Staged> staged;
  staged.reserve(files_.size());
  try {
    for (const auto& [path, content] : files_) {
      staged.push_back(stage(path, content));
    }
  } catch (...) {
    discard(staged);
    throw;
  }
  land(staged);
  files_.clear();
}

void replace_directory(const std::string& staged_given, const std::string& target_given) {
  const std::string staged = normalize_output_path(staged_given);
  const std::string target = normalize_output_path(target_given);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(staged.c_str(), target.c_str()) != 0) {
      fail(target, "rename", errno);
    }
    return;
  }
  if (!fs::is_directory(target, ec)) {
    throw OutputError("cannot write " + target + ": it exists and is not a folder");
  }
  // renameat2's exchange swaps the two names at once; the old contents then go.
  if (::renameat2(AT_FDCWD, staged.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
    fail(target, "exchange", errno);
  }
  fs::remove_all(staged, ec);
}

}  // namespace gaittrust::io
