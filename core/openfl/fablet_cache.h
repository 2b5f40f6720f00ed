#pragma once
// The on-disk half of staged compilation: a compiled fablet lives in
// `<cache>/<content hash>/` as reflection.json plus one .spv (and the .comp
// GLSL it came from) per kernel. reflection.json is written last, so an
// entry without it is incomplete and ignored.
#include <filesystem>
#include <optional>
#include <string_view>

#include "core/openfl/compiler.h"

namespace openfab::openfl {

// Writes the entry atomically file by file; returns its folder.
std::filesystem::path storeInCache(const CompiledFablet& fablet, const std::filesystem::path& cacheRoot);

// Loads an entry folder. Throws InputError naming the file when something
// is missing, truncated or not valid SPIR-V.
CompiledFablet loadCachedFablet(const std::filesystem::path& entryDir);

// The cached compile of `source` if present, else compiles and stores it.
CompiledFablet compileCached(std::string_view source, const std::string& path, const std::filesystem::path& cacheRoot,
                             const CompileOptions& options = {});

// $XDG_CACHE_HOME/openfab/fablets, else ~/.cache/openfab/fablets.
std::filesystem::path defaultCacheRoot();

}  // namespace openfab::openfl
