#!/usr/bin/env bash
# Configures and builds gaittrust (Release) in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
# Ninja when present (install-deps installs it) for a new build folder: it starts a target's
# compiles before the libraries it links are linked, where make waits for them. A folder
# configured before keeps its generator.
generator=()
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
cmake -S . -B build "${generator[@]}" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j"$(nproc)"
