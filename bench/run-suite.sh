#!/usr/bin/env bash
# The whole benchmark suite: renders (voxelization, fablets), the time to
# the first slice at 12 inches, the OpenFL volume phase, dithering and the
# Studio's edit-to-slice latency, each writing JSON into bench/results/,
# then bench/RESULTS.md from them.
#   bench/run-suite.sh [BUILD_DIR] [SIZES...]
# SIZES (inches, default 3 6 12) are the whole renders' sizes; on a slow
# machine "3 6" leaves out the 12-inch runs (the longest takes about 45
# minutes there), and the first slices at 12 inches still run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
shift || true
sizes=("${@:-3 6 12}")
# The same fixed work at the start and at the end: how fast the host ran
# while the suite did (its speed swings by a third within an hour).
speed_check() { "$build/bench/openfl/openfab_bench_openfl" --json "$root/bench/results/host_speed_$1.json" >/dev/null; }
mkdir -p "$root/bench/results"
python3 "$root/bench/make_results.py" --record-host
speed_check start
"$root/bench/render/run.sh" "$build" ${sizes[@]}
"$root/bench/render/run_fablets.sh" "$build" ${sizes[@]}
"$root/bench/render/run_first_slices.sh" "$build" 12
"$build/bench/openfl/openfab_bench_openfl" --json "$root/bench/results/openfl.json"
"$build/bench/stages/openfab_bench_stages" --benchmark_out="$root/bench/results/stages.json" --benchmark_out_format=json
if [[ -x "$build/bench/studio/openfab_bench_studio" ]]; then
  OPENFAB_BUILD_DIR="$build" "$root/bench/studio/run.sh"
fi
speed_check end
python3 "$root/bench/make_results.py"
