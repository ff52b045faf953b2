// The sweep's own checks: each key once, every value checked before any work starts.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/trust/sweep.hpp>
#include <string>

using namespace gaittrust;

TEST(Sweep, AKeyGivenTwiceIsAnError) {
  const Gait g = *find_preset(kDefaultPreset);
  SweepOptions options;
  options.threshold_deg = 10.0;
  options.samples = 50;
  const auto a = parse_sweep_axis("lateral.amplitude_rad=0.2:0.4:2", "--vary");
  const auto b = parse_sweep_axis("robot.joints=8:10:2", "--vary");
  EXPECT_EQ(run_sweep(g, {a, b}, options).size(), 4u);
  try {
    run_sweep(g, {a, b, a}, options);
    FAIL() << "the same key twice was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--vary lateral.amplitude_rad");
    EXPECT_NE(e.expected().find("once"), std::string::npos) << e.what();
  }
}

TEST(Sweep, OneValueInTwoUnitsIsAnError) {
  // spatial_freq_cycles is spatial_freq_rad in other units: varying both, one overwrites the other.
  const Gait g = *find_preset(kDefaultPreset);
  SweepOptions options;
  options.threshold_deg = 10.0;
  options.samples = 50;
  for (const char* wave : {"lateral", "dorsal"}) {
    const auto rad = parse_sweep_axis(std::string(wave) + ".spatial_freq_rad=0.2:0.4:2", "--vary");
    const auto cycles =
        parse_sweep_axis(std::string(wave) + ".spatial_freq_cycles=0.01:0.05:2", "--vary");
    for (const auto& axes : {std::vector{rad, cycles}, std::vector{cycles, rad}}) {
      try {
        run_sweep(g, axes, options);
        FAIL() << "both units of " << wave << "'s spatial frequency were accepted";
      } catch (const InputError& e) {
        EXPECT_EQ(e.source(), "--vary " + axes[1].key);
        EXPECT_NE(e.expected().find(axes[0].key), std::string::npos) << e.what();
      }
    }
  }
  // One of each wave is two values.
  EXPECT_EQ(run_sweep(g,
                      {parse_sweep_axis("lateral.spatial_freq_rad=0.2:0.4:2", "--vary"),
                       parse_sweep_axis("dorsal.spatial_freq_cycles=0.01:0.05:2", "--vary")},
                      options)
                .size(),
            4u);
}

TEST(Sweep, AxisKeysAreTheRegistrysGaitKeys) {
  EXPECT_NO_THROW(parse_sweep_axis("dorsal.spatial_freq_cycles=0:0.1:3", "--vary"));
  EXPECT_THROW(parse_sweep_axis("rule.threshold_deg=0:10:3", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("lateral.amplitude=0:1:3", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("robot.joints=2:4:0", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("robot.joints=2:4:1x", "--vary"), InputError);
  EXPECT_THROW(parse_sweep_axis("robot.joints=2:nan:3", "--vary"), InputError);
}

TEST(Sweep, MoreCombinationsThanMemoryHoldsHonestlyIsAnErrorBeforeAnyWork) {
  // 10 000 x 1 001 is just over the limit: refused at once (it was accepted, and at the old
  // limit of 10^8 rows the sweep ended in bad_alloc).
  const std::vector<SweepAxis> axes = {parse_sweep_axis("lateral.amplitude_rad=0.1:0.6:10000", "a"),
                                       parse_sweep_axis("dorsal.amplitude_rad=0.1:0.6:1001", "b")};
  SweepOptions options;
  options.threshold_deg = 10;
  options.samples = 3;
  options.threads = 1;
  try {
    run_sweep(*find_preset(kDefaultPreset), axes, options);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 10000000 combinations"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(parse_sweep_axis("lateral.amplitude_rad=0.1:0.6:10000001", "c"), InputError);
}

TEST(Sweep, ThreadsOutsideTheRangeAreAnErrorSayingTheRange) {
  const Gait g = *find_preset(kDefaultPreset);
  const auto a = parse_sweep_axis("lateral.amplitude_rad=0.2:0.4:2", "--vary");
  const int most = max_sweep_threads();
  EXPECT_GE(most, 4);
  for (long long threads :
       {-1LL, -1000000LL, static_cast<long long>(most) + 1, 600LL, 1000000LL, 2147483647LL}) {
    SweepOptions options;
    options.threshold_deg = 10.0;
    options.samples = 50;
    options.threads = static_cast<int>(threads);
    try {
      run_sweep(g, {a}, options);
      ADD_FAILURE() << threads << " threads were accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.expected().find("1.." + std::to_string(most)), std::string::npos) << e.what();
      EXPECT_NE(e.expected().find("hardware threads"), std::string::npos) << e.what();
    }
    EXPECT_THROW(check_sweep_threads(threads, "--threads"), InputError) << threads;
  }
  for (int threads : {0, 1, most}) {
    SweepOptions options;
    options.threshold_deg = 10.0;
    options.samples = 50;
    options.threads = threads;
    EXPECT_EQ(run_sweep(g, {a}, options).size(), 2u) << threads;
  }
}

// Under an address-space limit that leaves no room for a thread's stack, starting the workers
// fails: an InputError after the started ones have stopped, not std::terminate.
[[noreturn]] void sweep_with_no_room_for_threads() {
  const Gait g = *find_preset(kDefaultPreset);
  const auto a = parse_sweep_axis("lateral.amplitude_rad=0.2:0.4:64", "--vary");
  SweepOptions options;
  options.threshold_deg = 10.0;
  options.samples = 50;
  options.threads = max_sweep_threads();
  long pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const auto now = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = now + (4u << 20);
  ::setrlimit(RLIMIT_AS, &limit);
  try {
    run_sweep(g, {a}, options);
    std::_Exit(3);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::_Exit(0);
  } catch (...) {
    std::_Exit(5);
  }
}

TEST(SweepDeathTest, AWorkerThatCannotStartIsAnInputError) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  // The sanitizers reserve terabytes of shadow memory and allocate beside every thread: an
  // address-space limit makes their own allocations fail first (they abort), not the thread.
  GTEST_SKIP() << "RLIMIT_AS and AddressSanitizer/ThreadSanitizer do not mix";
#endif
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(sweep_with_no_room_for_threads(), ::testing::ExitedWithCode(0),
              "could not start worker thread");
}
