// Built with -O3 -ffast-math -fopenmp-simd (see core/CMakeLists.txt): no isnan/isfinite here.
#include "curve_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <gaittrust/model/virtual_chassis.hpp>
#include <numbers>

// One clone per instruction set, chosen at load time: -march=native would not travel. AVX-512
// (x86-64-v4) measured about 1.5 times faster than AVX2 on the development machine. Not under
// ThreadSanitizer: it instruments the clones' ifunc resolver, which the loader runs before the
// sanitizer's runtime is up (every program crashed at load).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(GAITTRUST_NO_CLONES) && !defined(__SANITIZE_THREAD__)
#define GAITTRUST_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAITTRUST_CLONES
#endif

namespace gaittrust::detail {

void KernelBuffers::resize(int s) {
  if (s == samples) {
    return;
  }
  samples = s;
  for (auto& v : ax) {
    v.assign(static_cast<std::size_t>(s), 0.0);
  }
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kSqrtCosLimitRad = 1.45;

// Blocks of kBlock samples keep every per-sample array of the chain in L1 cache while the joints
// are applied one after another (whole-curve arrays would stream through L2 once per joint).
constexpr int kBlock = 128;

struct Block {
  alignas(64) double st[2][kBlock];  // sin 2 pi k phi for the two waves
  alignas(64) double ct[2][kBlock];
  alignas(64) double r[9][kBlock];   // R column-major: r[3 * col + row]
  alignas(64) double p[3][kBlock];   // the current module origin
  alignas(64) double s1[3][kBlock];  // sum of origins
  alignas(64) double s2[6][kBlock];  // sums of xx, yy, zz, xy, xz, yz
};

// Applies one joint to a block: alpha = b + A sin(spatial + 2 pi k phi) by angle addition from
// the per-wave tables; half a module back along the old -z axis (column 2 of R); the turn; half a
// module on; the running sums. One fused pass: every array is loaded and stored once.
// AXIS 0: R Rot(x, -alpha): col1' = c col1 - s col2, col2' = s col1 + c col2.
// AXIS 1: R Rot(y, -alpha): col0' = c col0 + s col2, col2' = -s col0 + c col2.
// SQRT_COS: |alpha| < kSqrtCosLimitRad, so cos alpha = sqrt(1 - sin^2 alpha) > 0.12, accurate to a
// few ulp and much cheaper than a second vector cos.
// Always inlined, so that each instruction-set clone of the kernel gets its own copy.
template <int AXIS, bool SQRT_COS>
[[gnu::always_inline]] inline void apply_joint(Block& blk, const KernelJoint& jt, double ss,
                                               double cc, double h, int m) {
  constexpr int kTurning = AXIS == 0 ? 3 : 0;  // the column that turns with column 2
  double* __restrict a0 = blk.r[kTurning];
  double* __restrict a1 = blk.r[kTurning + 1];
  double* __restrict a2 = blk.r[kTurning + 2];
  double* __restrict c0 = blk.r[6];
  double* __restrict c1 = blk.r[7];
  double* __restrict c2 = blk.r[8];
  double* __restrict px = blk.p[0];
  double* __restrict py = blk.p[1];
  double* __restrict pz = blk.p[2];
  double* __restrict sx = blk.s1[0];
  double* __restrict sy = blk.s1[1];
  double* __restrict sz = blk.s1[2];
  double* __restrict sxx = blk.s2[0];
  double* __restrict syy = blk.s2[1];
  double* __restrict szz = blk.s2[2];
  double* __restrict sxy = blk.s2[3];
  double* __restrict sxz = blk.s2[4];
  double* __restrict syz = blk.s2[5];
  const double* __restrict tst = blk.st[jt.wave];
  const double* __restrict tct = blk.ct[jt.wave];
  const double b = jt.offset_rad, amp = jt.amplitude_rad;
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    const double alpha = b + amp * (ss * tct[i] + cc * tst[i]);
    const double sa = std::sin(alpha);
    const double ca = SQRT_COS ? std::sqrt(1.0 - sa * sa) : std::cos(alpha);
    const double s = AXIS == 0 ? -sa : sa;
    const double x0 = a0[i], x1 = a1[i], x2 = a2[i];
    const double y0 = c0[i], y1 = c1[i], y2 = c2[i];
    const double n0 = ca * y0 - s * x0, n1 = ca * y1 - s * x1, n2 = ca * y2 - s * x2;
    a0[i] = ca * x0 + s * y0;
    a1[i] = ca * x1 + s * y1;
    a2[i] = ca * x2 + s * y2;
    c0[i] = n0;
    c1[i] = n1;
    c2[i] = n2;
    const double x = px[i] - h * (y0 + n0), y = py[i] - h * (y1 + n1), z = pz[i] - h * (y2 + n2);
    px[i] = x;
    py[i] = y;
    pz[i] = z;
    sx[i] += x;
    sy[i] += y;
    sz[i] += z;
    sxx[i] += x * x;
    syy[i] += y * y;
    szz[i] += z * z;
    sxy[i] += x * y;
    sxz[i] += x * z;
    syz[i] += y * z;
  }
}

// The chassis axes of a block from its sums, and the deviation. WITH_Y also finds the y axis (for
// the angular speed); y's sign is fixed later by a sequential pass.
template <bool WITH_Y>
[[gnu::always_inline]] inline void chassis_block(const Block& blk, int m, double inv_count,
                                                 const double* dir, double* __restrict xx,
                                                 double* __restrict xy, double* __restrict xz,
                                                 double* __restrict yx, double* __restrict yy,
                                                 double* __restrict yz,
                                                 double* __restrict deviation_deg) {
  const double dx = dir[0], dy = dir[1], dz = dir[2];
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    const double mx = blk.s1[0][i] * inv_count, my = blk.s1[1][i] * inv_count,
                 mz = blk.s1[2][i] * inv_count;
    const double c00 = blk.s2[0][i] * inv_count - mx * mx;
    const double c11 = blk.s2[1][i] * inv_count - my * my;
    const double c22 = blk.s2[2][i] * inv_count - mz * mz;
    const double c01 = blk.s2[3][i] * inv_count - mx * my;
    const double c02 = blk.s2[4][i] * inv_count - mx * mz;
    const double c12 = blk.s2[5][i] * inv_count - my * mz;
    // Largest eigenvalue in closed form (trigonometric method for symmetric 3x3).
    const double q = (c00 + c11 + c22) / 3.0;
    const double off = c01 * c01 + c02 * c02 + c12 * c12;
    const double d0 = c00 - q, d1 = c11 - q, d2 = c22 - q;
    const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0) + 1e-300;
    const double det =
        d0 * (d1 * d2 - c12 * c12) - c01 * (c01 * d2 - c12 * c02) + c02 * (c01 * c12 - d1 * c02);
    const double rr = std::clamp(det / (2.0 * p * p * p), -1.0, 1.0);
    const double lambda1 = q + 2.0 * p * std::cos(std::acos(rr) / 3.0);
    // Its eigenvector: the largest cross product of two rows of C - lambda1 I.
    const double a0 = c00 - lambda1, a1 = c11 - lambda1, a2 = c22 - lambda1;
    const double u0 = c01 * c12 - c02 * a1, u1 = c02 * c01 - a0 * c12, u2 = a0 * a1 - c01 * c01;
    const double v0 = c01 * a2 - c02 * c12, v1 = c02 * c02 - a0 * a2, v2 = a0 * c12 - c01 * c02;
    const double w0 = a1 * a2 - c12 * c12, w1 = c12 * c02 - c01 * a2, w2 = c01 * c12 - a1 * c02;
    const double nu = u0 * u0 + u1 * u1 + u2 * u2;
    const double nv = v0 * v0 + v1 * v1 + v2 * v2;
    const double nw = w0 * w0 + w1 * w1 + w2 * w2;
    double e0 = u0, e1 = u1, e2 = u2, ne = nu;
    if (nv > ne) {
      e0 = v0;
      e1 = v1;
      e2 = v2;
      ne = nv;
    }
    if (nw > ne) {
      e0 = w0;
      e1 = w1;
      e2 = w2;
      ne = nw;
    }
    double inv = 1.0 / std::sqrt(ne + 1e-300);
    // Signed toward the head: x . (p_0 - c) >= 0 with p_0 = 0.
    if (e0 * mx + e1 * my + e2 * mz > 0.0) {
      inv = -inv;
    }
    const double x0 = e0 * inv, x1 = e1 * inv, x2 = e2 * inv;
    // Deviation of the camera direction from x; atan2 keeps precision near 0.
    const double k0 = x1 * dz - x2 * dy, k1 = x2 * dx - x0 * dz, k2 = x0 * dy - x1 * dx;
    deviation_deg[i] =
        std::atan2(std::sqrt(k0 * k0 + k1 * k1 + k2 * k2), x0 * dx + x1 * dy + x2 * dz) * kRadToDeg;
    if constexpr (WITH_Y) {
      // y: the dominant direction of C restricted to the plane normal to x (a 2x2 problem in an
      // orthonormal basis t, b of that plane), robust where the two smaller variances are close.
      const bool use_x = std::fabs(x0) < 0.8;
      // t = normalize(e cross x) with e = unit x (or, up to sign, unit y when x is close to it).
      double t0 = use_x ? 0.0 : -x2, t1 = use_x ? -x2 : 0.0, t2 = use_x ? x1 : x0;
      const double tn = 1.0 / std::sqrt(t0 * t0 + t1 * t1 + t2 * t2);
      t0 *= tn;
      t1 *= tn;
      t2 *= tn;
      const double b0 = x1 * t2 - x2 * t1, b1 = x2 * t0 - x0 * t2, b2 = x0 * t1 - x1 * t0;
      const double ct0 = c00 * t0 + c01 * t1 + c02 * t2;
      const double ct1 = c01 * t0 + c11 * t1 + c12 * t2;
      const double ct2 = c02 * t0 + c12 * t1 + c22 * t2;
      const double cb0 = c00 * b0 + c01 * b1 + c02 * b2;
      const double cb1 = c01 * b0 + c11 * b1 + c12 * b2;
      const double cb2 = c02 * b0 + c12 * b1 + c22 * b2;
      const double ptt = t0 * ct0 + t1 * ct1 + t2 * ct2;
      const double ptb = b0 * ct0 + b1 * ct1 + b2 * ct2;
      const double pbb = b0 * cb0 + b1 * cb1 + b2 * cb2;
      const double half_diff = 0.5 * (ptt - pbb);
      const double radius = std::sqrt(half_diff * half_diff + ptb * ptb);
      const double lambda2 = 0.5 * (ptt + pbb) + radius;
      // The dominant eigenvector's angle in the plane by half-angle formulas (no sincos).
      const double cos2 = half_diff / (radius + 1e-300);
      const double ca = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos2)));
      const double sa = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1.0 - cos2))), ptb);
      // A straight line: y is the head's x axis (1, 0, 0) with its x component removed.
      const bool degenerate = lambda2 < kDegenerateVarianceRatio * lambda1;
      const double hy0 = 1.0 - x0 * x0, hy1 = -x0 * x1, hy2 = -x0 * x2;
      const double hn = 1.0 / std::sqrt(hy0 * hy0 + hy1 * hy1 + hy2 * hy2 + 1e-300);
      yx[i] = degenerate ? hy0 * hn : ca * t0 + sa * b0;
      yy[i] = degenerate ? hy1 * hn : ca * t1 + sa * b1;
      yz[i] = degenerate ? hy2 * hn : ca * t2 + sa * b2;
      xx[i] = x0;
      xy[i] = x1;
      xz[i] = x2;
    }
  }
}

