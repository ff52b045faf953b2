// Where writes land: through symlinks, in place on devices and FIFOs, keeping permissions; and
// several outputs of one command all or nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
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
