#!/usr/bin/env python3
"""Writes the replay panel's 20k-pose frame-time inputs into a folder, with no build needed:
traj_20k.tum (estimate, 1 cm noise), gt_20k.tum (ground truth), phase_20k.csv (50 Hz phase log,
0.5 cycles/s). The same smooth Lissajous path as tests/benchmarks/synthetic_data.hpp, 30 Hz from
t = 1000 s; deterministic (fixed seed)."""
import math
import os
import random
import sys


def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def path(n, rate_hz, t0, noise_m, seed):
    rng = random.Random(seed)
    lines = []
    for i in range(n):
        s = t0 + i / rate_hz
        x, y, z = 3.0 * math.sin(0.05 * s), 2.0 * math.sin(0.07 * s + 0.3), 0.3 * math.sin(0.11 * s)
        if noise_m > 0:
            x, y, z = (c + rng.gauss(0.0, noise_m) for c in (x, y, z))
        yaw = math.atan2(0.14 * math.cos(0.07 * s + 0.3), 0.15 * math.cos(0.05 * s))
        roll = 0.2 * math.sin(0.9 * s)
        q = quat_mul((math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)),
                     (math.cos(roll / 2), math.sin(roll / 2), 0.0, 0.0))
        lines.append("%.6f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n" % (s, x, y, z, q[1], q[2], q[3], q[0]))
    return "".join(lines)


def write(path_, text):
    tmp = path_ + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path_)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_replay_20k.py OUT_DIR")
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    t0, n, rate = 1000.0, 20000, 30.0
    write(os.path.join(out, "traj_20k.tum"), path(n, rate, t0, 0.01, 3))
    write(os.path.join(out, "gt_20k.tum"), path(n, rate, t0, 0.0, 1))
    seconds = n / rate + 1.0
    rows = ["timestamp_s,phase\n"]
    for k in range(int(seconds * 50.0) + 1):
        t = t0 + k / 50.0
        p = 0.5 * (t - t0)
        rows.append("%.3f,%.5f\n" % (t, p - math.floor(p)))
    write(os.path.join(out, "phase_20k.csv"), "".join(rows))


if __name__ == "__main__":
    main()
