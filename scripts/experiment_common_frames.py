#!/usr/bin/env python3
"""The simulated experiment's runs compared on the same frames (docs/experiment.md): for every
simulation folder under OUT_DIR, each run's coverage (frames it tracked, of all frames) next to its
ATE on its own tracked frames, and its ATE on the frames both runs (unfiltered and filtered)
tracked, from `gaittrust ate --common-with` on the written files; odometry -> optimised graph.
Usage: experiment_common_frames.py OUT_DIR (G: the gaittrust program, default build/app/gaittrust)."""
import json
import os
import subprocess
import sys

G = os.environ.get("G", "build/app/gaittrust")


def ate(estimate, groundtruth, common_with):
    """(pairs, rmse) of `gaittrust ate --common-with`, or None when it has too few pairs."""
    if not (os.path.isfile(estimate) and os.path.isfile(common_with)):
        return None
    r = subprocess.run([G, "ate", "--estimate", estimate, "--groundtruth", groundtruth,
                        "--common-with", common_with], capture_output=True, text=True)
    if r.returncode != 0:
        return None
    j = json.loads(r.stdout)
    return j["pairs"], j["rmse_m"]


def cell(v):
    return "-" if v is None else "%.4f" % v


def main(out):
    print("| run | frames (trusted) | run | tracked (coverage) | ATE own frames m | common frames "
          "| ATE common frames m |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name in sorted(d for d in os.listdir(out)
                       if os.path.isfile(os.path.join(out, d, "report.json"))):
        d = os.path.join(out, name)
        r = json.load(open(os.path.join(d, "report.json")))
        gt = os.path.join(d, "groundtruth.tum")
        for side, other in (("unfiltered", "filtered"), ("filtered", "unfiltered")):
            s = r[side]
            o = s.get("optimized") or {}
            own = (s["ate"] or {}).get("rmse_m"), (o.get("ate") or {}).get("rmse_m")
            odo = ate(os.path.join(d, side + ".tum"), gt, os.path.join(d, other + ".tum"))
            opt = ate(os.path.join(d, side + "_optimized.tum"), gt,
                      os.path.join(d, other + "_optimized.tum"))
            print("| %s | %d (%d) | %s | %d (%.0f %%) | %s -> %s | %s | %s -> %s |" % (
                name, r["frames"], r["trusted_frames"], side, s["vertices"],
                100.0 * s["vertices"] / r["frames"], cell(own[0]), cell(own[1]),
                odo[0] if odo else 0, cell(odo and odo[1]), cell(opt and opt[1])))


if __name__ == "__main__":
    main(sys.argv[1])
