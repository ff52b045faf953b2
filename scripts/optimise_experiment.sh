#!/usr/bin/env bash
# Issue 24's physics check of the optimiser (docs/optimise.md, "The chosen gait on the physical
# camera experiment"): `simulate --motion physics` on the slither and sidewind presets and on the
# optimiser's chosen gaits (scripts/optexp/*_chosen.gait.json), seeds 1 to 3, each pair at the same
# average speed: the preset at 0.25 cycle/s (docs/experiment.md's rate), the chosen gait at 0.25 x
# d_preset / d_chosen (locomote's distances per cycle of the front, at 1 cycle/s). Both gaits at
# the optimiser's threshold, 15 deg. Runs go two at a time, a preset and its chosen gait together,
# seed by seed, so a run stopped early still holds whole pairs. Needs an X display (or xvfb-run).
# Usage: bash scripts/optimise_experiment.sh OUT_DIR. DURATION (default 8 s: two cycles of the
# preset), JOBS (default 2), G (the gaittrust program with --motion physics, default
# build/app/gaittrust). TABLE_ONLY=1: no runs, only the tables of the folders OUT_DIR holds.
# MATCH_SPEED=1: the chosen gait's rate is the one at which its MuJoCo body averages the preset's
# speed over the run's duration (scripts/optimise_experiment_rate.py), not the 1 cycle/s ratio.
set -euo pipefail
out=${1:?usage: optimise_experiment.sh OUT_DIR}
G=${G:-build/app/gaittrust}
duration=${DURATION:-8}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(dirname "$here")
# name gait-file cycles-per-s, one a line; the rates from the front's distances per cycle
rate_slither=$(echo "0.25 * 0.05481829364178453 / 0.05563240895357783" | bc -l)
rate_sidewind=$(echo "0.25 * 0.8103929795144174 / 0.8134709655526842" | bc -l)
if [ -n "${MATCH_SPEED:-}" ] && [ -z "${TABLE_ONLY:-}" ]; then
  rate_slither=$(G="$G" python3 "$here/optimise_experiment_rate.py" \
    "$repo/assets/gaits/slither.gait.json" "$here/optexp/slither_chosen.gait.json" "$duration")
  rate_sidewind=$(G="$G" python3 "$here/optimise_experiment_rate.py" \
    "$repo/assets/gaits/sidewind.gait.json" "$here/optexp/sidewind_chosen.gait.json" "$duration")
fi
jobs_list() {
  for seed in 1 2 3; do
    echo "slither_preset_s$seed $repo/assets/gaits/slither.gait.json 0.25 $seed"
    echo "slither_chosen_s$seed $here/optexp/slither_chosen.gait.json $rate_slither $seed"
    echo "sidewind_preset_s$seed $repo/assets/gaits/sidewind.gait.json 0.25 $seed"
    echo "sidewind_chosen_s$seed $here/optexp/sidewind_chosen.gait.json $rate_sidewind $seed"
  done
}
one_run() {  # name gait rate seed
  local start
  start=$(date +%s.%N)
  "$G" simulate --gait "$2" --threshold-deg 15 --cycles-per-s "$3" --seed "$4" --motion physics \
    --duration "$duration" --out "$out/$1" > "$out/$1.log" 2>&1
  echo "$1 $(echo "$(date +%s.%N) - $start" | bc) s" >> "$out/times.txt"
}
export -f one_run
export G out duration
mkdir -p "$out"
if [ -z "${TABLE_ONLY:-}" ]; then
  : > "$out/times.txt"
  jobs_list | xargs -P "${JOBS:-2}" -L 1 bash -c 'one_run "$@"' _
fi
G="$G" python3 "$here/optimise_experiment_table.py" "$out"