// Angular speed from the chassis axes of every sample (rad per cycle); fixes y's sign first.
// Helpers called from the cloned kernel get their own clones (they are not inlined).
GAITTRUST_CLONES
void angular_speed(KernelBuffers& buf, int n, double* __restrict speed) {
  double* __restrict xx = buf.ax[0].data();
  double* __restrict xy = buf.ax[1].data();
  double* __restrict xz = buf.ax[2].data();
  double* __restrict yx = buf.ax[3].data();
  double* __restrict yy = buf.ax[4].data();
  double* __restrict yz = buf.ax[5].data();
  // y's sign: the first sample by the head's x axis, then continuity (a sequential pass).
  if (yx[0] < 0.0) {
    yx[0] = -yx[0];
    yy[0] = -yy[0];
    yz[0] = -yz[0];
  }
  for (int i = 1; i < n; ++i) {
    if (yx[i] * yx[i - 1] + yy[i] * yy[i - 1] + yz[i] * yz[i - 1] < 0.0) {
      yx[i] = -yx[i];
      yy[i] = -yy[i];
      yz[i] = -yz[i];
    }
  }
  // Rotation angle between consecutive chassis frames V_i, V_{i+1} seen from the head:
  // |V_i V_{i+1}^T - I|_F = |V_{i+1} - V_i|_F = 2 sqrt(2) sin(angle / 2); the mount cancels out.
  auto step_angle = [&](int i, int j, double flip) {
    const double ax0 = xx[j] - xx[i], ax1 = xy[j] - xy[i], ax2 = xz[j] - xz[i];
    const double yj0 = flip * yx[j], yj1 = flip * yy[j], yj2 = flip * yz[j];
    const double ay0 = yj0 - yx[i], ay1 = yj1 - yy[i], ay2 = yj2 - yz[i];
    const double zi0 = xy[i] * yz[i] - xz[i] * yy[i];
    const double zi1 = xz[i] * yx[i] - xx[i] * yz[i];
    const double zi2 = xx[i] * yy[i] - xy[i] * yx[i];
    const double zj0 = xy[j] * yj2 - xz[j] * yj1;
    const double zj1 = xz[j] * yj0 - xx[j] * yj2;
    const double zj2 = xx[j] * yj1 - xy[j] * yj0;
    const double az0 = zj0 - zi0, az1 = zj1 - zi1, az2 = zj2 - zi2;
    const double f2 = ax0 * ax0 + ax1 * ax1 + ax2 * ax2 + ay0 * ay0 + ay1 * ay1 + ay2 * ay2 +
                      az0 * az0 + az1 * az1 + az2 * az2;
    const double sin_half = std::min(1.0, std::sqrt(f2 / 8.0));
    return 2.0 * std::asin(sin_half) * n;
  };
#pragma omp simd
  for (int i = 0; i < n - 1; ++i) {
    speed[i] = step_angle(i, i + 1, 1.0);
  }
  // Wrapping step: sample 0 re-signed to be continuous with the last sample.
  const int last = n - 1;
  const double flip = (yx[0] * yx[last] + yy[0] * yy[last] + yz[0] * yz[last]) < 0.0 ? -1.0 : 1.0;
  speed[last] = step_angle(last, 0, flip);
}

