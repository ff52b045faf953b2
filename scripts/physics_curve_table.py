#!/usr/bin/env python3
"""The model's curve against the physical one (docs/experiment.md, "The curve on a robot that
slips"): for every preset, the deviation curve of the kinematic model (`curve --preset P`), and of
`locomote` runs with ideal servos (no speed or torque limit) and with servo limits (LIMIT_RAD_S,
default 2 rad/s, and 5 N m), each taken three ways: `curve --joint-log DIR/joints.csv --period 1`
(the measured joints through the model: the camera against the chassis' long axis) and
`curve --recording DIR/head.tum --phase-log DIR/phase.csv --reference-frames DIR/chassis.tum`
(the simulated camera against the simulated chassis' long axis, from the recorded poses) and
`curve --recording DIR/head.tum --phase-log DIR/phase.csv` (the simulated camera against the
direction of travel over the surrounding cycle, the paper's wording). Each curve's trusted windows
under the default 15 deg rule (`trust --curve C --threshold-deg 15`), its peak deviation and its
trusted share. Two Markdown tables on stdout (the curves; the runs' report numbers); the runs and curves in
OUT_DIR (a run whose report.json is there is not run again).
Settings by environment: G (default build/app/gaittrust), CYCLES (default 6, at 1 cycle/s),
LIMIT_RAD_S (default 2), THRESHOLD_DEG (default 15). Usage: physics_curve_table.py OUT_DIR
"""
import csv
import json
import math
import os
import subprocess
import sys

out = sys.argv[1]
G = os.environ.get("G", "build/app/gaittrust")
CYCLES = os.environ.get("CYCLES", "6")
LIMIT = os.environ.get("LIMIT_RAD_S", "2")
THRESHOLD = os.environ.get("THRESHOLD_DEG", "15")
PRESETS = ["slither", "sidewind", "rolling", "lateral_undulation", "linear_progression",
           "rolling_helix"]
SERVOS = {"ideal servos": ["--max-joint-speed", "10000", "--max-joint-torque", "1000000"],
          "servo limits": ["--max-joint-speed", LIMIT, "--max-joint-torque", "5"]}


def run(args):
    subprocess.run([G] + args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


def header(path):
    """The `# gaittrust.curve/1 key=value ...` line's values."""
    with open(path) as f:
        first = f.readline().split()[1:]
    return dict(kv.split("=", 1) for kv in first if "=" in kv)


def peak_deg(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]
    return max(float(r["deviation_deg"]) for r in rows if r["deviation_deg"])


def windows(path, shift):
    """The trusted intervals (begin, end) of the curve at the rule, moved by `shift` cycles."""
    table = path + ".trust.json"
    run(["trust", "--curve", path, "--threshold-deg", THRESHOLD, "--out", table])
    with open(table) as f:
        intervals = json.load(f)["intervals"]
    return [((i["begin"] + shift) % 1.0, (i["end"] + shift) % 1.0) for i in intervals
            if i["trust"] > 0]


def phase_at(folder, t):
    """The run's phase at time t (its phase log's nearest row)."""
    with open(os.path.join(folder, "phase.csv")) as f:
        rows = [(float(r["timestamp_s"]), float(r["phase"])) for r in csv.DictReader(f)]
    return min(rows, key=lambda r: abs(r[0] - t))[1]


def row(preset, model, reference, path, shift=0.0):
    w = windows(path, shift)
    share = sum((e - b) % 1.0 for b, e in w)
    text = ", ".join(f"{b:.2f}-{e:.2f}" for b, e in sorted(w)) or "none"
    return (f"| {preset} | {model} | {reference} | {len(w)}: {text} | {peak_deg(path):.1f} | "
            f"{100 * share:.0f} % |")


def main():
    os.makedirs(out, exist_ok=True)
    runs = []
    print(f"| preset | model | deviation against | trusted windows at {THRESHOLD} deg (phase) "
          "| peak deg | trusted share |")
    print("| --- | --- | --- | --- | --- | --- |")
    for preset in PRESETS:
        kin = os.path.join(out, f"{preset}_kinematic.csv")
        run(["curve", "--preset", preset, "--samples", "100", "--out", kin])
        print(row(preset, "kinematic", "chassis axis", kin))
        for servo, flags in SERVOS.items():
            folder = os.path.join(out, f"{preset}_{'ideal' if servo == 'ideal servos' else 'limits'}")
            if not os.path.exists(os.path.join(folder, "report.json")):
                run(["locomote", "--preset", preset, "--cycles", CYCLES, "--cycles-per-s", "1",
                     "--out", folder] + flags)
            joints = folder + "_joints.csv"
            run(["curve", "--joint-log", os.path.join(folder, "joints.csv"), "--period", "1",
                 "--out", joints])
            # The joint log's curve starts its phase at its window's start: moved to the gait's.
            shift = phase_at(folder, float(header(joints)["window_begin_s"]))
            print(row(preset, f"physics, {servo}", "chassis axis (joints)", joints, shift))
            chassis = folder + "_chassis.csv"
            run(["curve", "--recording", os.path.join(folder, "head.tum"), "--phase-log",
                 os.path.join(folder, "phase.csv"), "--reference-frames",
                 os.path.join(folder, "chassis.tum"), "--out", chassis])
            print(row(preset, f"physics, {servo}", "chassis axis (head.tum in chassis.tum)",
                      chassis))
            travel = folder + "_travel.csv"
            run(["curve", "--recording", os.path.join(folder, "head.tum"), "--phase-log",
                 os.path.join(folder, "phase.csv"), "--out", travel])
            print(row(preset, f"physics, {servo}", "direction of travel (head.tum)", travel))
            with open(os.path.join(folder, "report.json")) as f:
                r = json.load(f)
            runs.append(f"| {preset} | {servo} | {r['distance_m_per_cycle']:.3f} | "
                        f"{r['direction_deg']:.0f} | {r['heading_change_deg_per_cycle']:.1f} | "
                        f"{r['slip']:.2f} | {r['amplitude_ratio']:.2f} | "
                        f"{r['joint_tracking_rms_rad']:.3f} |")
    print()
    print("| preset | servos | m per cycle | direction deg | heading deg/cycle | slip | amplitude "
          "ratio | tracking RMS rad |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    print("\n".join(runs))


if __name__ == "__main__":
    main()
