#!/usr/bin/env python3
"""Tables of scripts/optimise_experiment.sh's runs (docs/optimise.md): per run and side
(unfiltered, filtered) the body's average speed on MuJoCo, the frames tracked (coverage), the ATE
on the run's own tracked frames and on the frames both sides tracked (`gaittrust ate
--common-with`), and the map error; each cell `odometry -> optimised graph`. Then the mean over
seeds of the optimised numbers, preset against chosen gait.
Usage: optimise_experiment_table.py OUT_DIR (G: the gaittrust program, default build/app/gaittrust)."""
import json
import os
import sys

# One `gaittrust ate --common-with` call and one cell format for both experiment tables.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from experiment_common_frames import ate, cell as num  # noqa: E402

SIDES = (("unfiltered", "filtered"), ("filtered", "unfiltered"))


def common_ate(run_dir, side, other, suffix):
    """(pairs, rmse_m) on the frames both sides tracked, or None (a side with too few poses)."""
    return ate(os.path.join(run_dir, side + suffix + ".tum"),
               os.path.join(run_dir, "groundtruth.tum"),
               os.path.join(run_dir, other + suffix + ".tum"))


def side_numbers(run_dir, report, side, other):
    s = report[side]
    o = s.get("optimized") or {}
    odo = common_ate(run_dir, side, other, "")
    opt = common_ate(run_dir, side, other, "_optimized")
    return {
        "tracked": s["vertices"],
        "ate": ((s["ate"] or {}).get("rmse_m"), (o.get("ate") or {}).get("rmse_m")),
        "common": odo[0] if odo else 0,
        "ate_common": (odo and odo[1], opt and opt[1]),
        "map": (s.get("map_rms_m"), o.get("map_rms_m")),
    }


def main(out):
    times = {}
    if os.path.isfile(os.path.join(out, "times.txt")):
        times = dict(l.split()[:2] for l in open(os.path.join(out, "times.txt")))
    print("| run | m/s | frames (trusted) | side | tracked (coverage) | ATE own frames m "
          "| common frames | ATE common frames m | map rms m | time s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    means = {}
    for name in sorted(d for d in os.listdir(out)
                       if os.path.isfile(os.path.join(out, d, "report.json"))):
        d = os.path.join(out, name)
        r = json.load(open(os.path.join(d, "report.json")))
        loco = json.load(open(os.path.join(d, "locomotion.json")))
        speed = loco["distance_m_per_cycle"] * loco["cycles_per_s"]
        for side, other in SIDES:
            n = side_numbers(d, r, side, other)
            print("| %s | %.4f | %d (%d) | %s | %d (%.0f %%) | %s -> %s | %d | %s -> %s "
                  "| %s -> %s | %s |" % (
                      name, speed, r["frames"], r["trusted_frames"], side, n["tracked"],
                      100.0 * n["tracked"] / r["frames"], num(n["ate"][0]), num(n["ate"][1]),
                      n["common"], num(n["ate_common"][0]), num(n["ate_common"][1]),
                      num(n["map"][0]), num(n["map"][1]),
                      "%.0f" % float(times[name]) if name in times else "-"))
            key = (name.rsplit("_s", 1)[0], side)
            means.setdefault(key, []).append((n["ate"][1], n["map"][1], n["tracked"], speed))
    print()
    print("| gait | side | runs | m/s | tracked | optimised ATE own frames m | optimised map rms m |")
    print("| --- | --- | --- | --- | --- | --- | --- |")

    def mean(xs):
        xs = [x for x in xs if x is not None]
        return sum(xs) / len(xs) if xs else None
    for (gait, side), rows in sorted(means.items()):
        print("| %s | %s | %d | %.4f | %.1f | %s | %s |" % (
            gait, side, len(rows), mean([x[3] for x in rows]), mean([x[2] for x in rows]),
            num(mean([x[0] for x in rows])), num(mean([x[1] for x in rows]))))


if __name__ == "__main__":
    main(sys.argv[1])
