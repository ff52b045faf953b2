#!/usr/bin/env bash
# README command 1: install what is missing, build, and run the workbench on the default gait
# (sidewind). With no display it renders the default report to PNG instead and says where.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/app/gaittrust-gui "$@"
fi
out=$PWD/build/default-report.png
build/app/gaittrust summary
build/app/gaittrust render --gait assets/gaits/sidewind.gait.json --phase 0.345 --out "$out"
echo
echo "No display found: the workbench's default report (3D view and deviation plot) is in $out"
echo "With a display, the same command opens the workbench window."
