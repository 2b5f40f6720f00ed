#!/usr/bin/env bash
# Runs the Studio benchmarks: edit to slice (bench/results/studio.json) and
# far slider jumps (bench/results/studio_jump.json).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${OPENFAB_BUILD_DIR:-$root/build}"
"$build/bench/studio/openfab_bench_studio" "$root/bench/results/studio.json"
cat "$root/bench/results/studio.json"
"$build/bench/studio/openfab_bench_studio_jump" "$root/bench/results/studio_jump.json"
cat "$root/bench/results/studio_jump.json"
