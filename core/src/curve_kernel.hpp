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
  // sin and cos of 2 pi k phi_i for the two waves.
  std::vector<double> sin_t[2], cos_t[2];
  std::vector<double> rot[9];       // R, column-major: rot[3 * col + row]
  std::vector<double> pos[3];
  std::vector<double> sum[3];       // sum of positions
  std::vector<double> sum2[6];      // xx, yy, zz, xy, xz, yz
  std::vector<double> ax[6];        // chassis x (0..2) and y (3..5) axes
  std::vector<double> tmp[2];       // per-joint angle sine and cosine
  void resize(int s);
};

// Writes deviation_deg[S] and angular_speed_rad_cycle[S].
void run_curve_kernel(const KernelInput& in, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle);

}  // namespace gaittrust::detail
