#!/usr/bin/env bash
# The simulated Kinect experiment of docs/experiment.md: slither and sidewind at the paper's
# settings (the gait cycled slowly, 0.25 cycle/s; 30 fps; 640x480; 20 s), three seeds each, then
# one factor at a time: gait speed, frame rate, threshold. Needs a build and an X display (or
# xvfb-run) and python3 for the table. Usage: bash scripts/experiment.sh OUT_DIR
# PAPER_ONLY=1: only the paper's settings (both gaits, 3 seeds). TABLE_ONLY=1: no runs, only the
# table of the folders OUT_DIR holds. PHYSICS=1: the paper's settings with --motion physics (the
# camera rides a MuJoCo run of the gait, docs/experiment.md), runs named physics_*, and after the
# table the runs compared on the frames both tracked (scripts/experiment_common_frames.py).
set -euo pipefail
out=${1:?usage: experiment.sh OUT_DIR}
G=${G:-build/app/gaittrust}
run() {  # name gait threshold extra...
  local name=$1 gait=$2 thr=$3
  shift 3
  local start
  start=$(date +%s.%N)
  "$G" simulate --gait "assets/gaits/$gait.gait.json" --threshold-deg "$thr" --out "$out/$name" "$@" \
    2>/dev/null
  echo "$name $(echo "$(date +%s.%N) - $start" | bc) s" >> "$out/times.txt"
}
mkdir -p "$out"
motion=()
prefix=
if [ -n "${PHYSICS:-}" ]; then
  motion=(--motion physics)
  prefix=physics_
fi
if [ -z "${TABLE_ONLY:-}" ]; then
  : > "$out/times.txt"
  for seed in 1 2 3; do
    run "${prefix}slither_s$seed" slither 10 --cycles-per-s 0.25 --seed "$seed" "${motion[@]}"
    run "${prefix}sidewind_s$seed" sidewind 20 --cycles-per-s 0.25 --seed "$seed" "${motion[@]}"
  done
  if [ -z "${PAPER_ONLY:-}" ] && [ -z "${PHYSICS:-}" ]; then
    for c in 0.5 1.0; do
      run "slither_c$c" slither 10 --cycles-per-s "$c"
      run "sidewind_c$c" sidewind 20 --cycles-per-s "$c"
    done
    run slither_fps10 slither 10 --cycles-per-s 0.25 --fps 10
    run sidewind_fps10 sidewind 20 --cycles-per-s 0.25 --fps 10
    run slither_thr5 slither 5 --cycles-per-s 0.25
    run slither_thr20 slither 20 --cycles-per-s 0.25
    run sidewind_thr30 sidewind 30 --cycles-per-s 0.25
  fi
fi
# The table: the odometry's numbers (as before the back end) and, after "->", the optimised
# graph's; edges: odometry + recent keyframes + loop closures; outliers: edges the robust kernel
# left beyond its width.
python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
times = dict(l.split()[:2] for l in open(os.path.join(out, "times.txt")))
print("| run | frames (trusted) | run | used | failures | edges odo+recent+loop | outliers "
      "| ATE rmse m | RPE rmse m | map rms m | time s |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
def f(v, k=None):
    if v is None:
        return "-"
    return "%.4f" % (v[k] if k else v)
for name in sorted(d for d in os.listdir(out)
                   if os.path.isfile(os.path.join(out, d, "report.json"))):
    r = json.load(open(os.path.join(out, name, "report.json")))
    for side in ("unfiltered", "filtered"):
        s = r[side]
        o = s.get("optimized") or {"ate": None, "rpe": None, "map_rms_m": None, "outlier_edges": "-"}
        k = s.get("edges_by_kind") or {"odometry": s["edges"], "recent_keyframe": 0, "loop_closure": 0}
        print("| %s | %d (%d) | %s | %d | %d | %d+%d+%d | %s | %s -> %s | %s -> %s | %s -> %s | %s |" % (
            name, r["frames"], r["trusted_frames"], side, s["frames_used"], s["tracking_failures"],
            k["odometry"], k["recent_keyframe"], k["loop_closure"], o["outlier_edges"],
            f(s["ate"], "rmse_m"), f(o["ate"], "rmse_m"),
            f(s["rpe"], "trans_rmse_m"), f(o["rpe"], "trans_rmse_m"),
            f(s["map_rms_m"]), f(o["map_rms_m"]),
            "%.0f" % float(times[name]) if name in times else "-"))
PY
if [ -n "${PHYSICS:-}" ]; then
  echo
  G="$G" python3 "$(dirname "$0")/experiment_common_frames.py" "$out"
fi