// The per-wave tables sin/cos(2 pi k i / S), kept while S and k are unchanged (a sweep or a
// slider drag over other parameters reuses them).
GAITTRUST_CLONES
void update_tables(const KernelInput& in, KernelBuffers& buf) {
  const int n = in.samples;
  for (int w = 0; w < 2; ++w) {
    if (buf.table_samples[w] == n && buf.table_k[w] == in.temporal_multiplier[w]) {
      continue;
    }
    buf.table_samples[w] = n;
    buf.table_k[w] = in.temporal_multiplier[w];
    buf.sin_t[w].resize(static_cast<std::size_t>(n));
    buf.cos_t[w].resize(static_cast<std::size_t>(n));
    double* __restrict ts = buf.sin_t[w].data();
    double* __restrict tc = buf.cos_t[w].data();
    const double step = kTwoPi * in.temporal_multiplier[w] / n;
    // Separate loops: GCC would fuse sin and cos of one argument into sincos, which has no
    // vector variant in libmvec.
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      ts[i] = std::sin(step * i);
    }
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      tc[i] = std::cos(step * i);
    }
  }
}

// The joints' spatial phases, once per curve (not per block).
void spatial_phases(const KernelInput& in, KernelBuffers& buf) {
  const std::size_t joints = in.joints.size();
  buf.spatial_sin.resize(joints);
  buf.spatial_cos.resize(joints);
  for (std::size_t j = 0; j < joints; ++j) {
    buf.spatial_sin[j] = std::sin(in.joints[j].spatial_rad);
    buf.spatial_cos[j] = std::cos(in.joints[j].spatial_rad);
  }
}

