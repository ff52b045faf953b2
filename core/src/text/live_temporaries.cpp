#include <dirent.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <gaittrust/text/live_temporaries.hpp>
#include <mutex>

namespace gaittrust::io {

namespace {

constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};

// One slot a live temporary. state: 0 free, 1 being filled or emptied, 2 live (the handler reads
// the path only then). Fixed storage: the handler must not touch the heap.
struct Slot {
  std::atomic<int> state{0};
  bool folder = false;
  char path[PATH_MAX] = {};
};
constexpr int kSlots = 64;
std::array<Slot, kSlots> g_slots;

std::mutex g_install_mutex;
int g_live = 0;                              // registrations, under g_install_mutex
bool g_installed[std::size(kSignals)] = {};  // which handlers are ours

// Removes a folder and what it holds, with system calls only (no allocation, no locks).
void remove_tree_at(int dirfd, const char* name, int depth) {
  if (::unlinkat(dirfd, name, 0) == 0 || errno != EISDIR || depth > 16) {
    return;
  }
  const int fd = ::openat(dirfd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    return;
  }
  alignas(8) char buf[4096];
  // Entries removed while the folder is read may hide others: read again until a pass is empty.
  for (int pass = 0; pass < 8; ++pass) {
    bool any = false;
    ::lseek(fd, 0, SEEK_SET);
    for (ssize_t n; (n = ::getdents64(fd, buf, sizeof buf)) > 0;) {
      for (ssize_t off = 0; off < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + off);
        off += d->d_reclen;
        if (std::strcmp(d->d_name, ".") != 0 && std::strcmp(d->d_name, "..") != 0) {
          any = true;
          remove_tree_at(fd, d->d_name, depth + 1);
        }
      }
    }
    if (!any) {
      break;
    }
  }
  ::close(fd);
  ::unlinkat(dirfd, name, AT_REMOVEDIR);
}

extern "C" void remove_live_temporaries(int sig) {
  const int saved_errno = errno;
  for (Slot& s : g_slots) {
    if (s.state.load() == 2) {
      if (s.folder) {
        remove_tree_at(AT_FDCWD, s.path, 0);
      } else {
        ::unlink(s.path);
      }
    }
  }
  // The default action ends the process once this handler returns (the signal is blocked here).
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
  errno = saved_errno;
}

void install_handlers() {
  for (std::size_t i = 0; i < std::size(kSignals); ++i) {
    struct sigaction old {};
    if (::sigaction(kSignals[i], nullptr, &old) != 0 || old.sa_handler != SIG_DFL ||
        (old.sa_flags & SA_SIGINFO) != 0) {
      continue;  // ignored (nohup) or the program's own: not ours to change
    }
    struct sigaction ours {};
    ours.sa_handler = remove_live_temporaries;
    sigemptyset(&ours.sa_mask);
    for (const int other : kSignals) {
      sigaddset(&ours.sa_mask, other);
    }
    g_installed[i] = ::sigaction(kSignals[i], &ours, nullptr) == 0;
  }
}

void restore_handlers() {
  for (std::size_t i = 0; i < std::size(kSignals); ++i) {
    struct sigaction now {};
    if (g_installed[i] && ::sigaction(kSignals[i], nullptr, &now) == 0 &&
        now.sa_handler == remove_live_temporaries) {
      struct sigaction dfl {};
      dfl.sa_handler = SIG_DFL;
      sigemptyset(&dfl.sa_mask);
      ::sigaction(kSignals[i], &dfl, nullptr);
    }
    g_installed[i] = false;
  }
}

}  // namespace

std::string temporary_path_beside(const std::string& target, const std::string& suffix) {
  const auto slash = target.rfind('/');
  const std::size_t name_at = slash == std::string::npos ? 0 : slash + 1;
  std::size_t keep = target.size() - name_at;
  const std::size_t room = NAME_MAX > suffix.size() ? NAME_MAX - suffix.size() : 0;
  if (keep > room) {
    keep = room;
    // Not in the middle of a UTF-8 character: back over continuation bytes.
    while (keep > 0 && (static_cast<unsigned char>(target[name_at + keep]) & 0xC0) == 0x80) {
      --keep;
    }
  }
  return target.substr(0, name_at + keep) + suffix;
}

LiveTemporary::LiveTemporary(const std::string& path, Kind kind) : slot_(-1) {
  {
    const std::lock_guard<std::mutex> lock(g_install_mutex);
    if (g_live++ == 0) {
      install_handlers();
    }
  }
  if (path.size() >= PATH_MAX) {
    return;  // the file cannot be created under this name anyway
  }
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_slots[i].state.compare_exchange_strong(expected, 1)) {
      g_slots[i].folder = kind == Kind::folder;
      std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
      g_slots[i].state.store(2);
      slot_ = i;
      return;
    }
  }
}

LiveTemporary::~LiveTemporary() {
  if (slot_ >= 0) {
    g_slots[slot_].state.store(0);
  }
  const std::lock_guard<std::mutex> lock(g_install_mutex);
  if (--g_live == 0) {
    restore_handlers();
  }
}

}  // namespace gaittrust::io
