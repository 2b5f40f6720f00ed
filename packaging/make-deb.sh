#!/usr/bin/env bash
# packaging/make-deb.sh [OUT_DIR]: builds OpenFab and packs it as a Debian
# package (openfab_<version>_amd64.deb, by default into ./build), from the
# install rules of packaging/CMakeLists.txt. Install it with
#   sudo apt install ./build/openfab_*_amd64.deb
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${OPENFAB_BUILD_DIR:-$root/build}"
out="${1:-$build}"
"$root/packaging/install-deps.sh"
"$root/packaging/build.sh"
log="$(mktemp)"
cpack --config "$build/CPackConfig.cmake" -G DEB -B "$out" >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
rm -f "$log"
rm -rf "$out/_CPack_Packages"
ls "$out"/openfab_*_amd64.deb
