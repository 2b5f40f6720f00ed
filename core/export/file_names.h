#pragma once
// File names of exported files, in one place so every exporter and the
// manifest agree.
#include <string>

namespace openfab::exporter {

// "<stem>_0001.png": 1-based layer number with at least `digits` digits.
std::string layerFileName(const std::string& stem, int layer, int digits, const std::string& extension);
// "m2_VeroWhite": slot number plus the material name with anything but
// letters, digits, '-' and '_' replaced by '_' (folders, file names).
std::string materialTag(int slot, const std::string& materialName);
// "<stem>_m2_VeroWhite.stl".
std::string materialFileName(const std::string& stem, int slot, const std::string& materialName,
                             const std::string& extension);

}  // namespace openfab::exporter
