// Built with -O3 -ffast-math -fopenmp-simd (see core/CMakeLists.txt): no isnan/isfinite here.
#include "curve_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gaittrust/virtual_chassis.hpp>

// One clone per instruction set, chosen at load time: -march=native would not travel.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GAITTRUST_NO_CLONES)
#define GAITTRUST_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAITTRUST_CLONES
#endif

namespace gaittrust::detail {

void KernelBuffers::resize(int s) {
  if (s == samples) return;
  samples = s;
  for (auto& v : ax) v.assign(static_cast<std::size_t>(s), 0.0);
}

namespace {

constexpr double kSqrtCosLimitRad = 1.45;

// Columns a and b of R turn by the joint: a' = c a + s b, b' = -s a + c b (with the signs folded
// into s by the caller).
inline void turn_columns(double* __restrict a0, double* __restrict a1, double* __restrict a2,
                         double* __restrict b0, double* __restrict b1, double* __restrict b2,
                         const double* __restrict sn, const double* __restrict cs, int n) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double c = cs[i], s = sn[i];
    const double x0 = a0[i], x1 = a1[i], x2 = a2[i];
    const double y0 = b0[i], y1 = b1[i], y2 = b2[i];
    a0[i] = c * x0 + s * y0;
    a1[i] = c * x1 + s * y1;
    a2[i] = c * x2 + s * y2;
    b0[i] = c * y0 - s * x0;
    b1[i] = c * y1 - s * x1;
    b2[i] = c * y2 - s * x2;
  }
}

}  // namespace

