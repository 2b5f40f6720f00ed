#!/usr/bin/env bash
# Fablet render benchmarks on the armadillo at 300 DPI, one process per run:
#  - DistanceShell (1 mm skin graded into a core over 2 mm by distance()) at
#    3 and 6 inches, end to end: Floyd-Steinberg and PNG output (issue:
#    geometry stages, whose benchmark sizes these are);
#  - Marble (3-octave Perlin turbulence), volume phase without output
#    (issue: OpenFL);
#  - Spikes (displaced micro-spikes, a zebra layer by distance()) on the
#    armadillo, and the insect-in-amber and marble-table samples scaled to
#    each size along their longest side, end to end (issue: gallery and
#    benchmark suite, the thesis's Table 7.1 workloads), at SIZES (default
#    3, 6 and 12 inches).
# Merges the results into bench/results/fablet.json.
#   bench/render/run_fablets.sh [BUILD_DIR] [SIZES...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
shift || true
sizes=("${@:-3 6 12}")
bin="$build/bench/render/openfab_bench_render"
source "$root/bench/render/workloads.sh"
shell='{"skin": "a", "core": "b", "shell": 1.0, "grading": 2.0}'
marble='{"light": "a", "dark": "b", "scale": 0.35, "distortion": 5.0}'
tmp="$(mktemp -d)"
for size in 3 6; do
  "$bin" --height-in "$size" --fablet "$fablets/DistanceShell.ofl" --uniforms "$shell" --dither floyd-steinberg \
    --json "$tmp/shell_png_$size.json"
done
"$bin" --height-in 3 --fablet "$fablets/Marble.ofl" --uniforms "$marble" --discard --json "$tmp/marble_discard_3.json"
for size in ${sizes[@]}; do
  "$bin" --height-in "$size" "${spikes_args[@]}" --json "$tmp/spikes_png_$size.json"
  for world in "${world_samples[@]}"; do
    "$bin" --height-in "$size" --world "$root/samples/$world.fab" --json "$tmp/world_${world}_$size.json"
  done
done
mkdir -p "$root/bench/results"
"$root/bench/render/merge_runs.py" "$tmp" "$root/bench/results/fablet.json"
