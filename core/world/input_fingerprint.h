#pragma once
// A fingerprint of every file a fab world reads besides the .fab itself:
// meshes, textures and fablet sources. Resume keys include it, so editing a
// fablet or replacing a texture never resumes a render made from the old
// one.
#include <string>

#include "core/world/fab_world.h"

namespace openfab::world {

// CRC-32 of each referenced file's bytes, in a stable order; files that
// cannot be read contribute their path only (loading reports them).
std::string inputFingerprint(const FabWorld& world);

}  // namespace openfab::world
