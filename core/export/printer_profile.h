#pragma once
// Printer profiles: the JSON files in printers/ (and the user's own) that
// describe a real machine: its resolution and build volume as a
// world::Printer, plus how the machine wants its data (slice naming, colour
// rules, mask-projection optics, exposure, which formats to write).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/world/printer.h"

namespace openfab::exporter {

// The output formats a profile can ask for; `export` writes exactly these.
enum class ExportFormat {
  VoxelPngStack,   // 8-bit RGB slice per layer (PolyJet voxel-print style)
  MaterialMasks,   // one-bit mask PNG per material per layer
  MaskProjection,  // per-material grayscale mask folders + SL1-style zip
  SurfaceMeshes,   // per-material binary STL + one 3MF with base materials
  SupportMap,      // support height map PNG (when the world has support)
};

// Exposure of a vat photopolymer printer, per layer (SL1's config.ini).
struct Exposure {
  double layerSeconds = 8;
  double bottomLayerSeconds = 35;
  int bottomLayers = 3;
};

// How a mask-projection printer turns voxels into display pixels: each
// voxel becomes a blockPixels x blockPixels square (the paper's n x n
// blocks, §6: 15x15 on its MIP-SL prototype), placed at the display centre.
struct MaskProjection {
  int blockPixels = 1;
  int displayWidth = 0;   // pixels
  int displayHeight = 0;  // pixels
  Exposure exposure;
};

struct ExportSettings {
  // Digits of the 1-based layer number in slice names: <stem>_0001.png.
  // (The voxel-print colour rule, black = void and a black material as
  // (1,1,1), is fixed in output::PngStackSink.)
  int sliceDigits = 4;
  std::optional<MaskProjection> maskProjection;
  std::vector<ExportFormat> formats;
  // Most materials the machine can hold at once (cartridges, vats),
  // support excluded.
  int maxModelMaterials = 64;
  // Most triangles the machine's driver accepts per job (the thesis's
  // Connex 500 driver: about 10 million); 0 = no limit.
  std::int64_t maxTriangles = 0;
  bool wants(ExportFormat f) const;
};

struct PrinterProfile {
  std::filesystem::path source;   // the JSON file it was read from
  std::string description;
  world::Printer printer;         // materials: only the support material, if any
  ExportSettings settings;
};

// Folders searched for `--printer NAME`, first match wins: $OPENFAB_PRINTERS
// (colon-separated), $XDG_CONFIG_HOME/openfab/printers (or
// ~/.config/openfab/printers), then the shipped printers/ folder.
std::vector<std::filesystem::path> profileSearchPath();

// `nameOrPath` is a file path when it contains '/' or ends in ".json";
// otherwise the name of a profile (NAME.json) on the search path. Throws
// InputError naming the file and field (or line:column) for bad profiles
// and listing the known names for an unknown one.
PrinterProfile loadPrinterProfile(const std::string& nameOrPath);

// Parses profile text; `source` names it in error messages.
PrinterProfile parsePrinterProfile(const std::string& text, const std::filesystem::path& source);

// Names of all profiles found on the search path, sorted, without duplicates.
std::vector<std::string> availableProfiles();

// The printer a world is exported with: the profile's machine (name,
// resolution, build volume, support material) carrying the world's model
// materials. Throws InputError if the world needs more materials than the
// machine holds or a material id collides with the support material's.
world::Printer printerForWorld(const PrinterProfile& profile, const world::Printer& worldPrinter);

}  // namespace openfab::exporter
