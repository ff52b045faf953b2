// Compiled as C++11 with -Werror: emitted timing headers suit an older robot toolchain, two of
// them and a trust table coexist in one translation unit.
#include "sidewind_step.hpp"
#include "sidewind_timing.hpp"
#include "slither_timing.hpp"

double cxx11_sidewind_phase_at(double time_s) {
  return gaittrust_timings::sidewind_head_camera::phase_at(time_s);
}
double cxx11_sidewind_time_at(double phase) {
  return gaittrust_timings::sidewind_head_camera::time_at(phase);
}
double cxx11_slither_cycle_s() {
  return gaittrust_timings::slither_head_camera::kCycleTimeS;
}
// Knots as the header holds them, for the comparison with the JSON.
std::size_t cxx11_sidewind_knots(const double** phase, const double** time_s) {
  *phase = gaittrust_timings::sidewind_head_camera::kKnotPhase;
  *time_s = gaittrust_timings::sidewind_head_camera::kKnotTimeS;
  return gaittrust_timings::sidewind_head_camera::kKnotCount;
}
double cxx11_sidewind_trust(double phase) {
  return gaittrust_tables::sidewind_head_camera::trust(phase);
}
