// Where writes land: through symlinks, in place on devices and FIFOs, keeping permissions; and
// several outputs of one command all or nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/live_temporaries.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "../support/scratch_files.hpp"

namespace {

namespace fs = std::filesystem;
using gaittrust::OutputError;
namespace io = gaittrust::io;

using test_support::fresh_dir;
using test_support::slurp;

void put(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::size_t entries(const fs::path& d) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), {}));
}

TEST(AtomicWriteTarget, SymlinkIsWrittenThroughAndStaysALink) {
  const fs::path d = fresh_dir("symlink");
  put(d / "real.txt", "old");
  fs::create_symlink("real.txt", d / "link.txt");
  io::write_file_atomically((d / "link.txt").string(), "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link.txt")));
  EXPECT_EQ(slurp(d / "real.txt"), "new");
  EXPECT_EQ(entries(d), 2u);  // no temporary left
}

TEST(AtomicWriteTarget, DanglingSymlinkCreatesItsTarget) {
  const fs::path d = fresh_dir("dangling");
  fs::create_symlink("made.txt", d / "link.txt");
  io::write_file_atomically((d / "link.txt").string(), "x");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "link.txt")));
  EXPECT_EQ(slurp(d / "made.txt"), "x");
}

TEST(AtomicWriteTarget, PermissionsOfAnExistingFileAreKept) {
  const fs::path d = fresh_dir("mode");
  put(d / "secret.json", "old");
  ASSERT_EQ(::chmod((d / "secret.json").c_str(), 0600), 0);
  io::write_file_atomically((d / "secret.json").string(), "new");
  struct stat st {};
  ASSERT_EQ(::stat((d / "secret.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(slurp(d / "secret.json"), "new");
}

TEST(AtomicWriteTarget, NewFileFollowsTheUmask) {
  const fs::path d = fresh_dir("umask");
  const mode_t old = ::umask(027);
  io::write_file_atomically((d / "new.txt").string(), "x");
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat((d / "new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST(AtomicWriteTarget, CharacterDeviceIsWrittenInPlace) {
  io::write_file_atomically("/dev/null", "discarded");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(AtomicWriteTarget, FifoIsWrittenInPlace) {
  const fs::path d = fresh_dir("fifo");
  ASSERT_EQ(::mkfifo((d / "pipe").c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(d / "pipe"); });
  io::write_file_atomically((d / "pipe").string(), "through the pipe");
  reader.join();
  EXPECT_EQ(got, "through the pipe");
  EXPECT_TRUE(fs::is_fifo(d / "pipe"));
}

TEST(AtomicWriteTarget, FolderIsRefused) {
  const fs::path d = fresh_dir("folder");
  EXPECT_THROW(io::write_file_atomically(d.string(), "x"), OutputError);
  EXPECT_THROW(io::check_output_path(d.string()), OutputError);
}

TEST(CheckOutputPath, MissingFolderIsNamed) {
  const fs::path d = fresh_dir("check");
  try {
    io::check_output_path((d / "nodir" / "r.json").string());
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(io::check_output_path((d / "fine.json").string()));
  EXPECT_NO_THROW(io::check_output_path("/dev/null"));
}

TEST(OutputBatch, OneBadOutputLeavesEveryTargetAsItWas) {
  const fs::path d = fresh_dir("batch");
  put(d / "f.tum", "old trajectory");
  io::OutputBatch batch;
  batch.add((d / "f.tum").string(), "new trajectory");
  batch.add((d / "nodir" / "r.json").string(), "{}");
  EXPECT_THROW(batch.commit(), OutputError);
  EXPECT_EQ(slurp(d / "f.tum"), "old trajectory");
  EXPECT_EQ(entries(d), 1u);  // the first output's temporary is gone too
}

TEST(OutputBatch, AllOutputsLandTogether) {
  const fs::path d = fresh_dir("batch_ok");
  put(d / "a.txt", "old a");
  io::OutputBatch batch;
  batch.add((d / "a.txt").string(), "new a");
  batch.add((d / "b.txt").string(), "new b");
  batch.commit();
  EXPECT_EQ(slurp(d / "a.txt"), "new a");
  EXPECT_EQ(slurp(d / "b.txt"), "new b");
  EXPECT_EQ(entries(d), 2u);
}

TEST(ReplaceDirectory, OldContentsGoNewContentsComeInOneStep) {
  const fs::path d = fresh_dir("replace");
  fs::create_directories(d / "out");
  put(d / "out" / "filtered.tum", "stale");
  put(d / "out" / "report.json", "old");
  fs::create_directories(d / "out.staged");
  put(d / "out.staged" / "report.json", "new");
  io::replace_directory((d / "out.staged").string(), (d / "out").string());
  EXPECT_EQ(slurp(d / "out" / "report.json"), "new");
  EXPECT_FALSE(fs::exists(d / "out" / "filtered.tum"));
  EXPECT_FALSE(fs::exists(d / "out.staged"));
  // A missing target is created by the same call.
  fs::create_directories(d / "second.staged");
  io::replace_directory((d / "second.staged").string(), (d / "second").string());
  EXPECT_TRUE(fs::is_directory(d / "second"));
}

}  // namespace

namespace {

// ---- hostile output names (issue 20 §4.14) ----

TEST(AtomicWriteTarget, NamesUpToNameMaxGetATemporaryThatFits) {
  const fs::path d = fresh_dir("long_names");
  for (const std::size_t length : {200u, 240u, 250u, 251u, 254u, 255u}) {
    const std::string name = std::string(length - 4, 'n') + ".csv";
    put(d / name, "old");
    io::write_file_atomically((d / name).string(), "new");
    EXPECT_EQ(slurp(d / name), "new") << length;
    const fs::path fresh = d / (std::string(length - 4, 'f') + ".txt");
    io::write_file_atomically(fresh.string(), "made");
    EXPECT_EQ(slurp(fresh), "made") << length;
    io::OutputBatch batch;  // several temporaries of one long name at once
    batch.add((d / name).string(), "a");
    batch.add(fresh.string(), "b");
    batch.commit();
    EXPECT_EQ(slurp(d / name), "a");
  }
  // A name in UTF-8 is cut at a character boundary, never inside one.
  std::string utf8;
  while (utf8.size() + 2 <= 254) {
    utf8 += "\xC3\xA9";  // é
  }
  io::write_file_atomically((d / utf8).string(), "x");
  EXPECT_EQ(slurp(d / utf8), "x");
  for (const auto& e : fs::directory_iterator(d)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
  }
  const std::string tmp = io::temporary_path_beside("/x/" + utf8, ".tmp.12345.6");
  const std::string tmp_name = tmp.substr(3);
  EXPECT_LE(tmp_name.size(), 255u);
  EXPECT_EQ(tmp_name.substr(tmp_name.size() - 12), ".tmp.12345.6");
  EXPECT_NE(static_cast<unsigned char>(tmp_name[tmp_name.size() - 13]), 0xC3u);  // whole chars
}

TEST(AtomicWriteTarget, ASymlinkLoopIsRefusedAndStaysALink) {
  const fs::path d = fresh_dir("loop");
  fs::create_symlink("b.txt", d / "a.txt");
  fs::create_symlink("a.txt", d / "b.txt");
  fs::create_symlink("self.txt", d / "self.txt");
  fs::create_directory_symlink("dirloop", d / "dirloop");
  for (const fs::path& p : {d / "a.txt", d / "self.txt", d / "dirloop" / "out.txt"}) {
    try {
      io::write_file_atomically(p.string(), "x");
      ADD_FAILURE() << p << " was written";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("loop"), std::string::npos) << e.what();
    }
    EXPECT_THROW(io::check_output_path(p.string()), OutputError) << p;
  }
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "a.txt")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "b.txt")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(d / "self.txt")));
  EXPECT_EQ(entries(d), 4u);  // no temporary left
}

TEST(AtomicWriteTarget, EveryModeBitOfAnExistingFileIsKept) {
  const fs::path d = fresh_dir("mode_bits");
  for (const mode_t mode : {04755, 02755, 06750, 01644, 04711, 0444}) {
    put(d / "tool", "old");
    ASSERT_EQ(::chmod((d / "tool").c_str(), mode), 0);
    struct stat st {};
    ASSERT_EQ(::stat((d / "tool").c_str(), &st), 0);
    if ((st.st_mode & 07777) != mode) {
      continue;  // a file system that does not keep the bit at all (nosuid mounts keep it)
    }
    io::write_file_atomically((d / "tool").string(), "new");
    ASSERT_EQ(::stat((d / "tool").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, mode) << std::oct << mode;
    EXPECT_EQ(slurp(d / "tool"), "new");
    ::chmod((d / "tool").c_str(), 0644);
  }
}

// ---- two outputs, one file (issue 20 §4.6) ----

TEST(OutputBatch, TwoNamesOfOneFileAreRefusedBeforeAnythingIsWritten) {
  const fs::path d = fresh_dir("same_file");
  put(d / "o.g2o", "old");
  fs::create_symlink("o.g2o", d / "link.g2o");
  fs::create_hard_link(d / "o.g2o", d / "hard.g2o");
  fs::create_directory(d / "sub");
  fs::create_directory_symlink(d, d / "sub" / "up");
  const std::string o = (d / "o.g2o").string();
  for (const std::string& other :
       {(d / "." / "o.g2o").string(), (d / "link.g2o").string(), (d / "hard.g2o").string(),
        (d / "sub" / ".." / "o.g2o").string(), (d / "sub" / "up" / "o.g2o").string()}) {
    io::OutputBatch batch;
    batch.add(o, "graph");
    batch.add(other, "report");
    EXPECT_THROW(batch.commit(), OutputError) << other;
    EXPECT_EQ(slurp(d / "o.g2o"), "old") << other;
    EXPECT_TRUE(io::same_output_file(o, other)) << other;
    try {
      io::check_output_paths({{"--out", o}, {"--report", other}});
      ADD_FAILURE() << other << " accepted";
    } catch (const gaittrust::InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("--report", 0), 0u) << msg;
      EXPECT_NE(msg.find("--out"), std::string::npos) << msg;
    }
  }
  // Files that do not exist yet: the same by their folder and name.
  const std::string fresh = (d / "new.json").string();
  EXPECT_TRUE(io::same_output_file(fresh, (d / "sub" / ".." / "new.json").string()));
  fs::create_symlink("new.json", d / "new_link.json");  // dangling: it would create new.json
  EXPECT_TRUE(io::same_output_file(fresh, (d / "new_link.json").string()));
  EXPECT_FALSE(io::same_output_file(fresh, (d / "other.json").string()));
  EXPECT_FALSE(io::same_output_file("/dev/null", "/dev/null"));  // written in place, twice
  EXPECT_NO_THROW(io::check_output_paths({{"--out", fresh}, {"--report", "-"}, {"--x", ""}}));
  EXPECT_EQ(entries(d), 5u);
}

}  // namespace
