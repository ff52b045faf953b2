// Readers bounded against hostile text: nesting, size, NUL bytes, byte-order marks, FIFOs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <future>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/text/text_file.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using gaittrust::InputError;

std::string scratch_path(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("gaittrust_bounded_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string preset_text() {
  return gaittrust::io::format_gait(*gaittrust::find_preset("sidewind"));
}

// The message of the InputError f throws, or "" if it throws none.
template <class F>
std::string bounded_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(BoundedReads, DeeplyNestedUserKeyIsAnErrorNotACrash) {
  std::string text = preset_text();
  const std::string nested = std::string(100000, '[') + std::string(100000, ']');
  text.insert(text.find('{') + 1, "\"x-deep\": " + nested + ",");
  const std::string msg =
      bounded_error_of([&] { gaittrust::io::parse_gait(text, "deep.gait.json"); });
  EXPECT_NE(msg.find("deep.gait.json"), std::string::npos) << msg;
  EXPECT_NE(msg.find("nested at most"), std::string::npos) << msg;
}

TEST(BoundedReads, ModerateNestingInAUserKeyStillReads) {
  std::string text = preset_text();
  text.insert(text.find('{') + 1, "\"x-notes\": [[[{\"a\": [1, 2]}]]],");
  EXPECT_NO_THROW(gaittrust::io::parse_gait(text, "ok.gait.json"));
}

TEST(BoundedReads, BracketsInsideStringsDoNotCount) {
  std::string text = preset_text();
  text.insert(text.find('{') + 1, "\"x-text\": \"" + std::string(1000, '[') + "\\\"\",");
  EXPECT_NO_THROW(gaittrust::io::parse_gait(text, "ok.gait.json"));
}

TEST(BoundedReads, DevZeroEndsAtOnceWithAClearError) {
  const std::string msg = bounded_error_of([] { gaittrust::io::read_text_file("/dev/zero"); });
  EXPECT_NE(msg.find("/dev/zero"), std::string::npos) << msg;
  EXPECT_NE(msg.find("NUL byte"), std::string::npos) << msg;
}

TEST(BoundedReads, GaitFileFromDevZeroIsAnInputError) {
  const std::string msg = bounded_error_of([] { gaittrust::io::read_gait_file("/dev/zero"); });
  EXPECT_NE(msg.find("NUL byte"), std::string::npos) << msg;
}

TEST(BoundedReads, TextAfterANulByteIsRejectedWithItsLine) {
  const std::string path = scratch_path("nul.gait.json");
  write_text(path, preset_text() + std::string("\0garbage", 8));
  const std::string msg = bounded_error_of([&] { gaittrust::io::read_gait_file(path); });
  EXPECT_NE(msg.find("NUL byte"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line "), std::string::npos) << msg;
  // The same text handed over directly is rejected too.
  const std::string direct = bounded_error_of(
      [&] { gaittrust::io::parse_gait(preset_text() + std::string("\0x", 2), "direct.json"); });
  EXPECT_NE(direct.find("NUL byte"), std::string::npos) << direct;
}

TEST(BoundedReads, FileLargerThanItsFormatsLimitIsRejected) {
  const std::string path = scratch_path("large.txt");
  write_text(path, std::string(5000, 'a'));
  const std::string msg = bounded_error_of([&] { gaittrust::io::read_text_file(path, 4096); });
  EXPECT_NE(msg.find("at most"), std::string::npos) << msg;
  EXPECT_EQ(gaittrust::io::read_text_file(path, 5000).size(), 5000u);
}

TEST(BoundedReads, FifoWithAWriterStillReads) {
  const std::string path = scratch_path("pipe");
  ::unlink(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const std::string text = preset_text();
  std::thread writer([&] { write_text(path, text); });
  const auto gait = gaittrust::io::read_gait_file(path);
  writer.join();
  EXPECT_EQ(gaittrust::io::format_gait(gait), text);
}

TEST(BoundedReads, FifoBeyondTheLimitIsRejected) {
  const std::string path = scratch_path("bigpipe");
  ::unlink(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  // The reader stops early; without this the writer's broken pipe would end the whole test.
  const auto previous = std::signal(SIGPIPE, SIG_IGN);
  std::thread writer([&] {
    std::ofstream out(path, std::ios::binary);
    const std::string block(1 << 16, ' ');
    for (int i = 0; i < 8 && out; ++i) {
      out << block;
    }
  });
  const std::string msg = bounded_error_of([&] { gaittrust::io::read_text_file(path, 1 << 17); });
  writer.join();
  std::signal(SIGPIPE, previous);
  EXPECT_NE(msg.find("at most"), std::string::npos) << msg;
}

// ---- a FIFO nobody writes to (issue 20 §4.15) ----

TEST(BoundedReads, FifoWithNoWriterIsAnErrorNotAWaitForever) {
  const std::string path = scratch_path("lonely_pipe");
  ::unlink(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  const std::string msg = bounded_error_of([&] { gaittrust::io::read_text_file(path); });
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("FIFO that no program wrote to"), std::string::npos) << msg;
  EXPECT_LT(waited_s, 10.0);
  const std::string head = bounded_error_of([&] { gaittrust::io::read_file_head(path, 100); });
  EXPECT_NE(head.find("FIFO that no program wrote to"), std::string::npos) << head;
}

TEST(BoundedReads, AWriterThatComesLateIsStillRead) {
  const std::string path = scratch_path("late_pipe");
  ::unlink(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  const std::string text = preset_text();
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    write_text(path, text);
  });
  EXPECT_EQ(gaittrust::io::read_text_file(path), text);
  writer.join();
}

TEST(BoundedReads, EveryCommandsInputsRefuseAFifoWithNoWriter) {
  const std::string fifo = scratch_path("input_pipe");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string gait = scratch_path("in.gait.json");
  write_text(gait, preset_text());
  const std::string data = GAITTRUST_SOURCE_DIR "/tests/data/";
  const std::string f = "'" + fifo + "'", g = "'" + gait + "'";
  const std::string traj = data + "freiburg1_xyz-rgbdslam.txt";
  const std::string phase = data + "freiburg1_xyz-phase.csv";
  std::vector<std::pair<std::string, std::future<test_support::RunResult>>> runs;
  for (const std::string& args : {
           "trust --gait " + f + " --threshold-deg 20",
           "timing --gait " + g + " --trust " + f + " --blur-px 5 --cycles-per-s 1",
           "trust --curve " + f + " --threshold-deg 20",
           "graph info " + f,
           "graph optimize " + f,
           "replay --trajectory " + f + " --phase-log " + phase + " --trust " + f,
           "replay --trajectory " + traj + " --phase-log " + f + " --trust " + f,
           "ate --estimate " + f + " --groundtruth " + traj,
           "ape tum " + traj + " " + f,
           "curve --recording " + f + " --phase-log " + phase,
           "sweep --gait " + f + " --vary robot.joints=8:9:2 --threshold-deg 20",
           "plot --csv " + f + " --x a --y b --out /dev/null",
       }) {
    // `timeout` ends a hang (exit 124); the reader must end first, with exit 2. The commands
    // run at once: each waits its 2 s for a writer, which in turn took 28 s under ASan in CI.
    runs.emplace_back(args, std::async(std::launch::async, [args] {
                        return test_support::run_program("timeout",
                                                         "30 '" GAITTRUST_CLI "' " + args);
                      }));
  }
  for (auto& [args, pending] : runs) {
    const auto r = pending.get();
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("no program wrote to"), std::string::npos) << args << "\n" << r.err;
  }
  // A bag is read by seeking: a FIFO is refused before rosbag opens it (or without rosbag).
  const auto r = test_support::run_program("timeout", "30 '" GAITTRUST_CLI "' replay --bag " + f +
                                                          " --pose-topic /p --phase-log " + phase +
                                                          " --trust " + g);
  EXPECT_EQ(r.code, 2) << r.err;
}

TEST(BoundedReads, ByteOrderMarkIsAccepted) {
  const std::string path = scratch_path("bom.gait.json");
  write_text(path, "\xEF\xBB\xBF" + preset_text());
  EXPECT_EQ(gaittrust::io::format_gait(gaittrust::io::read_gait_file(path)), preset_text());
  EXPECT_EQ(gaittrust::io::format_gait(
                gaittrust::io::parse_gait("\xEF\xBB\xBF" + preset_text(), "bom.json")),
            preset_text());
}

TEST(BoundedReads, DirectoryIsAnInputError) {
  const std::string msg =
      bounded_error_of([] { gaittrust::io::read_text_file(fs::temp_directory_path().string()); });
  EXPECT_NE(msg.find("directory"), std::string::npos) << msg;
}

}  // namespace

namespace {

TEST(ErrorMessages, HugeQuotedTokenIsCutAndItsLengthSaid) {
  const std::string token(100 << 20, '7');
  const gaittrust::InputError e("f.txt", "line 3", "expected a finite number, got '" + token + "'");
  const std::string msg = e.what();
  EXPECT_LT(msg.size(), 400u);
  EXPECT_NE(msg.find(std::to_string(token.size()) + " bytes"), std::string::npos) << msg;
  EXPECT_EQ(msg.rfind("f.txt: line 3: expected a finite number, got '7777", 0), 0u) << msg;
}

TEST(ErrorMessages, ShortTokensAreQuotedWhole) {
  const gaittrust::InputError e("f.txt", "line 3", "expected a number, got 'abc'");
  EXPECT_STREQ(e.what(), "f.txt: line 3: expected a number, got 'abc'");
}

TEST(ErrorMessages, ControlBytesAreEscapedSoTheLineIsWhole) {
  const gaittrust::InputError e("f.txt", "", std::string("got 'a\0b\nc'", 11) + " here");
  const std::string msg = e.what();
  EXPECT_EQ(msg, "f.txt: got 'a\\x00b\\x0ac' here");
  EXPECT_EQ(msg.find('\0'), std::string::npos);
}

}  // namespace
