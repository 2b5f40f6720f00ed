#pragma once
// Where a running OpenFab finds the files it ships besides its binaries: the
// OpenFL shader library, the printer profiles, the samples and the image
// plugin. An installed binary (a .deb, or `cmake --install` to any prefix)
// finds them next to itself, in <prefix>/share/openfab and
// <prefix>/lib/openfab, so a package can be unpacked anywhere; a binary in
// the build tree reads the source tree it was built from. Deciding by the
// executable's own location, not by a compiled-in prefix, keeps a build-tree
// binary from picking up an older installed copy of the shaders, and an
// installed one from reading a checkout that happens to exist.
#include <filesystem>
#include <optional>

namespace openfab::install {

// <prefix> when the running executable sits in <prefix>/bin next to an
// installed <prefix>/share/openfab; nothing when it runs from a build tree.
const std::optional<std::filesystem::path>& installedPrefix();

// The folder holding shaders/, printers/ and samples/: <prefix>/share/openfab
// when installed, else the source tree.
std::filesystem::path dataDir();

}  // namespace openfab::install
