#!/usr/bin/env bash
# deb_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
# Builds the Debian package from the build tree's install rules, unpacks it
# into a scratch root (no dpkg -i: the test must not touch the system) and
# checks that the unpacked programs run on their own files: the shader
# library, printer profiles, samples and image plugin beside them, not the
# source tree. The unpacked openfab must give the same slices as the
# build-tree one.
set -euo pipefail
build="$1" source="$2" work="$3"
rm -rf "$work"
mkdir -p "$work"
fail() { echo "deb_test: $*" >&2; exit 1; }

cpack --config "$build/CPackConfig.cmake" -G DEB -B "$work/pkg" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log" >&2; fail "cpack failed"; }
deb=("$work"/pkg/openfab_*_amd64.deb)
[[ -f "${deb[0]}" ]] || fail "no .deb in $work/pkg"
depends="$(dpkg-deb -f "${deb[0]}" Depends)"
for needed in libvulkan1 mesa-vulkan-drivers libqt6widgets6 libopenimageio2.4; do
  [[ "$depends" == *"$needed"* ]] || fail "Depends lacks $needed: $depends"
done
dpkg-deb -x "${deb[0]}" "$work/root"
usr="$work/root/usr"
for file in bin/openfab bin/openfab-studio lib/openfab/openfab_image_oiio.so share/openfab/shaders/openfl/stdlib.glsl \
            share/openfab/printers/connex500.json share/openfab/samples/default.fab \
            share/applications/openfab-studio.desktop; do
  [[ -e "$usr/$file" ]] || fail "the package lacks /usr/$file"
done

# Run away from the checkout, with a fresh fablet cache, so nothing found
# by the working directory or compiled earlier can stand in.
cd "$work"
export XDG_CACHE_HOME="$work/cache" XDG_CONFIG_HOME="$work/config"
unset OPENFAB_SHADER_DIR OPENFAB_IMAGE_PLUGIN OPENFAB_PRINTERS
paths="$("$usr/bin/openfab" paths)"
echo "$paths"
grep -q "^install   $usr (installed)$" <<<"$paths" || fail "the unpacked openfab does not see itself installed"
grep -v "^printers  $work/config" <<<"$paths" | grep -q "missing" && fail "the unpacked openfab misses some of its files"
grep -v "$work" <<<"$paths" | grep -qE "$source|$build" && fail "the unpacked openfab reads the source or build tree"

# Shaders: a fablet sample compiles and renders the same slices.
for bin in "$usr/bin/openfab" "$build/app/openfab/openfab"; do
  tag="$([[ "$bin" == "$usr"* ]] && echo unpacked || echo built)"
  "$bin" render "$usr/share/openfab/samples/marble-bunny.fab" --slices 100:102 -o "$work/$tag" -q
done
diff -r -x manifest.json "$work/unpacked" "$work/built" || fail "the unpacked and built openfab render different slices"
# Printer profiles and the image plugin: an export with a support map.
"$usr/bin/openfab" export "$source/tests/data/export/two-materials.fab" --printer connex500 -o "$work/export" -q
[[ -s "$work/export/support-map/two-materials_support_height.png" ]] || fail "no support map from the unpacked openfab"
# --version exits before any window opens, so no display is needed.
QT_QPA_PLATFORM=offscreen "$usr/bin/openfab-studio" --version | grep -q "OpenFab Studio" || fail "the unpacked Studio does not start"
echo "deb_test: $(basename "${deb[0]}") unpacks and runs on its own files"
# Passed: only the package stays (the staged and unpacked trees are a few
# hundred MB).
rm -rf "$work/root" "$work/pkg/_CPack_Packages" "$work/unpacked" "$work/built" "$work/export" "$work/cache"
