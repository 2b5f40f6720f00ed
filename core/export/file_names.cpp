#include "core/export/file_names.h"

#include <cctype>

namespace openfab::exporter {

std::string layerFileName(const std::string& stem, int layer, int digits, const std::string& extension) {
  std::string number = std::to_string(layer + 1);
  if (int(number.size()) < digits) number.insert(0, std::size_t(digits) - number.size(), '0');
  return stem + "_" + number + extension;
}

std::string materialTag(int slot, const std::string& materialName) {
  std::string name = materialName;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return "m" + std::to_string(slot) + "_" + name;
}

std::string materialFileName(const std::string& stem, int slot, const std::string& materialName,
                             const std::string& extension) {
  return stem + "_" + materialTag(slot, materialName) + extension;
}

}  // namespace openfab::exporter
