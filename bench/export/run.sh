#!/usr/bin/env bash
# Runs the exporter benchmark for every exporter, one process per run (peak
# RSS is per process), and merges the results into bench/results/export.json.
#   bench/export/run.sh [BUILD_DIR] [SIZE]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${1:-$root/build}"
size="${2:-256}"
bin="$build/bench/export/openfab_bench_export"
tmp="$(mktemp -d)"
for format in meshes voxel-png material-masks mask-projection; do
  "$bin" --format "$format" --size "$size" --output "$tmp/out" --json "$tmp/$format.json"
done
rm -rf "$tmp/out"
mkdir -p "$root/bench/results"
python3 - "$tmp" "$root/bench/results/export.json" <<'PY'
import json, os, sys
runs = [json.load(open(os.path.join(sys.argv[1], f))) for f in sorted(os.listdir(sys.argv[1]))]
json.dump({"runs": runs}, open(sys.argv[2], "w"), indent=2)
for r in runs:
    print(f"{r['format']:16} {r['voxelsPerSecond']/1e6:7.1f} Mvoxel/s  {r['seconds']:6.2f} s  "
          f"{r['outputBytes']/1e6:7.1f} MB out  peak RSS {r['peakResidentBytes']/1e6:6.1f} MB")
PY
