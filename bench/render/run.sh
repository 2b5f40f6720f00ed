#!/usr/bin/env bash
# Runs the render benchmark at 3, 6 and 12 inches, with and without PNG
# output, one process per run (peak RSS is per process), and merges the
# results into bench/results/render.json.
#   bench/render/run.sh [BUILD_DIR] [SIZES...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
shift || true
sizes=("${@:-3 6 12}")
bin="$build/bench/render/openfab_bench_render"
tmp="$(mktemp -d)"
for size in ${sizes[@]}; do
  "$bin" --height-in "$size" --discard --json "$tmp/classify_$size.json"
  "$bin" --height-in "$size" --json "$tmp/png_$size.json"
done
mkdir -p "$root/bench/results"
"$root/bench/render/merge_runs.py" "$tmp" "$root/bench/results/render.json"
