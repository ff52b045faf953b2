#pragma once
// The vectorised deviation-curve kernel (internal). Samples are innermost (structure of arrays) so
// that the compiler vectorises every stage; the translation unit is built with -ffast-math for the
// vector sin/cos of libmvec, so inputs must be validated before they get here.
#include <vector>

namespace gaittrust::detail {

struct KernelJoint {
  int axis = 0;                // 0: x (even joints), 1: y (odd joints)
  int wave = 0;                // 0 or 1: which temporal table
  double offset_rad = 0.0;     // beta
  double amplitude_rad = 0.0;  // A(m), taper applied
  double spatial_rad = 0.0;    // Omega * n (+ delta for the dorsal wave)
};

struct KernelInput {
  int samples = 0;
  double half_length_m = 0.0;
  int temporal_multiplier[2] = {1, 1};
  std::vector<KernelJoint> joints;
  double camera_dir[3] = {0.0, 0.0, 1.0};
};

struct KernelBuffers {
  int samples = -1;
  // Chassis x (0..2) and y (3..5) axes of every sample; the chain itself lives in per-block
  // arrays inside the kernel (column-major R: r[3 * col + row]).
  std::vector<double> ax[6];
  // sin and cos of 2 pi k i / S for the two waves' multipliers, kept while S and k are unchanged
  // (a sweep or a slider drag over other parameters reuses them).
  std::vector<double> sin_t[2], cos_t[2];
  std::vector<double> spatial_sin, spatial_cos;  // per joint
  int table_k[2] = {0, 0};
  int table_samples[2] = {-1, -1};
  void resize(int s);
};

// Writes deviation_deg[S] and, unless angular_speed_rad_cycle is null, the speed too.
void run_curve_kernel(const KernelInput& in, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle);

}  // namespace gaittrust::detail
