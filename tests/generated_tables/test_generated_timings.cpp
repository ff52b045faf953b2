// The emitted C++ timing header holds exactly the JSON table's knots and its phase_at / time_at
// give exactly the library's TimingTable lookups.
#include <gtest/gtest.h>

#include <cstddef>
#include <gaittrust/io/timing_file.hpp>

double cxx11_sidewind_phase_at(double time_s);
double cxx11_sidewind_time_at(double phase);
double cxx11_slither_cycle_s();
std::size_t cxx11_sidewind_knots(const double** phase, const double** time_s);
double cxx11_sidewind_trust(double phase);
double cxx11_sidewind_fast_time_at(double phase);

TEST(GeneratedTimings, HeaderHoldsTheJsonKnots) {
  const auto table =
      gaittrust::io::read_timing_file(GAITTRUST_GENERATED_DIR "/sidewind.timing.json");
  const double* phase = nullptr;
  const double* time_s = nullptr;
  const std::size_t n = cxx11_sidewind_knots(&phase, &time_s);
  ASSERT_EQ(n, table.knot_phase.size());
  ASSERT_GT(n, 10u);  // the limit slows this gait
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(phase[k], table.knot_phase[k]) << k;
    EXPECT_EQ(time_s[k], table.knot_time_s[k]) << k;
  }
}

TEST(GeneratedTimings, LookupsMatchTheLibrary) {
  const auto table =
      gaittrust::io::read_timing_file(GAITTRUST_GENERATED_DIR "/sidewind.timing.json");
  for (int k = -3000; k < 9000; ++k) {
    const double x = k * 0.000731;
    EXPECT_EQ(cxx11_sidewind_phase_at(x * table.cycle_time_s),
              table.phase_at(x * table.cycle_time_s))
        << x;
    EXPECT_EQ(cxx11_sidewind_time_at(x), table.time_at(x)) << x;
  }
  // Round trip within a cycle, and the slowed phases are where the camera is trusted.
  for (int k = 0; k < 1000; ++k) {
    const double p = k / 1000.0;
    EXPECT_NEAR(cxx11_sidewind_phase_at(cxx11_sidewind_time_at(p)), p, 1e-12) << p;
  }
  EXPECT_EQ(cxx11_sidewind_trust(0.345), 1.0);
  EXPECT_NEAR(cxx11_slither_cycle_s(), 2.0, 1e-12);  // --average-cycles-per-s 0.5
}

// Two headers of one gait and sensor in two translation units of one program (built at -O0, so
// nothing is inlined): each answers with its own table.
TEST(GeneratedTimings, TwoTablesOfOneGaitInOneProgramKeepTheirOwnLookups) {
  const auto table =
      gaittrust::io::read_timing_file(GAITTRUST_GENERATED_DIR "/sidewind.timing.json");
  const auto fast =
      gaittrust::io::read_timing_file(GAITTRUST_GENERATED_DIR "/sidewind_fast.timing.json");
  ASSERT_NE(table.cycle_time_s, fast.cycle_time_s);
  for (int k = 1; k < 1000; ++k) {
    const double p = k / 1000.0;
    EXPECT_EQ(cxx11_sidewind_time_at(p), table.time_at(p)) << p;
    EXPECT_EQ(cxx11_sidewind_fast_time_at(p), fast.time_at(p)) << p;
  }
}
