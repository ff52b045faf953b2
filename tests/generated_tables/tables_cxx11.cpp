// Compiled as C++11 with -Werror: the emitted headers must suit an older robot toolchain, and
// tables of different gaits must coexist in one translation unit (a table's namespace is
// gaittrust_tables::<gait>_<sensor>).
#include "sidewind_step.hpp"
#include "slither_smooth.hpp"

double cxx11_sidewind(double phase) {
  return gaittrust_tables::sidewind_head_camera::trust(phase);
}
double cxx11_slither(double phase) {
  return gaittrust_tables::slither_head_camera::trust(phase);
}