// Before the blocks: the axes' buffers (for the speed), the temporal tables, the spatial phases.
[[gnu::always_inline]] inline void prepare_curve(const KernelInput& in, KernelBuffers& buf,
                                                 bool with_speed) {
  if (with_speed) {
    buf.resize(in.samples);
  }
  update_tables(in, buf);
  spatial_phases(in, buf);
}

// A block's start: the temporal tables of its samples, R = I, the current origin at `origin`
// (in the head point's frame), no sums yet.
[[gnu::always_inline]] inline void start_block(Block& blk, const KernelBuffers& buf, int base,
                                               int m, const double* origin) {
  for (int w = 0; w < 2; ++w) {
    std::copy_n(buf.sin_t[w].data() + base, m, blk.st[w]);
    std::copy_n(buf.cos_t[w].data() + base, m, blk.ct[w]);
  }
  for (int k = 0; k < 9; ++k) {
    std::fill_n(blk.r[k], m, (k % 4 == 0) ? 1.0 : 0.0);
  }
  for (int k = 0; k < 3; ++k) {
    std::fill_n(blk.p[k], m, origin[k]);
    std::fill_n(blk.s1[k], m, 0.0);
  }
  for (auto& v : blk.s2) {
    std::fill_n(v, m, 0.0);
  }
}

