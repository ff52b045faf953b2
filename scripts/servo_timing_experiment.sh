#!/usr/bin/env bash
# Timing a servo can follow, on physics (docs/experiment.md, "Designed timing on physics"): the
# gait run by `gaittrust locomote` at the same average rate R with
#   uniform - the uniform timing (locomote --cycles-per-s R)
#   step    - the head-speed designer's table alone (timing --max-joint-speed 0), its rate steps
#   servo   - the servo-feasible table (timing --max-joint-speed W --max-phase-accel A)
# for slither and sidewind at camera pitch 0 (the presets), the simulated servos limited to the same
# W (locomote --max-joint-speed W), on a plane (seed 0: deterministic) and on bumps of BUMPS m with
# seeds 1 to 3 (the seed places the bumps). The head limit is the earlier experiment's 4 px blur at
# the 320x240 focal length. Rates: each gait's below its highest servo-feasible average rate at
# W = 3 rad/s, A = 2 cycles/s^2 (slither 0.417, sidewind 0.322 cycles/s). A run whose report.json
# exists is not run again. Settings by environment: W, A, BUMPS, CYCLES, SEEDS, EXTRA (more
# locomote options, e.g. EXTRA="--servo-kp 5" for the real robot's stated gain).
# Usage: bash scripts/servo_timing_experiment.sh OUT_DIR   (then OUT_DIR/table.md, OUT_DIR/runs.csv)
set -euo pipefail
out=${1:?usage: servo_timing_experiment.sh OUT_DIR}
G=${G:-build/app/gaittrust}
W=${W:-3}
A=${A:-2}
BUMPS=${BUMPS:-0.005}
CYCLES=${CYCLES:-4}
SEEDS=${SEEDS:-"1 2 3"}
EXTRA=${EXTRA:-}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/timing" "$out/runs"
rate() { case $1 in slither) echo 0.4 ;; sidewind) echo 0.25 ;; esac; }
threshold() { case $1 in slither) echo 10 ;; sidewind) echo 20 ;; esac; }
for gait in slither sidewind; do
  r=$(rate "$gait")
  head=(--preset "$gait" --threshold-deg "$(threshold "$gait")" --blur-px 4 --focal-px 304.64
        --average-cycles-per-s "$r")
  "$G" timing "${head[@]}" --max-joint-speed 0 --out "$out/timing/${gait}_step.json" \
    2> "$out/timing/${gait}_step.txt"
  "$G" timing "${head[@]}" --max-joint-speed "$W" --max-phase-accel "$A" \
    --out "$out/timing/${gait}_servo.json" 2> "$out/timing/${gait}_servo.txt"
  for seed in 0 $SEEDS; do
    ground=(--ground "bumps:$BUMPS" --seed "$seed")
    [ "$seed" = 0 ] && ground=(--ground plane)
    for variant in uniform step servo; do
      dir="$out/runs/${gait}_${variant}_s$seed"
      [ -f "$dir/report.json" ] && continue
      drive=(--cycles-per-s "$r")
      [ "$variant" != uniform ] && drive=(--timing "$out/timing/${gait}_${variant}.json")
      "$G" locomote --preset "$gait" "${drive[@]}" --cycles "$CYCLES" --max-joint-speed "$W" \
        "${ground[@]}" $EXTRA --out "$dir" 2> "$dir.log"
    done
  done
done
/usr/bin/python3 "$here/servo_timing_experiment_table.py" "$out" "$W" "$A" "$EXTRA"
