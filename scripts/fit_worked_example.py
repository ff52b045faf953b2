#!/usr/bin/env python3
"""The worked example of docs/robots.md "Fitting": a sidewind log synthesised through a servo
model (first-order lag, speed limit, noise), then `gait fit` against the command and the trusted
share at 15 deg of the gait, the commanded log and the measured log.
usage: PYTHONPATH=build/python scripts/fit_worked_example.py build/app/gaittrust [TAU_S LIMIT_RAD_S]"""
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import gaittrust

exe = sys.argv[1]
tau = float(sys.argv[2]) if len(sys.argv) > 2 else 0.15
limit = float(sys.argv[3]) if len(sys.argv) > 3 else 1.5
gait = gaittrust.preset("sidewind")
n = gait.joints
rng = np.random.default_rng(22)
rest, ramp, steady, dt, sub = 1.0, 1.0, 16.0, 0.01, 10
total = 2 * (rest + ramp) + steady
x = np.zeros(n)
cmd_rows, state_rows = [], []
phase = 0.0
for step in range(int(total / dt)):
    t = step * dt
    for s in range(sub):
        ts = t + s * dt / sub
        env = min(max(min(ts - rest, total - rest - ts) / ramp, 0.0), 1.0)
        u = env * np.asarray(gait.joint_angles_rad(phase % 1.0))
        if s == 0:  # both at time t, before the servo steps on
            cmd_rows.append((u.copy(), 1765000000.0 + t))
            state_rows.append((x + rng.normal(0.0, 0.01, n), 1765000000.0 + t))
        x += np.clip((u - x) / tau, -limit, limit) * dt / sub
        phase += dt / sub * gait.cycles_per_s


def share(trust_json):
    return sum(i["end"] - i["begin"] for i in json.load(open(trust_json))["intervals"])


with tempfile.TemporaryDirectory() as d:
    paths = {}
    for name, rows in (("commands", cmd_rows), ("states", state_rows)):
        paths[name] = os.path.join(d, name + ".csv")
        with open(paths[name], "w") as f:
            for q, t in rows:
                f.write(",".join("%.6f" % v for v in q) + ",%.4f\n" % t)
    run = lambda *a: subprocess.run([exe, *a], check=True, capture_output=True, text=True)
    print(run("gait", "fit", "--joint-log", paths["states"], "--against", paths["commands"],
              "--like", os.path.join(os.path.dirname(__file__), "..", "assets", "gaits",
                                     "sidewind.gait.json"),
              "--report", os.path.join(d, "r.json")).stdout.splitlines()[1])
    r = json.load(open(os.path.join(d, "r.json")))
    print("ratio median %.3f, lag median %.3f s, residual %.4f rad" % (
        float(np.median([j["amplitude_ratio"] for j in r["joints"]])),
        float(np.median([j["lag_s"] for j in r["joints"]])), r["residual_rad"]))
    run("trust", "--preset", "sidewind", "--threshold-deg", "15", "--out", os.path.join(d, "g.json"))
    print("gait: trusted share at 15 deg %.3f" % share(os.path.join(d, "g.json")))
    for name in ("commands", "states"):
        c, t = os.path.join(d, name + ".curve.csv"), os.path.join(d, name + ".trust.json")
        run("curve", "--joint-log", paths[name], "--preset", "sidewind", "--out", c)
        run("trust", "--curve", c, "--threshold-deg", "15", "--out", t)
        print("%s: trusted share at 15 deg %.3f" % (name, share(t)))