// A block's end: the chassis and the deviation from its sums.
[[gnu::always_inline]] inline void finish_block(const Block& blk, KernelBuffers& buf, int base,
                                                int m, double inv_count, const double* dir,
                                                bool with_speed, double* deviation_deg) {
  if (with_speed) {
    chassis_block<true>(blk, m, inv_count, dir, buf.ax[0].data() + base, buf.ax[1].data() + base,
                        buf.ax[2].data() + base, buf.ax[3].data() + base, buf.ax[4].data() + base,
                        buf.ax[5].data() + base, deviation_deg + base);
  } else {
    chassis_block<false>(blk, m, inv_count, dir, nullptr, nullptr, nullptr, nullptr, nullptr,
                         nullptr, deviation_deg + base);
  }
}

// One joint of a general chain applied to a block (conventions.md 18): alpha as in apply_joint,
// q = sign alpha + offset, the frame's origin moved by R t, R <- R M(q) with
// M(q) = a + cos q b + sin q c (the origin's rotation times Rot(axis, q), precomputed), then the
// child point p + R offset into the sums. sin q and cos q in loops of their own (see
// update_tables: GCC would fuse them into sincos, which has no vector variant).
[[gnu::always_inline]] inline void apply_chain_joint(Block& blk, const KernelJoint& jt,
                                                     const ChainKernelJoint& cj, double ss,
                                                     double cc, int m) {
  alignas(64) double sq[kBlock];
  alignas(64) double cq[kBlock];
  const double* __restrict tst = blk.st[jt.wave];
  const double* __restrict tct = blk.ct[jt.wave];
  const double b = jt.offset_rad, amp = jt.amplitude_rad, sign = cj.sign, off = cj.offset_rad;
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    sq[i] = sign * (b + amp * (ss * tct[i] + cc * tst[i])) + off;
  }
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    cq[i] = std::cos(sq[i]);
  }
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    sq[i] = std::sin(sq[i]);
  }
