#pragma once
// Every file gaittrust writes goes to a temporary file in the same directory first, is flushed
// to disk, and is then renamed into place: a failed or interrupted write leaves the old file.
// Where the write lands: a symlink is followed to its target (the link stays a link); a device or
// a FIFO is written in place (never replaced by a regular file); a regular file that exists keeps
// its permission bits (all of 07777, set-user-ID included; for root, its owner too); a new file
// gets 0666 less the umask. A symlink loop is refused. The temporary's name fits NAME_MAX whatever
// the target's, and it is removed if SIGTERM, SIGINT or SIGHUP ends the process
// (live_temporaries.hpp).
#include <string>
#include <string_view>
#include <utility>
#include <vector>
// read_text_file lives beside it; most readers include this header for both.
#include <gaittrust/text/text_file.hpp>

namespace gaittrust::io {

// Throws OutputError; the target is untouched on failure.
void write_file_atomically(const std::string& path, std::string_view content);

// Throws OutputError if `path` cannot be written: its folder is missing or not writable, or the
// path is a folder. Commands check every output this way before they compute or write anything.
void check_output_path(const std::string& path);

// Whether writes to `a` and `b` would land in one file (through symlinks, "./", "..", hard
// links). A device or FIFO is never "the same file": it takes every write in place.
bool same_output_file(const std::string& a, const std::string& b);

// One output of a command: the option that names it and its path ("" or "-": not a file).
struct NamedOutput {
  std::string option;
  std::string path;
};

// The one check of a command's outputs before any work: check_output_path for each file, and no
// two of them the same file (one would be lost): InputError naming the later option.
void check_output_paths(const std::vector<NamedOutput>& outputs);

// The outputs of one command, all or nothing: commit() stages every file as a temporary beside
// its target (flushed), and only when all are staged renames them into place; if any fails,
// every temporary is removed and every target is left as it was. Two paths of one file are an
// OutputError before anything is staged.
class OutputBatch {
 public:
  void add(std::string path, std::string content);
  bool empty() const { return files_.empty(); }
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

// Replaces the folder `target` by the folder `staged` (same parent) in one step, so a reader sees
// the old folder or the new one, never a mix; the old folder is then removed. A missing target is
// simply created by the rename. Throws OutputError.
void replace_directory(const std::string& staged, const std::string& target);

}  // namespace gaittrust::io
