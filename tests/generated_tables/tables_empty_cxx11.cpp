// A table with no trusted interval still compiles (as C++11) and gives the default everywhere.
#include "slither_empty.hpp"

double cxx11_empty(double phase) {
  return gaittrust_tables::slither_head_camera::trust(phase);
}
