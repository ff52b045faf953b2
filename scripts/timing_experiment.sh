#!/usr/bin/env bash
# The designed gait timing at the same locomotion speed (docs/experiment.md, "Designed timing"):
# with --motion stride (the robot moves --stride-m per cycle of phase progress, so slowing the
# phase slows it), at the same average rate A cycles/s and the same stride, so the same metres
# per second, compare
#   (a) the uniform gait, every frame         (the uniform run's `unfiltered` side)
#   (b) the uniform gait, trusted frames       (the uniform run's `filtered` side)
#   (c) the designed timing, trusted frames    (gaittrust timing --blur-px B --average-cycles-per-s A,
#                                               run with simulate --timing; its `filtered` side)
# for slither and sidewind, A = 0.5 and 1, the camera pitched 30 deg (the paper's mount) and
# 0 deg, 3 seeds. Thresholds: slither 10 deg, sidewind 20 deg at pitch 0 (as in the experiment
# above); at pitch 30 the deviation includes the pitch (slither 23.3..40.7 deg), so the threshold
# is the one that trusts the same share of the phase: slither 26 deg (25.6 % against 26.4 %),
# sidewind 33 deg (9.1 % against 9.2 %). A designed timing that cannot reach A (the trusted
# phases alone take longer than 1/A s at the blur limit) is reported as such, with no run.
# The designer's focal length is the simulated camera's at SIZE (43 deg vertical field of view),
# so BLUR is in the pixels of the simulated image.
# Seeds are the outer loop (every configuration with seed 1 first), so a cut run has whole seeds;
# a run whose report.json exists is not run again (the script can be restarted).
# Needs a build, an X display (run it under xvfb-run -a) and python3. Settings by environment:
# SIZE (default 320x240), DURATION (s, default 8), BLUR (px, default 4), STRIDE (m, default 0.05),
# SEEDS, RATES, PITCHES, GAITS, EXTRA (more simulate options). Usage:
#   xvfb-run -a bash scripts/timing_experiment.sh OUT_DIR   (then OUT_DIR/table.md, OUT_DIR/runs.csv)
#   TABLE_ONLY=1 bash scripts/timing_experiment.sh OUT_DIR  (only the table, from the runs there)
set -euo pipefail
out=${1:?usage: timing_experiment.sh OUT_DIR}
G=${G:-build/app/gaittrust}
SIZE=${SIZE:-320x240}
DURATION=${DURATION:-8}
BLUR=${BLUR:-4}
STRIDE=${STRIDE:-0.05}
SEEDS=${SEEDS:-"1 2 3"}
RATES=${RATES:-"0.5 1"}
PITCHES=${PITCHES:-"30 0"}
GAITS=${GAITS:-"slither sidewind"}
EXTRA=${EXTRA:-}
threshold() {  # gait pitch
  case $1:$2 in
    slither:0) echo 10 ;; slither:30) echo 26 ;; sidewind:0) echo 20 ;; sidewind:30) echo 33 ;;
    *) echo "no threshold for $1 at pitch $2" >&2; exit 2 ;;
  esac
}
# fy = (height / 2) / tan(fov / 2), as render::CameraIntrinsics::from_fov (square pixels).
focal=$(python3 -c 'import math, sys; print(0.5 * int(sys.argv[1].split("x")[1]) / math.tan(math.radians(21.5)))' "$SIZE")
mkdir -p "$out/gaits" "$out/timing" "$out/runs"
echo "size $SIZE duration $DURATION s blur $BLUR px focal $focal px stride $STRIDE m" > "$out/settings.txt"
sim() {  # name args...
  local name=$1
  shift
  [ -f "$out/runs/$name/report.json" ] && return 0
  # wall, user and system seconds of the whole run (gaittrust and gaittrust-simulate)
  # shellcheck disable=SC2086
  /usr/bin/time -f "$name %e %U %S" -a -o "$out/times.txt" \
    "$G" simulate --motion stride --stride-m "$STRIDE" --size "$SIZE" --duration "$DURATION" \
    --out "$out/runs/$name" "$@" $EXTRA 2> /dev/null
}
if [ -z "${TABLE_ONLY:-}" ]; then
  for gait in $GAITS; do
    for pitch in $PITCHES; do
      # The preset with the camera pitched: same name, so simulate picks the same direction.
      g="$out/gaits/${gait}_p$pitch.gait.json"
      "$G" preset "$gait" | python3 -c '
import json, sys
d = json.load(sys.stdin)
d["robot"]["camera_mount"]["pitch_deg"] = float(sys.argv[1])
print(json.dumps(d, indent=2))' "$pitch" > "$g"
      for rate in $RATES; do
        key="${gait}_p${pitch}_a$rate"
        timing="$out/timing/$key.json"
        if ! "$G" timing --gait "$g" --threshold-deg "$(threshold "$gait" "$pitch")" \
            --blur-px "$BLUR" --focal-px "$focal" --average-cycles-per-s "$rate" \
            --out "$timing" 2> "$out/timing/$key.txt"; then
          rm -f "$timing"
        fi
      done
    done
  done
  for seed in $SEEDS; do
    for gait in $GAITS; do
      for pitch in $PITCHES; do
        g="$out/gaits/${gait}_p$pitch.gait.json"
        thr=$(threshold "$gait" "$pitch")
        for rate in $RATES; do
          key="${gait}_p${pitch}_a$rate"
          timing="$out/timing/$key.json"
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
fi
python3 "$(dirname "$0")/timing_experiment_table.py" "$out" > "$out/table.md"
cat "$out/table.md"
