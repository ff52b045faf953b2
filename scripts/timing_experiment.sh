#!/usr/bin/env bash
# The designed gait timing at the same locomotion speed (docs/experiment.md, "Designed timing"):
# with --motion stride (the robot moves a stride per cycle of phase progress, so slowing the
# phase slows it), at the same average rate A cycles/s and so the same metres per second, compare
#   (a) the uniform gait, every frame         (the uniform run's unfiltered odometry)
#   (b) the uniform gait, trusted frames       (the uniform run's filtered odometry)
#   (c) the designed timing, trusted frames    (gaittrust timing --blur-px B --average-cycles-per-s A,
#                                               run with simulate --timing; its filtered odometry)
# for slither (threshold 10 deg) and sidewind (20 deg), A = 0.5 and 1, the camera pitched 30 deg
# (the paper's mount) and 0 deg, 3 seeds. A designed timing that cannot reach A (the trusted
# phases alone take longer than 1/A s at the blur limit) is reported as such, with no run.
# Needs a build, an X display (or xvfb-run) and python3. Settings by environment: BLUR (px,
# default 2), SEEDS, RATES, PITCHES, GAITS, and EXTRA (more simulate options, e.g.
# "--size 320x240 --duration 10" for a quick version). Usage:
#   bash scripts/timing_experiment.sh OUT_DIR      (then OUT_DIR/table.md, OUT_DIR/runs.csv)
set -euo pipefail
out=${1:?usage: timing_experiment.sh OUT_DIR}
G=${G:-build/app/gaittrust}
BLUR=${BLUR:-2}
SEEDS=${SEEDS:-"1 2 3"}
RATES=${RATES:-"0.5 1"}
PITCHES=${PITCHES:-"30 0"}
GAITS=${GAITS:-"slither sidewind"}
EXTRA=${EXTRA:-}
threshold() { case $1 in slither) echo 10 ;; sidewind) echo 20 ;; *) echo 15 ;; esac; }
mkdir -p "$out/gaits" "$out/timing" "$out/runs"
: > "$out/times.txt"
sim() {  # name args...
  local name=$1 start
  shift
  start=$(date +%s.%N)
  # shellcheck disable=SC2086
  "$G" simulate --motion stride --out "$out/runs/$name" "$@" $EXTRA 2>/dev/null
  echo "$name $(echo "$(date +%s.%N) - $start" | bc)" >> "$out/times.txt"
}
for gait in $GAITS; do
  for pitch in $PITCHES; do
    # The preset with the camera pitched: same name, so simulate picks the same direction.
    g="$out/gaits/${gait}_p$pitch.gait.json"
    "$G" preset "$gait" | python3 -c '
import json, sys
d = json.load(sys.stdin)
d["robot"]["camera_mount"]["pitch_deg"] = float(sys.argv[1])
print(json.dumps(d, indent=2))' "$pitch" > "$g"
    thr=$(threshold "$gait")
    for rate in $RATES; do
      key="${gait}_p${pitch}_a$rate"
      timing="$out/timing/$key.json"
      if ! "$G" timing --gait "$g" --threshold-deg "$thr" --blur-px "$BLUR" \
          --average-cycles-per-s "$rate" --out "$timing" 2> "$out/timing/$key.txt"; then
        rm -f "$timing"
      fi
      for seed in $SEEDS; do
        sim "${key}_uniform_s$seed" --gait "$g" --threshold-deg "$thr" --cycles-per-s "$rate" \
          --seed "$seed"
        if [ -f "$timing" ]; then
          sim "${key}_designed_s$seed" --gait "$g" --threshold-deg "$thr" --timing "$timing" \
            --seed "$seed"
        fi
      done
    done
  done
done
python3 - "$out" > "$out/table.md" <<'PY'
import json, os, statistics, sys
out = sys.argv[1]
runs = os.path.join(out, "runs")
rows = []  # one per (gait, pitch, rate, variant, seed)
for name in sorted(os.listdir(runs)):
    r = json.load(open(os.path.join(runs, name, "report.json")))
    key, kind, seed = name.rsplit("_", 2)
    gait, pitch, rate = key.split("_")
    sides = [("a", "unfiltered"), ("b", "filtered")] if kind == "uniform" else [("c", "filtered")]
    cycle_s = r.get("timing_cycle_time_s") or 1.0 / float(rate[1:])
    speed = r["stride_m"] / cycle_s
    for variant, side in sides:
        s = r[side]
        rows.append(dict(gait=gait, pitch=int(pitch[1:]), rate=float(rate[1:]), variant=variant,
                         seed=int(seed[1:]), speed_m_s=speed, frames=r["frames"],
                         trusted=r["trusted_frames"], used=s["frames_used"],
                         failures=s["tracking_failures"], reasons=s["failure_reasons"],
                         ate=None if s["ate"] is None else s["ate"]["rmse_m"],
                         rpe=None if s["rpe"] is None else s["rpe"]["trans_rmse_m"],
                         map=s["map_rms_m"]))
with open(os.path.join(out, "runs.csv"), "w") as f:
    cols = ["gait", "pitch", "rate", "variant", "seed", "speed_m_s", "frames", "trusted", "used",
            "failures", "ate", "rpe", "map"]
    f.write(",".join(cols) + ",failure_reasons\n")
    for r in rows:
        f.write(",".join("" if r[c] is None else str(r[c]) for c in cols) + "," +
                ";".join("%s=%d" % kv for kv in sorted(r["reasons"].items())) + "\n")
def mean(v):
    v = [x for x in v if x is not None]
    return "-" if not v else "%.4f" % statistics.mean(v) + ("" if len(v) == 1 else " ±%.4f" % statistics.stdev(v))
print("| gait | pitch deg | cycles/s | m/s | variant | frames (trusted) | used | failures (reasons) | ATE rmse m | RPE rmse m | map rms m | seeds |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
groups = {}
for r in rows:
    groups.setdefault((r["gait"], -r["pitch"], r["rate"], r["variant"]), []).append(r)
for (gait, npitch, rate, variant), g in sorted(groups.items()):
    reasons = {}
    for r in g:
        for k, v in r["reasons"].items():
            reasons[k] = reasons.get(k, 0) + v
    print("| %s | %d | %g | %.3f | %s | %.0f (%.0f) | %.0f | %.1f (%s) | %s | %s | %s | %d |" % (
        gait, -npitch, rate, g[0]["speed_m_s"], variant,
        statistics.mean(r["frames"] for r in g), statistics.mean(r["trusted"] for r in g),
        statistics.mean(r["used"] for r in g), statistics.mean(r["failures"] for r in g),
        ", ".join("%s %d" % kv for kv in sorted(reasons.items())) or "none",
        mean([r["ate"] for r in g]), mean([r["rpe"] for r in g]), mean([r["map"] for r in g]),
        len(g)))
PY
cat "$out/table.md"
