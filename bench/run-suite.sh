#!/usr/bin/env bash
# The whole benchmark suite: renders (voxelization, fablets), the OpenFL
# volume phase, dithering and the Studio's edit-to-slice latency, each
# writing JSON into bench/results/, then bench/RESULTS.md from them.
#   bench/run-suite.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
"$root/bench/render/run.sh" "$build" 3 6 12
"$root/bench/render/run_fablets.sh" "$build" 3 6 12
"$build/bench/openfl/openfab_bench_openfl" --json "$root/bench/results/openfl.json"
"$build/bench/stages/openfab_bench_stages" --benchmark_out="$root/bench/results/stages.json" --benchmark_out_format=json
if [[ -x "$build/bench/studio/openfab_bench_studio" ]]; then
  OPENFAB_BUILD_DIR="$build" "$root/bench/studio/run.sh"
fi
python3 "$root/bench/make_results.py"
