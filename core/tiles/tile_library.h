#pragma once
// An N-level tile pattern library (paper §4): level-0 patterns of two
// materials with FEA moduli, kept monotone (strictly increasing modulus),
// and level N grown from level N-1 by composing pairs of neighbouring
// patterns with the level-0 layouts (Fig. 9). Stored as versioned JSON.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/tiles/tile_pattern.h"

namespace openfab::tiles {

struct LibraryOptions {
  int dimension = 2;     // 2D tiles (one layer) or 3D tiles
  int side = 2;          // level-0 tile edge k
  int levels = 0;        // build levels 0..levels
  int inputsPerLevel = 6;  // level N-1 patterns (evenly spaced) used to grow level N
  double soft = 7.79e5;  // Pa, the paper's soft and hard resins (§4)
  double hard = 2.31e8;
  double poisson = 0.45;  // both resins are nearly incompressible polymers
  double elementMm = 0.5;
  int repeats = 3;       // tiles along the virtual tensile bar
};

struct TileLibrary {
  static constexpr int kFormatVersion = 1;
  LibraryOptions options;
  // patterns[n]: the monotone level-n library, soft to hard.
  std::vector<std::vector<TilePattern>> levels;
  // Whether each composed level-n pattern's modulus fell between those of
  // its two inputs (the paper's monotone property), per level.
  std::vector<bool> monotone;

  const std::vector<TilePattern>& top() const { return levels.back(); }
  nlohmann::json toJson() const;
  static TileLibrary fromJson(const nlohmann::json& json, const std::string& where);
  void save(const std::filesystem::path& path) const;
  static TileLibrary load(const std::filesystem::path& path);
};

// Effective modulus of a bar of `repeats` copies of the pattern along x
// (a roller-supported tensile test, paper eq. 6-8).
double patternModulus(const TilePattern& pattern, const LibraryOptions& options);

// Builds the library; `progress` (may be empty) gets each level as done.
TileLibrary buildLibrary(const LibraryOptions& options,
                         const std::function<void(int level, std::size_t patterns)>& progress = {});

}  // namespace openfab::tiles
