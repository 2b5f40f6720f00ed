#pragma once
// glslang needs one process-wide initialisation before any shader object
// is made; every user in OpenFL goes through this.
namespace openfab::openfl {

void ensureGlslangInitialized();

}  // namespace openfab::openfl
