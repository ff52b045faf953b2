#!/usr/bin/python3
"""How well `gaittrust curve --joint-log` finds the period and the steady window (docs/conventions.md 19).

Synthetic 16-joint logs of a compound serpenoid (lateral and dorsal waves, amplitude 0.6 rad,
0.0465 cycles/module, a 3 pi / 4 shift, as the sidewind preset), at 100 Hz with 0.01 rad of noise,
a random-walk period jitter of +-2 %, 1 s of rest, ramps of 1 s in and out, 12 s steady; for each
period and seed the estimated period and window are compared with the truth. Usage:
  scripts/measure_joint_log_period.py build/app/gaittrust
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np


def synth(period_s, seed, jitter=0.02, noise=0.01, ramp_s=1.0, steady_s=12.0, rate_hz=100.0):
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 1.0 + 2 * ramp_s + steady_s + 1.0, 1.0 / rate_hz)
    scale = np.clip(1.0 + np.cumsum(rng.normal(0.0, jitter * 0.05, t.size)), 1 - jitter, 1 + jitter)
    moving = t >= 1.0
    phase = np.cumsum(np.where(moving, scale / (period_s * rate_hz), 0.0))
    env = np.clip(np.minimum((t - 1.0) / ramp_s, (t[-1] - 1.0 - t) / ramp_s), 0.0, 1.0)
    n = np.arange(1, 17)
    shift = np.where(n % 2 == 0, 0.75 * math.pi, 0.0)
    angles = 0.6 * np.sin(2 * math.pi * 0.0465 * n[None, :] + 2 * math.pi * phase[:, None] +
                          shift[None, :])
    angles = env[:, None] * angles + rng.normal(0.0, noise, angles.shape)
    steady = (t >= 1.0 + ramp_s) & (t <= t[-1] - 1.0 - ramp_s)
    true_period = steady_s / (phase[steady][-1] - phase[steady][0])
    return t, angles, true_period, (1.0 + ramp_s, t[-1] - 1.0 - ramp_s)


def main():
    cli = sys.argv[1]
    print("| period (s) | seeds | period error, mean abs / max (%) | window start after ramp end (s) | window end before ramp start (s) |")
    print("| --- | --- | --- | --- | --- |")
    for period in (0.5, 1.0, 1.5708, 3.0):
        errors, starts, ends = [], [], []
        for seed in range(10):
            t, a, true_period, (b, e) = synth(period, seed)
            with tempfile.TemporaryDirectory() as d:
                log = os.path.join(d, "log.csv")
                np.savetxt(log, np.column_stack([a, t + 1.7e9]), delimiter=",", fmt=["%.10g"] * 16 + ["%.6f"])
                out = os.path.join(d, "c.csv")
                subprocess.run([cli, "curve", "--joint-log", log, "--out", out], check=True,
                               capture_output=True)
                head = open(out).readline().split()
                kv = dict(x.split("=", 1) for x in head[2:])
            errors.append(abs(float(kv["period_s"]) - true_period) / true_period * 100)
            starts.append(float(kv["window_begin_s"]) - 1.7e9 - b)
            ends.append(e - (float(kv["window_end_s"]) - 1.7e9))
        print(f"| {period:g} | 10 | {np.mean(errors):.2f} / {np.max(errors):.2f} | "
              f"{min(starts):.2f} .. {max(starts):.2f} | {min(ends):.2f} .. {max(ends):.2f} |")


if __name__ == "__main__":
    main()
