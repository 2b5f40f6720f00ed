#!/usr/bin/env bash
# Runs the Studio edit-to-slice benchmark and writes bench/results/studio.json.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${OPENFAB_BUILD_DIR:-$root/build}"
"$build/bench/studio/openfab_bench_studio" "$root/bench/results/studio.json"
cat "$root/bench/results/studio.json"
