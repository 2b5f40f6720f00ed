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
python3 - "$tmp" "$root/bench/results/render.json" <<'PY'
import json, os, sys
runs = [json.load(open(os.path.join(sys.argv[1], f))) for f in sorted(os.listdir(sys.argv[1]))]
json.dump({"runs": runs}, open(sys.argv[2], "w"), indent=2)
print(json.dumps(runs, indent=1))
PY
