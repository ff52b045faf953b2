#!/usr/bin/env bash
# The sweep's speed against numpy, whole process: `gaittrust sweep` over 2000 gaits x 1000 samples
# against the vectorised numpy implementation (numpy_reference_curve.py), per gait.
# Needs hyperfine and python3-numpy (Debian packages); run from the repository root after a build.
set -euo pipefail
G=${G:-build/app/gaittrust}
tmp=$(mktemp -d)
"$G" preset sidewind --out "$tmp/sw.gait.json"
cmd="$G sweep --gait $tmp/sw.gait.json --vary lateral.amplitude_rad=0.2:1.0:40 --vary dorsal.spatial_freq_cycles=0.02:0.1:50 --threshold-deg 15 --out $tmp/sweep.csv"
hyperfine -N -w 3 -r 30 --export-json "$tmp/h.json" "$cmd" "$cmd --threads 1" >/dev/null
numpy=$(/usr/bin/python3 tests/benchmarks/numpy_reference_curve.py --gaits 100)
echo "$numpy"
best_ms=$(echo "$numpy" | sed -n 's/.*best \([0-9.]*\) ms.*/\1/p')
/usr/bin/python3 - "$tmp/h.json" "$best_ms" <<'PY'
import json, sys
runs = json.load(open(sys.argv[1]))["results"]
numpy_ms = float(sys.argv[2])
for r, label in zip(runs, ["all cores", "1 thread"]):
    per_gait_us = r["median"] / 2000 * 1e6
    print("sweep 2000 gaits (%s): median %.1f ms whole process, %.1f us per gait, %.0fx faster than numpy's best %.2f ms"
          % (label, r["median"] * 1e3, per_gait_us, numpy_ms * 1e3 / per_gait_us, numpy_ms))
PY
rm -rf "$tmp"
