#pragma once
// The vectorised deviation-curve kernel (internal). Samples are innermost (structure of arrays) so
// that the compiler vectorises every stage; the translation unit is built with -ffast-math for the
// vector sin/cos of libmvec, so inputs must be validated before they get here.
#include <gaittrust/model/gait.hpp>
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

// The kernel's input for a gait (curve.cpp, not built with fast-math): the joints' waves, the
// half module, the camera direction of the gait's mount in the head frame.
void fill_kernel_input(const Gait& gait, int samples, KernelInput& in);

// Writes deviation_deg[S] and, unless angular_speed_rad_cycle is null, the speed too.
void run_curve_kernel(const KernelInput& in, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle);

// One movable joint of a general chain (RobotChain, conventions.md 18) for run_chain_kernel.
struct ChainKernelJoint {
  double sign = 1.0, offset_rad = 0.0;
  // M(q) = a + cos q b + sin q c: the origin's rotation times Rot(axis, q), column-major.
  double a[9] = {}, b[9] = {}, c[9] = {};
  double t[3] = {};      // the origin's translation, in the previous frame
  double point[3] = {};  // the child frame's chassis point, in that frame
};

// The curve of a chain whose head frame is the identity, whose camera is on the head link
// (in.camera_dir, constant) and with one point per frame: frame 0's at head_point, joint j's
// child point at chain[j].point. in.joints gives each joint's alpha (axis and half length unused).
void run_chain_kernel(const KernelInput& in, const std::vector<ChainKernelJoint>& chain,
                      const double* head_point, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle);

}  // namespace gaittrust::detail
