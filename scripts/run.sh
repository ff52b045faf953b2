#!/usr/bin/env bash
# README command 1: install what is missing, build, and run gaittrust on the default gait.
# Until the workbench GUI lands this prints the default gait's deviation summary, a text plot of
# its deviation curve and its trust table.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec build/app/gaittrust summary "$@"
