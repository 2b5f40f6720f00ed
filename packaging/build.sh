#!/usr/bin/env bash
# Configures (once) and builds OpenFab incrementally into ./build.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${OPENFAB_BUILD_DIR:-$root/build}"
launcher=()
if command -v ccache >/dev/null 2>&1; then
  # Paths relative to the checkout and no build-folder hashing, so that two
  # clones (or CI's fresh clone) share cache entries.
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$root" -B "$build" -G Ninja "${launcher[@]}" >/dev/null
fi
cmake --build "$build"
