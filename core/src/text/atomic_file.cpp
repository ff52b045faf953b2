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
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/live_temporaries.hpp>
#include <gaittrust/text/output_path.hpp>
#include <memory>
#include <optional>

namespace gaittrust::io {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& step, int err) {
  throw OutputError("cannot write " + path + ": " + step + (step.empty() ? "" : ": ") +
                    std::strerror(err));
}

// The file a write to `path` lands in: symlinks followed (a dangling link's target is created). A
// link that never ends (a loop, or more than 40 links) is refused: renaming over it would replace
// the link by a file.
std::string landing_path(const std::string& path) {
  std::error_code ec;
  fs::path p = path;
  for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path to = fs::read_symlink(p, ec);
    if (ec || hops == 40) {
      throw OutputError(
          "cannot write " + path + ": " +
          (ec ? "cannot read the link " + p.string() + ": " + ec.message()
              : std::string("its symlinks form a loop (or a chain of more than 40)")));
    }
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0 && errno == ELOOP) {
    throw OutputError("cannot write " + path + ": its folder's symlinks form a loop");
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

// For the signal tests: with GAITTRUST_STALL_OUTPUT_S=N, every temporary waits N seconds after it
// is written (a slow disk's long write), so a test can signal the process while it is live.
void injected_stall() {
  static const unsigned seconds = [] {
    const char* v = std::getenv("GAITTRUST_STALL_OUTPUT_S");
    return v != nullptr ? static_cast<unsigned>(std::atoi(v)) : 0u;
  }();
  for (unsigned left = seconds; left > 0;) {
    left = ::sleep(left);
  }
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
  std::unique_ptr<LiveTemporary> live;  // removed on SIGTERM, SIGINT, SIGHUP until it lands
};

Staged stage(const std::string& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  Staged s{path, landing_path(normalize_output_path(path)), "", {}, nullptr};
  struct stat st {};
  const bool exists = ::stat(s.target.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) {
    throw OutputError("cannot write " + path + ": it is a folder");
  }
  if (exists && !S_ISREG(st.st_mode)) {
    s.special_content = content;
    return s;
  }
  s.tmp = temporary_path_beside(
      s.target, ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1)));
  s.live = std::make_unique<LiveTemporary>(s.tmp, LiveTemporary::Kind::file);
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
  if (!write_all(fd, content)) {
    undo("write");
  }
  if (injected_failure()) {
    errno = ENOSPC;
    undo("write (injected failure)");
  }
  injected_stall();
  if (exists) {
    // Keep what the user set on the file they had: the owner where we may, and every mode bit.
    // After the write, which clears set-user-ID and set-group-ID (as fchown does).
    if (::geteuid() == 0 && ::fchown(fd, st.st_uid, st.st_gid) != 0) {
      undo("fchown");
    }
    if (::fchmod(fd, st.st_mode & 07777) != 0) {
      undo("fchmod");
    }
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

void discard(std::vector<Staged>& staged, std::size_t from = 0) {
  for (std::size_t i = from; i < staged.size(); ++i) {
    if (!staged[i].tmp.empty()) {
      ::unlink(staged[i].tmp.c_str());
    }
  }
}

void land(std::vector<Staged>& staged) {
  for (std::size_t i = 0; i < staged.size(); ++i) {
    Staged& s = staged[i];
    if (s.tmp.empty()) {
      write_in_place(s.shown, s.target, s.special_content);
    } else if (::rename(s.tmp.c_str(), s.target.c_str()) != 0) {
      const int err = errno;
      discard(staged, i);
      fail(s.shown, "rename", err);
    }
  }
}

// What identifies the file a write to `path` replaces: the folder (links and "." resolved) and the
// name in it.
fs::path landing_identity(const std::string& path) {
  const fs::path target = fs::absolute(landing_path(path));
  std::error_code ec;
  const fs::path dir = fs::weakly_canonical(target.parent_path(), ec);
  return (ec ? target.parent_path() : dir) / target.filename();
}

// A device or FIFO takes every write in place (nothing is lost when two outputs name it).
bool is_special(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

}  // namespace

void write_file_atomically(const std::string& path, std::string_view content) {
  std::vector<Staged> staged;
  staged.push_back(stage(path, content));
  land(staged);
}

bool same_output_file(const std::string& a, const std::string& b) {
  if (is_special(a) || is_special(b)) {
    return false;
  }
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0) {
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;  // hard links too
  }
  return landing_identity(a) == landing_identity(b);
}

void check_output_paths(const std::vector<NamedOutput>& outputs) {
  auto is_file = [](const NamedOutput& o) { return !o.path.empty() && o.path != "-"; };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    if (!is_file(outputs[i])) {
      continue;
    }
    check_output_path(outputs[i].path);
    for (std::size_t j = 0; j < i; ++j) {
      if (is_file(outputs[j]) && same_output_file(outputs[j].path, outputs[i].path)) {
        throw InputError(outputs[i].option, "",
                         "expected a file other than " + outputs[j].option + "'s (" +
                             outputs[j].path + "), got " + outputs[i].path +
                             ", the same file: one output would be lost");
      }
    }
  }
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
  // Two outputs in one file: the second rename would silently replace the first.
  for (std::size_t i = 0; i < files_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (same_output_file(files_[j].first, files_[i].first)) {
        throw OutputError("cannot write " + files_[i].first + ": it is the same file as " +
                          files_[j].first + ", which this command also writes");
      }
    }
  }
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
