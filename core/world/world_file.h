#pragma once
// The .fab file format (JSON; docs/fab-format.md): reading with errors that
// name the file with line and column (syntax) or the object and field
// (meaning), and writing a world back out.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/world/fab_world.h"

namespace openfab::world {

// Reads, loads every mesh and texture header, and validates. Relative paths
// resolve against the .fab file's folder.
FabWorld loadFabWorld(const std::filesystem::path& path);
// Same, from text already in memory; `path` is used for messages and to
// resolve relative paths.
FabWorld parseFabWorld(const std::string& text, const std::filesystem::path& path);

// The fablet files the .fab file's objects bind, each once, in object
// order and resolved as loadFabWorld resolves them, from its JSON alone,
// without loading meshes: a caller can open the compute device and compile
// the fablets while the meshes load. Empty when the file cannot be read or
// parsed (loading it then says why).
std::vector<std::filesystem::path> fabletFiles(const std::filesystem::path& path);

// The world as .fab JSON (transforms written as matrices, paths relative to
// `relativeTo` when possible).
nlohmann::json toJson(const FabWorld& world, const std::filesystem::path& relativeTo);
// Writes atomically.
void saveFabWorld(const FabWorld& world, const std::filesystem::path& path);

// 1-based line and column of a byte offset in `text`.
std::pair<int, int> lineAndColumn(const std::string& text, std::size_t offset);

}  // namespace openfab::world
