#!/usr/bin/env python3
"""The table of scripts/timing_experiment.sh: OUT_DIR/runs.csv (one row per run and variant) and
a Markdown table on stdout (one row per gait, pitch, rate and variant; mean +- sample standard
deviation over the seeds). Reads the reports (format gaittrust.simulation/2) and phase logs in
OUT_DIR/runs and the designer's messages in OUT_DIR/timing. Usage: timing_experiment_table.py OUT_DIR
"""
import csv
import json
import os
import statistics
import sys

out = sys.argv[1]
runs = os.path.join(out, "runs")


def measured_cycles_per_s(folder, cycle_s):
    """Average phase rate over the whole cycles of the run, from its phase log: the unwrapped
    phase at the frame nearest the last whole cycle, over that frame's time."""
    with open(os.path.join(folder, "phase.csv")) as f:
        rows = [(float(r["timestamp_s"]), float(r["phase"])) for r in csv.DictReader(f)]
    unwrapped, turns, last = [], 0, rows[0][1]
    for _, p in rows:
        if p < last - 0.5:
            turns += 1
        last = p
        unwrapped.append(turns + p)
    n = int(rows[-1][0] / cycle_s + 1e-9)
    if n < 1:
        return None
    k = min(range(len(rows)), key=lambda i: abs(rows[i][0] - n * cycle_s))
    return unwrapped[k] / rows[k][0]


def measures(side):
    """(ate, rpe, map) of the odometry chain and of the optimised graph, None where absent."""
    def pick(d):
        return (None if d["ate"] is None else d["ate"]["rmse_m"],
                None if d["rpe"] is None else d["rpe"]["trans_rmse_m"], d["map_rms_m"])
    opt = side.get("optimized")
    return pick(side), (pick(opt) if opt else (None, None, None))


rows = []  # one per (gait, pitch, rate, variant, seed)
for name in sorted(os.listdir(runs)):
    path = os.path.join(runs, name)
    if not os.path.isfile(os.path.join(path, "report.json")):
        continue
    with open(os.path.join(path, "report.json")) as f:
        r = json.load(f)
    assert r["format"] == "gaittrust.simulation/2" and r.get("motion") == "stride", name
    key, kind, seed = name.rsplit("_", 2)
    gait, pitch, rate = key.split("_")
    rate = float(rate[1:])
    # The cycle: the timing table's (designed), else the uniform rate's.
    cycle_s = r["timing_cycle_time_s"] if kind == "designed" else 1.0 / rate
    measured = measured_cycles_per_s(path, cycle_s)
    sides = [("a", "unfiltered"), ("b", "filtered")] if kind == "uniform" else [("c", "filtered")]
    for variant, side in sides:
        s = r[side]
        odo, opt = measures(s)
        rows.append(dict(gait=gait, pitch=int(pitch[1:]), rate=rate, variant=variant,
                         seed=int(seed[1:]), cycle_s=cycle_s, stride_m=r["stride_m"],
                         speed_m_s=r["stride_m"] / cycle_s,
                         measured_speed_m_s=None if measured is None else r["stride_m"] * measured,
                         frames=r["frames"], trusted=r["trusted_frames"], used=s["frames_used"],
                         tracked=s["vertices"], failures=s["tracking_failures"],
                         reasons=s["failure_reasons"], ate_opt=opt[0], rpe_opt=opt[1],
                         map_opt=opt[2], ate_odo=odo[0], rpe_odo=odo[1], map_odo=odo[2]))

rows.sort(key=lambda r: (r["gait"], r["pitch"], r["rate"], r["variant"], r["seed"]))
cols = ["gait", "pitch", "rate", "variant", "seed", "cycle_s", "stride_m", "speed_m_s",
        "measured_speed_m_s", "frames", "trusted", "used", "tracked", "failures", "ate_opt",
        "rpe_opt", "map_opt", "ate_odo", "rpe_odo", "map_odo"]
with open(os.path.join(out, "runs.csv"), "w") as f:
    f.write(",".join(cols) + ",failure_reasons\n")
    for r in rows:
        f.write(",".join("" if r[c] is None else ("%.6g" % r[c] if isinstance(r[c], float)
                                                   else str(r[c])) for c in cols) +
                "," + ";".join("%s=%d" % kv for kv in sorted(r["reasons"].items())) + "\n")


def mm(values):
    """Mean +- sample sd in mm; "(n=K)" when only K of the seeds have the measure (ATE and RPE
    need 3 tracked poses)."""
    v = [x * 1000 for x in values if x is not None]
    if not v:
        return "-"
    return ("%.1f" % statistics.mean(v) + ("" if len(v) == 1 else " ±%.1f" % statistics.stdev(v)) +
            ("" if len(v) == len(values) else " (n=%d)" % len(v)))


print("| gait | pitch deg | cycles/s | m/s (measured) | variant | cycle s | frames (trusted) | used"
      " | tracked | failures (reasons, all seeds) | ATE opt | ATE odo | RPE opt | RPE odo"
      " | map opt | map odo | seeds |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- "
      "| --- | --- |")
groups = {}
for r in rows:
    groups.setdefault((r["gait"], -r["pitch"], r["rate"], r["variant"]), []).append(r)
keys = set(groups)
# Designed timings that could not reach the rate: one row naming why.
for name in sorted(os.listdir(os.path.join(out, "timing"))):
    if name.endswith(".txt") and not os.path.exists(os.path.join(out, "timing", name[:-4] + ".json")):
        gait, pitch, rate = name[:-4].split("_")
        keys.add((gait, -int(pitch[1:]), float(rate[1:]), "c"))
for key in sorted(keys):
    gait, npitch, rate, variant = key
    if key not in groups:
        msg = open(os.path.join(out, "timing", "%s_p%d_a%g.txt" % (gait, -npitch, rate))).read()
        # "expected an average rate below R cycles/s: ..." -> the highest reachable rate
        below = msg.split("rate below ")[1].split()[0] if "rate below " in msg else None
        why = ("no designed timing reaches it (at most %.3g cycles/s)" % float(below) if below
               else msg.strip())
        print("| %s | %d | %g | - | c | - | not run: %s | | | | | | | | | | 0 |"
              % (gait, -npitch, rate, why))
        continue
    g = groups[key]
    reasons = {}
    for r in g:
        for k, v in r["reasons"].items():
            reasons[k] = reasons.get(k, 0) + v
    measured = [r["measured_speed_m_s"] for r in g if r["measured_speed_m_s"] is not None]
    print("| %s | %d | %g | %.4f (%s) | %s | %.3f | %.0f (%.0f) | %.0f | %.1f | %.1f (%s) | %s | %s "
          "| %s | %s | %s | %s | %d |" % (
              gait, -npitch, rate, g[0]["speed_m_s"],
              "%.4f" % statistics.mean(measured) if measured else "-", variant, g[0]["cycle_s"],
              statistics.mean(r["frames"] for r in g), statistics.mean(r["trusted"] for r in g),
              statistics.mean(r["used"] for r in g), statistics.mean(r["tracked"] for r in g),
              statistics.mean(r["failures"] for r in g),
              ", ".join("%s %d" % kv for kv in sorted(reasons.items())) or "none",
              mm([r["ate_opt"] for r in g]), mm([r["ate_odo"] for r in g]),
              mm([r["rpe_opt"] for r in g]), mm([r["rpe_odo"] for r in g]),
              mm([r["map_opt"] for r in g]), mm([r["map_odo"] for r in g]), len(g)))
