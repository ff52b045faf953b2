#!/usr/bin/env python3
"""A vectorised numpy implementation of the deviation curve, the speed baseline for the C++ kernel.

Written from docs/conventions.md (vectorised over samples, one joint at a time), used
only to measure the speed ratio reported in docs/performance.md; it is not part of the tests.
Run: python3 tests/benchmarks/numpy_reference_curve.py [--gaits N]   (needs python3-numpy)
"""
import argparse
import time

import numpy as np


def rot(axis, a):
    c, s = np.cos(a), np.sin(a)
    z, o = np.zeros_like(a), np.ones_like(a)
    if axis == 0:
        rows = [[o, z, z], [z, c, -s], [z, s, c]]
    else:
        rows = [[c, z, s], [z, o, z], [-s, z, c]]
    return np.stack([np.stack(r, -1) for r in rows], -2)


def curve(joints=16, amp=0.6, omega=2 * np.pi * 0.0465, delta=3 * np.pi / 4, samples=1000, length=0.0639):
    phi = np.arange(samples) / samples
    r = np.tile(np.eye(3), (samples, 1, 1))
    p = np.zeros((samples, 3))
    pts = [p]
    half = np.array([0.0, 0.0, -length / 2])
    for j in range(joints):
        shift = 0.0 if j % 2 == 0 else delta
        a = amp * np.sin(omega * (j + 1) + 2 * np.pi * phi + shift)
        joint = p + r @ half
        r = r @ rot(j % 2, -a)
        p = joint + r @ half
        pts.append(p)
    pts = np.stack(pts, 1)
    c = pts.mean(1)
    x = pts - c[:, None, :]
    cov = np.einsum("sni,snj->sij", x, x) / (joints + 1)
    _, v = np.linalg.eigh(cov)
    ax = v[:, :, 2]
    ax *= np.where(np.einsum("si,si->s", ax, -c) < 0, -1.0, 1.0)[:, None]
    d = np.array([0.0, 0.0, 1.0])
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(ax, d), axis=1), ax @ d))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gaits", type=int, default=50)
    args = ap.parse_args()
    print("max deviation %.3f deg (sidewind; conventions.md says 102.24)" % curve().max())
    times = []
    for i in range(args.gaits):
        t = time.perf_counter()
        curve(amp=0.4 + 0.2 * i / args.gaits)
        times.append(time.perf_counter() - t)
    times.sort()
    print("numpy curve, 16 joints x 1000 samples: best %.2f ms, median %.2f ms over %d gaits"
          % (times[0] * 1e3, times[len(times) // 2] * 1e3, len(times)))


if __name__ == "__main__":
    main()
