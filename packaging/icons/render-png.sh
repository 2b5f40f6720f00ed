#!/usr/bin/env bash
# Renders the Studio icon's PNG sizes from the SVG (needs rsvg-convert,
# packaged as librsvg2-bin). The PNGs are committed; run after editing the SVG.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for size in 48 256; do
  rsvg-convert -w "$size" -h "$size" "$here/openfab-studio.svg" -o "$here/openfab-studio-$size.png"
done