#pragma omp simd
  for (int i = 0; i < m; ++i) {
    double r[9], mm[9], n[9];
    for (int k = 0; k < 9; ++k) {
      r[k] = blk.r[k][i];
      mm[k] = cj.a[k] + cq[i] * cj.b[k] + sq[i] * cj.c[k];
    }
    double o[3];
    for (int row = 0; row < 3; ++row) {
      o[row] = blk.p[row][i] + r[row] * cj.t[0] + r[3 + row] * cj.t[1] + r[6 + row] * cj.t[2];
      blk.p[row][i] = o[row];
    }
    for (int col = 0; col < 3; ++col) {
      for (int row = 0; row < 3; ++row) {
        n[3 * col + row] =
            r[row] * mm[3 * col] + r[3 + row] * mm[3 * col + 1] + r[6 + row] * mm[3 * col + 2];
      }
    }
    double q[3];
    for (int row = 0; row < 3; ++row) {
      q[row] = o[row] + n[row] * cj.point[0] + n[3 + row] * cj.point[1] + n[6 + row] * cj.point[2];
    }
    for (int k = 0; k < 9; ++k) {
      blk.r[k][i] = n[k];
    }
    blk.s1[0][i] += q[0];
    blk.s1[1][i] += q[1];
    blk.s1[2][i] += q[2];
    blk.s2[0][i] += q[0] * q[0];
    blk.s2[1][i] += q[1] * q[1];
    blk.s2[2][i] += q[2] * q[2];
    blk.s2[3][i] += q[0] * q[1];
    blk.s2[4][i] += q[0] * q[2];
    blk.s2[5][i] += q[1] * q[2];
  }
}

}  // namespace

GAITTRUST_CLONES
void run_curve_kernel(const KernelInput& in, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle) {
  const int n = in.samples;
  const bool with_speed = angular_speed_rad_cycle != nullptr;
  prepare_curve(in, buf, with_speed);
  const std::size_t joints = in.joints.size();
  const double h = in.half_length_m;
  const double inv_count = 1.0 / static_cast<double>(joints + 1);
  const double origin[3] = {0.0, 0.0, 0.0};
  Block blk;
  for (int base = 0; base < n; base += kBlock) {
    const int m = std::min(kBlock, n - base);
    start_block(blk, buf, base, m, origin);
    for (std::size_t j = 0; j < joints; ++j) {
      const KernelJoint& jt = in.joints[j];
      const double ss = buf.spatial_sin[j], cc = buf.spatial_cos[j];
      const bool sqrt_cos =
          std::fabs(jt.offset_rad) + std::fabs(jt.amplitude_rad) < kSqrtCosLimitRad;
      if (jt.axis == 0) {
        sqrt_cos ? apply_joint<0, true>(blk, jt, ss, cc, h, m)
                 : apply_joint<0, false>(blk, jt, ss, cc, h, m);
      } else {
        sqrt_cos ? apply_joint<1, true>(blk, jt, ss, cc, h, m)
                 : apply_joint<1, false>(blk, jt, ss, cc, h, m);
      }
    }
    finish_block(blk, buf, base, m, inv_count, in.camera_dir, with_speed, deviation_deg);
  }
  if (with_speed) {
    angular_speed(buf, n, angular_speed_rad_cycle);
  }
}

GAITTRUST_CLONES
void run_chain_kernel(const KernelInput& in, const std::vector<ChainKernelJoint>& chain,
                      const double* head_point, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle) {
  const int n = in.samples;
  const bool with_speed = angular_speed_rad_cycle != nullptr;
  prepare_curve(in, buf, with_speed);
  const std::size_t joints = in.joints.size();
  const double inv_count = 1.0 / static_cast<double>(joints + 1);
  // Points relative to the head point, which the chassis code takes as the origin.
  const double origin[3] = {-head_point[0], -head_point[1], -head_point[2]};
  Block blk;
  for (int base = 0; base < n; base += kBlock) {
    const int m = std::min(kBlock, n - base);
    start_block(blk, buf, base, m, origin);
    for (std::size_t j = 0; j < joints; ++j) {
      apply_chain_joint(blk, in.joints[j], chain[j], buf.spatial_sin[j], buf.spatial_cos[j], m);
    }
    finish_block(blk, buf, base, m, inv_count, in.camera_dir, with_speed, deviation_deg);
  }
  if (with_speed) {
    angular_speed(buf, n, angular_speed_rad_cycle);
  }
}

}  // namespace gaittrust::detail
