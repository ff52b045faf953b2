#!/usr/bin/env python3
"""The table of scripts/servo_timing_experiment.sh: joint tracking error of uniform, step and
servo-feasible timing on physics, per gait and ground (mean and sample sd over the bump seeds).
Usage: servo_timing_experiment_table.py OUT_DIR W A [EXTRA]  (writes OUT_DIR/runs.csv and OUT_DIR/table.md)"""
import csv
import json
import os
import re
import statistics
import sys

out, w, a = sys.argv[1], sys.argv[2], sys.argv[3]
extra = sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] else "none"
rows = []
for name in sorted(os.listdir(os.path.join(out, "runs"))):
    m = re.fullmatch(r"(\w+?)_(uniform|step|servo)_s(\d+)", name)
    report = os.path.join(out, "runs", name, "report.json")
    if not m or not os.path.isfile(report):
        continue
    r = json.load(open(report))
    rows.append({
        "gait": m.group(1), "variant": m.group(2), "seed": int(m.group(3)),
        "rms_rad": r["joint_tracking_rms_rad"],
        "max_rad": max(j["max_rad"] for j in r["joint_tracking"]),
        "min_amplitude_ratio": min(j["amplitude_ratio"] for j in r["joint_tracking"]),
        "commanded_peak_rad_s": r["commanded_peak_joint_speed_rad_s"],
        "saturation_share": r["saturation_share"],
        "distance_m_per_cycle": r["distance_m_per_cycle"],
        "speed_m_s": r["speed_m_s"],
    })
keys = list(rows[0].keys())
with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
    wr = csv.DictWriter(f, keys)
    wr.writeheader()
    wr.writerows(rows)

def cell(values, digits):
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ±{statistics.stdev(values):.{digits}f}"

def summary(gait):
    text = open(os.path.join(out, "timing", f"{gait}_servo.txt")).read()
    return re.search(r"highest feasible average rate (\S+)", text).group(1)

lines = [f"W = {w} rad/s (timing and locomote), A = {a} cycles/s^2, more locomote options: {extra}; "
         "plane: seed 0, one run; "
         "bumps: seeds 1-3, mean ± sd.", "",
         "| gait | rate cycles/s (highest servo-feasible) | ground | timing | joint rms mrad | "
         "joint max mrad | least amplitude ratio | commanded peak rad/s | saturation share | "
         "m per cycle | m/s |",
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
rates = {"slither": "0.4", "sidewind": "0.25"}
for gait in ("slither", "sidewind"):
    for ground, seeds in (("plane", {0}), ("bumps", {1, 2, 3})):
        for variant in ("uniform", "step", "servo"):
            sel = [r for r in rows if r["gait"] == gait and r["variant"] == variant
                   and r["seed"] in seeds]
            if not sel:
                continue
            col = lambda k, s=1.0: [r[k] * s for r in sel]
            lines.append(
                f"| {gait} | {rates[gait]} ({summary(gait)}) | {ground} | {variant} | "
                f"{cell(col('rms_rad', 1000), 1)} | {cell(col('max_rad', 1000), 1)} | "
                f"{cell(col('min_amplitude_ratio'), 3)} | {cell(col('commanded_peak_rad_s'), 2)} | "
                f"{cell(col('saturation_share'), 3)} | {cell(col('distance_m_per_cycle'), 3)} | "
                f"{cell(col('speed_m_s'), 3)} |")
open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
