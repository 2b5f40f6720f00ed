#!/usr/bin/env bash
# Renders one slice of each gallery sample with OpenFab itself and keeps it
# as samples/previews/<sample>.png (the images samples/README.md shows).
#   samples/previews/make-previews.sh [OPENFAB_BINARY]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
openfab="${1:-$here/../../build/app/openfab/openfab}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# sample:slice (1-based), chosen to show what the fablet does.
for entry in default:150 armadillo-shell:320 holes-armadillo:350 foam-bunny:300 foam-toy:350 \
             marble-bunny:250 marble-table:600 magic-postcard:29 anisotropic-rods:200 graded-bar:10 \
             insect-in-amber:110 spiky-armadillo:400 microlens-array:25 tweezers:8 \
             graded-bar-tiles:2 armadillo:640 cylinders-3mf:370 fandisk-array:120; do
  name="${entry%%:*}"
  slice="${entry##*:}"
  "$openfab" render -q --no-support "$here/../$name.fab" --slices "$slice" -o "$tmp/$name" >/dev/null
  cp "$tmp/$name/$(printf '%s_%05d.png' "$name" "$slice")" "$here/$name.png"
  echo "$name: slice $slice"
done
