#pragma once
// The printer a fab world targets: resolution, build volume and the
// materials it can deposit (thesis §4.1). Slices name materials by palette
// slot: slot k (1-based) is materials[k-1]; slot 0 is void.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace openfab::world {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct Material {
  int id = 0;           // the user's globally unique id (fab world, fablets)
  std::string name;
  Rgb color;            // display colour; also the slice colour in PNG stacks
};

struct Printer {
  std::string name = "generic";
  double dpiX = 300;                 // x resolution, dots per inch
  double dpiY = 300;                 // y resolution, dots per inch
  double layerThicknessMm = 0.03;    // z resolution
  std::array<double, 3> buildVolumeMm{200, 200, 200};
  std::vector<Material> materials;   // at most 64
  std::optional<int> supportMaterialId;

  double voxelSizeMm(int axis) const {
    return axis == 0 ? 25.4 / dpiX : axis == 1 ? 25.4 / dpiY : layerThicknessMm;
  }
  // Palette slot (1-based) of a material id, or 0 if the id is unknown.
  int slotOf(int materialId) const;
  const Material& material(int slot) const { return materials.at(slot - 1); }
};

}  // namespace openfab::world
