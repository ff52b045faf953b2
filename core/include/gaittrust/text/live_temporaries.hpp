#pragma once
// The temporaries of writes in progress (atomic_file.cpp's files, simulate's staged folder) and
// what becomes of them when the process is ended by SIGTERM, SIGINT or SIGHUP: while one is live,
// a handler for each of these signals (one left at its default action) removes every live
// temporary and raises the signal again with its default action, so the process ends as the
// signal says and leaves the old outputs and nothing beside them. The handler only reads a fixed
// table and calls unlink/unlinkat (async-signal-safe); a program's own handlers are left alone.
#include <string>

namespace gaittrust::io {

// A name for a temporary beside `target` (same folder): the target's file name followed by
// `suffix`, the name cut (at a character boundary) so that it fits NAME_MAX (255 bytes) whatever
// the target's name is.
std::string temporary_path_beside(const std::string& target, const std::string& suffix);

// Registers `path` (a file, or a folder removed with what it holds) for the removal above, from
// construction to destruction. Register before creating the temporary: a signal in between finds
// nothing to remove. The owner renames or removes the temporary itself; the destructor only
// forgets it.
class LiveTemporary {
 public:
  enum class Kind { file, folder };
  LiveTemporary(const std::string& path, Kind kind);
  ~LiveTemporary();
  LiveTemporary(const LiveTemporary&) = delete;
  LiveTemporary& operator=(const LiveTemporary&) = delete;

 private:
  int slot_;  // -1: the table was full (the temporary is then not removed on a signal)
};

}  // namespace gaittrust::io
