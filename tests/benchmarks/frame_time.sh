#!/usr/bin/env bash
# The workbench's frame time under Xvfb + Mesa llvmpipe (docs/performance.md), measured, not
# tested: `--drag lateral.amplitude_rad=0.4:0.8` moves the gait slider every frame (curve, trust
# table and poses recomputed), in the workbench's default layout ("workbench") and with the
# replay panel open on 20k poses (+ 20k ground truth, overlaid, 3D view; data written by
# make_replay_20k.py), where each frame also re-gates the 20k poses ("replay"); "replay-timeline"
# moves the replay panel's timeline slider instead. Then the idle workbench's CPU use over 10 s
# (it should sleep). Each run prints the load average first: the machine is shared, so repeat
# and compare runs made back to back (process_cpu_median_ms varies least with the load).
# Usage, from the repository root after a Release build:
#   bash tests/benchmarks/frame_time.sh [RUNS]
# Environment: B=build, GUI=$B/app/gaittrust-gui, SIZE=1280x800, FRAMES=200,
# CASES="workbench replay replay-timeline".
set -euo pipefail
B=${B:-build} SIZE=${SIZE:-1280x800} RUNS=${1:-3} FRAMES=${FRAMES:-200}
GUI=${GUI:-$B/app/gaittrust-gui} CASES=${CASES:-workbench replay replay-timeline}
src=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export HOME=$tmp/home  # never the user's session or layout
python3 "$src/tests/benchmarks/make_replay_20k.py" "$tmp"
gait=$src/assets/gaits/sidewind.gait.json
xvfb() { xvfb-run -a -s "-screen 0 ${SIZE}x24" "$@"; }
load() { cut -d' ' -f1-3 /proc/loadavg; }
replay=(--set rule.threshold_deg=15 --replay "$tmp/traj_20k.tum" --replay-phase-log "$tmp/phase_20k.csv"
        --replay-groundtruth "$tmp/gt_20k.tum" --replay-view 3d)
for run in $(seq "$RUNS"); do
  for what in $CASES; do
    extra=() drag=lateral.amplitude_rad=0.4:0.8
    [ "$what" != workbench ] && extra=("${replay[@]}")
    [ "$what" = replay-timeline ] && drag=replay.timeline=0.2:1
    l=$(load)
    xvfb "$GUI" "$gait" "${extra[@]}" --size "$SIZE" --drag "$drag" \
      --frames "$FRAMES" --frame-stats "$tmp/stats.json"
    echo "run $run, $what, load average $l: $(cat "$tmp/stats.json")"
  done
done
# Idle: an interactive window (no script), left alone; CPU time of the process over 10 s from
# /proc/PID/stat (utime + stime, in clock ticks).
tick=$(getconf CLK_TCK)
xvfb bash -c '
  "$1" "$2" --no-session --size "$3" & pid=$!
  sleep 5
  a=$(awk "{print \$14 + \$15}" /proc/$pid/stat)
  sleep 10
  b=$(awk "{print \$14 + \$15}" /proc/$pid/stat)
  kill $pid; wait $pid 2>/dev/null || true
  echo "idle, load average $(cut -d" " -f1-3 /proc/loadavg): $(( (b - a) * 1000 / $4 )) ms of CPU in 10 s"
' _ "$GUI" "$gait" "$SIZE" "$tick"
