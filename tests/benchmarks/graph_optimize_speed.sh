#!/usr/bin/env bash
# Whole-process time of `gaittrust graph optimize` on the shipped sphere2500 (3D) and intel (2D)
# graphs, from their files' vertices to convergence, reading and writing included: the median of
# RUNS runs (default 5) of wall, user and system time, with the report of the last run. Run from
# the repository root after a Release build (B=build by default). The in-process split (linear
# solver, residuals, Jacobians, reading and writing) is in
# `$B/tests/benchmarks/gaittrust_benchmarks --benchmark_filter='OptimizeGraph|ReadWriteG2o'`.
set -euo pipefail
B=${B:-build}
RUNS=${RUNS:-5}
G=$B/app/gaittrust
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
median() { sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
for graph in sphere2500 intel; do
  : >"$tmp/times"
  for _ in $(seq "$RUNS"); do
    /usr/bin/time -f "%e %U %S" -o "$tmp/t" "$G" graph optimize "tests/data/$graph.g2o" \
      --out "$tmp/out.g2o" --report "$tmp/report.json"
    cat "$tmp/t" >>"$tmp/times"
  done
  echo "$graph: wall $(cut -d' ' -f1 "$tmp/times" | median) s, user $(cut -d' ' -f2 "$tmp/times" | median) s, system $(cut -d' ' -f3 "$tmp/times" | median) s (median of $RUNS)"
  cat "$tmp/report.json"
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
