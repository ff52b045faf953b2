#!/usr/bin/env bash
# Replay speed measurements, whole process, on synthetic data of the named sizes (written by
# gaittrust_make_bench_data): `ate` with a 21k-pose ground truth and a 3k-pose estimate, loading
# a cubicle-sized g2o graph (`graph info`), gating it (`replay`), and the replay panel's frame time
# with 20k poses under Xvfb. Needs hyperfine and xvfb (Debian packages); run from the repository
# root after a Release build. The in-process numbers (association 300k x 100k, parse, gate) are in
# `build/tests/benchmarks/gaittrust_benchmarks --benchmark_filter='Associate|Ate_21k|G2o|Gate|Replay'`.
set -euo pipefail
B=${B:-build}
G=$B/app/gaittrust GUI=$B/app/gaittrust-gui
tmp=$(mktemp -d)
"$B/tests/benchmarks/gaittrust_make_bench_data" "$tmp"
"$G" preset sidewind --out "$tmp/sw.gait.json"
"$G" trust --gait "$tmp/sw.gait.json" --threshold-deg 15 --out "$tmp/sw.trust.json"
hyperfine -N -w 3 -r 20 \
  "$G ate --estimate $tmp/est_3k.tum --groundtruth $tmp/gt_21k.tum" \
  "$G graph info $tmp/cubicle_like.g2o" \
  "$G replay --trajectory $tmp/cubicle_like.g2o --stamps $tmp/cubicle_like.stamps --gait $tmp/sw.gait.json --t0 0 --trust $tmp/sw.trust.json --filtered-out $tmp/f.g2o --report $tmp/r.json --no-optimize"
"$G" ate --estimate "$tmp/est_3k.tum" --groundtruth "$tmp/gt_21k.tum"
cat "$tmp/r.json"
# The replay panel with 20k poses (overlay of unfiltered and filtered, ground truth, axes), the
# default 1280x800 window, 300 frames; median and p95 of the whole frame (with glFinish).
for layout in overlay side-by-side; do
  xvfb-run -a -s "-screen 0 1280x800x24" "$GUI" "$tmp/sw.gait.json" --set rule.threshold_deg=15 \
    --replay "$tmp/traj_20k.tum" --replay-phase-log "$tmp/phase_20k.csv" \
    --replay-groundtruth "$tmp/gt_20k.tum" --replay-layout $layout --replay-view 3d \
    --frames 300 --frame-stats "$tmp/frames.json"
  echo "replay panel, 20k poses, $layout: $(cat "$tmp/frames.json")"
done
rm -rf "$tmp"