GAITTRUST_CLONES
void run_curve_kernel(const KernelInput& in, KernelBuffers& buf, double* deviation_deg,
                      double* angular_speed_rad_cycle) {
  const int n = in.samples;
  buf.resize(n);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double h = in.half_length_m;
  const double inv_count = 1.0 / static_cast<double>(in.joints.size() + 1);
  const double dx = in.camera_dir[0], dy = in.camera_dir[1], dz = in.camera_dir[2];
  double* __restrict xx = buf.ax[0].data();
  double* __restrict xy = buf.ax[1].data();
  double* __restrict xz = buf.ax[2].data();
  double* __restrict yx = buf.ax[3].data();
  double* __restrict yy = buf.ax[4].data();
  double* __restrict yz = buf.ax[5].data();
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;

  // Blocks of kBlock samples keep every per-sample array of the chain in L1 cache while the
  // joints are applied one after another (the whole-curve arrays would stream through L2).
  constexpr int kBlock = 128;
  alignas(64) double st[2][kBlock], ct[2][kBlock];
  alignas(64) double r[9][kBlock];
  alignas(64) double px[kBlock], py[kBlock], pz[kBlock];
  alignas(64) double sx[kBlock], sy[kBlock], sz[kBlock];
  alignas(64) double sxx[kBlock], syy[kBlock], szz[kBlock], sxy[kBlock], sxz[kBlock], syz[kBlock];
  alignas(64) double sn[kBlock], cs[kBlock];
  for (int base = 0; base < n; base += kBlock) {
    const int m = std::min(kBlock, n - base);
    for (int w = 0; w < 2; ++w) {
      const double step = kTwoPi * in.temporal_multiplier[w] / n;
      // Separate loops: GCC would fuse sin and cos of one argument into sincos, which has no
      // vector variant in libmvec.
#pragma omp simd
      for (int i = 0; i < m; ++i) st[w][i] = std::sin(step * (base + i));
#pragma omp simd
      for (int i = 0; i < m; ++i) ct[w][i] = std::cos(step * (base + i));
    }
    for (int k = 0; k < 9; ++k) std::fill_n(r[k], m, (k % 4 == 0) ? 1.0 : 0.0);
    for (double* v : {px, py, pz, sx, sy, sz, sxx, syy, szz, sxy, sxz, syz}) std::fill_n(v, m, 0.0);

    for (const KernelJoint& jt : in.joints) {
      const double* __restrict tst = st[jt.wave];
      const double* __restrict tct = ct[jt.wave];
      const double ss = std::sin(jt.spatial_rad), cc = std::cos(jt.spatial_rad);
      const double b = jt.offset_rad, a = jt.amplitude_rad;
      const double sign = jt.axis == 0 ? -1.0 : 1.0;
      // sin(Omega n + 2 pi k phi) by angle addition from the per-wave tables; sin and cos of
      // alpha in separate loops (see above).
#pragma omp simd
      for (int i = 0; i < m; ++i) sn[i] = sign * std::sin(b + a * (ss * tct[i] + cc * tst[i]));
      if (std::fabs(b) + std::fabs(a) < kSqrtCosLimitRad) {
        // |alpha| < 1.45 rad: cos alpha = sqrt(1 - sin^2 alpha) > 0.12, accurate to a few ulp
        // and much cheaper than a second vector cos.
#pragma omp simd
        for (int i = 0; i < m; ++i) cs[i] = std::sqrt(1.0 - sn[i] * sn[i]);
      } else {
#pragma omp simd
        for (int i = 0; i < m; ++i) cs[i] = std::cos(b + a * (ss * tct[i] + cc * tst[i]));
      }
      // Half a module along the old -z axis (column 2 of R), before the joint turns.
#pragma omp simd
      for (int i = 0; i < m; ++i) {
        px[i] -= h * r[6][i];
        py[i] -= h * r[7][i];
        pz[i] -= h * r[8][i];
      }
      if (jt.axis == 0) {
        // R Rot(x, -alpha): col1' = c col1 - s col2, col2' = s col1 + c col2.
        turn_columns(r[3], r[4], r[5], r[6], r[7], r[8], sn, cs, m);
      } else {
        // R Rot(y, -alpha): col0' = c col0 + s col2, col2' = -s col0 + c col2.
        turn_columns(r[0], r[1], r[2], r[6], r[7], r[8], sn, cs, m);
      }
#pragma omp simd
      for (int i = 0; i < m; ++i) {
        const double x = px[i] - h * r[6][i], y = py[i] - h * r[7][i], z = pz[i] - h * r[8][i];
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

  #pragma omp simd
    for (int i = 0; i < m; ++i) {
      const double mx = sx[i] * inv_count, my = sy[i] * inv_count, mz = sz[i] * inv_count;
      const double c00 = sxx[i] * inv_count - mx * mx;
      const double c11 = syy[i] * inv_count - my * my;
      const double c22 = szz[i] * inv_count - mz * mz;
      const double c01 = sxy[i] * inv_count - mx * my;
      const double c02 = sxz[i] * inv_count - mx * mz;
      const double c12 = syz[i] * inv_count - my * mz;
      // Largest eigenvalue in closed form (trigonometric method for symmetric 3x3).
      const double q = (c00 + c11 + c22) / 3.0;
      const double off = c01 * c01 + c02 * c02 + c12 * c12;
      const double d0 = c00 - q, d1 = c11 - q, d2 = c22 - q;
      const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0) + 1e-300;
      const double det = d0 * (d1 * d2 - c12 * c12) - c01 * (c01 * d2 - c12 * c02) +
                         c02 * (c01 * c12 - d1 * c02);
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
      if (nv > ne) { e0 = v0; e1 = v1; e2 = v2; ne = nv; }
      if (nw > ne) { e0 = w0; e1 = w1; e2 = w2; ne = nw; }
      double inv = 1.0 / std::sqrt(ne + 1e-300);
      // Signed toward the head: x . (p_0 - c) >= 0 with p_0 = 0.
      if (e0 * mx + e1 * my + e2 * mz > 0.0) inv = -inv;
      const double x0 = e0 * inv, x1 = e1 * inv, x2 = e2 * inv;
      // y: the dominant direction of C restricted to the plane normal to x (a 2x2 problem in an
      // orthonormal basis t, b of that plane), robust where the two smaller variances are close.
      const bool use_x = std::fabs(x0) < 0.8;
      // t = normalize(e cross x) with e = unit x (or unit y when x is close to it).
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
      const double lambda2 = 0.5 * (ptt + pbb) + std::sqrt(half_diff * half_diff + ptb * ptb);
      // The dominant eigenvector's angle in the plane by half-angle formulas (no sincos).
      const double radius = std::sqrt(half_diff * half_diff + ptb * ptb) + 1e-300;
      const double cos2 = half_diff / radius;
      const double ca = std::sqrt(std::max(0.0, 0.5 * (1.0 + cos2)));
      const double sa = std::copysign(std::sqrt(std::max(0.0, 0.5 * (1.0 - cos2))), ptb);
      double y0 = ca * t0 + sa * b0;
      double y1 = ca * t1 + sa * b1;
      double y2 = ca * t2 + sa * b2;
      // A straight line: y is the head's x axis (1, 0, 0) with its x component removed.
      const bool degenerate = lambda2 < kDegenerateVarianceRatio * lambda1;
      const double hy0 = 1.0 - x0 * x0, hy1 = -x0 * x1, hy2 = -x0 * x2;
      const double hn = 1.0 / std::sqrt(hy0 * hy0 + hy1 * hy1 + hy2 * hy2 + 1e-300);
      y0 = degenerate ? hy0 * hn : y0;
      y1 = degenerate ? hy1 * hn : y1;
      y2 = degenerate ? hy2 * hn : y2;
      xx[base + i] = x0;
      xy[base + i] = x1;
      xz[base + i] = x2;
      yx[base + i] = y0;
      yy[base + i] = y1;
      yz[base + i] = y2;
      // Deviation of the camera direction from x; atan2 keeps precision near 0.
      const double k0 = x1 * dz - x2 * dy, k1 = x2 * dx - x0 * dz, k2 = x0 * dy - x1 * dx;
      deviation_deg[base + i] =
          std::atan2(std::sqrt(k0 * k0 + k1 * k1 + k2 * k2), x0 * dx + x1 * dy + x2 * dz) * kRadToDeg;
    }
  }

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
  for (int i = 0; i < n - 1; ++i) angular_speed_rad_cycle[i] = step_angle(i, i + 1, 1.0);
  // Wrapping step: sample 0 re-signed to be continuous with the last sample.
  const int last = n - 1;
  const double flip =
      (yx[0] * yx[last] + yy[0] * yy[last] + yz[0] * yz[last]) < 0.0 ? -1.0 : 1.0;
  angular_speed_rad_cycle[last] = step_angle(last, 0, flip);
}

}  // namespace gaittrust::detail
