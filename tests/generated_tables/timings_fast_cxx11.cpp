// A second timing header of the same gait and sensor (sidewind at 2 cycles/s) in a translation
// unit of its own: its lookups must be its own table's, not timings_cxx11.cpp's.
#include "sidewind_timing_fast.hpp"

double cxx11_sidewind_fast_time_at(double phase) {
  return gaittrust_timings::sidewind_head_camera::time_at(phase);
}
