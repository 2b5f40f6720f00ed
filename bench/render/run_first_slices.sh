#!/usr/bin/env bash
# Time to the first slice of the Table 7.1 workloads at one size (default
# 12 inches, where the target is 1 s), three runs each, rendering slice 1
# alone: placement and the first slab are what a whole run does before
# its first slice, and a whole 12-inch run takes up to three quarters of
# an hour on a slow machine. Each workload runs three times compiling its
# fablets in memory, then three times from a fablet cache that a first run
# filled (how a repeated `openfab render` starts). Writes
# bench/results/first_slice.json, and the host-speed check just before and
# after the runs (host_speed_first_slice_{start,end}.json), since the
# first slices may be re-run apart from the rest of the suite.
#   bench/render/run_first_slices.sh [BUILD_DIR] [SIZE]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
size="${2:-12}"
bin="$build/bench/render/openfab_bench_render"
source "$root/bench/render/workloads.sh"
tmp="$(mktemp -d)"
cache="$(mktemp -d)" prime="$(mktemp)"
runs() {  # runs TAG [ARGS...]: three first slices of every workload
  local tag="$1"; shift
  for run in 1 2 3; do
    "$bin" --height-in "$size" --slices 1:1 "${spikes_args[@]}" "$@" --json "$tmp/spikes_png_${size}_${tag}_$run.json"
    for world in "${world_samples[@]}"; do
      "$bin" --height-in "$size" --slices 1:1 --world "$root/samples/$world.fab" "$@" \
        --json "$tmp/world_${world}_${size}_${tag}_$run.json"
    done
  done
}
speed_check() { "$build/bench/openfl/openfab_bench_openfl" --json "$root/bench/results/host_speed_first_slice_$1.json" >/dev/null; }
mkdir -p "$root/bench/results"
speed_check start
runs compiled
# Fill the cache, then time the runs that find their fablets in it.
"$bin" --height-in 1 --slices 1:1 "${spikes_args[@]}" --fablet-cache "$cache" --json "$prime"
for world in "${world_samples[@]}"; do
  "$bin" --height-in 1 --slices 1:1 --world "$root/samples/$world.fab" --fablet-cache "$cache" --json "$prime"
done
runs cached --fablet-cache "$cache"
rm -rf "$cache" "$prime"
speed_check end
"$root/bench/render/merge_runs.py" "$tmp" "$root/bench/results/first_slice.json"
