#pragma once
// A print package in the style of Prusa's SL1 format (what PrusaSlicer
// writes for its SL1 printer and many MSLA tools read): a zip holding
// config.ini, the layer masks named <job>NNNNN.png (from 00000) and a
// thumbnail. Layer PNGs already on disk are streamed into the zip by
// libzip, so building a package never holds the layers in memory.
#include <filesystem>
#include <string>
#include <vector>

namespace openfab::exporter {

struct Sl1Contents {
  std::string configIni;                                 // see sl1ConfigIni()
  std::vector<std::filesystem::path> layerFiles;         // stored under their file names
  std::vector<std::uint8_t> thumbnailPng;                // thumbnail/thumbnail400x400.png
};

// Writes the zip atomically; throws InputError naming `path` on failure.
// Entries get a fixed timestamp so the same print gives the same bytes.
void writeSl1Package(const std::filesystem::path& path, const Sl1Contents& contents);

struct Sl1Settings {
  std::string jobName, printerName, materialName;
  double layerHeightMm = 0.05;
  int layerCount = 0;
  double exposureSeconds = 8, firstExposureSeconds = 35;
  int fadeLayers = 3;  // bottom layers with the first-layer exposure
  int displayPixelsX = 0, displayPixelsY = 0;
  double displayWidthMm = 0, displayHeightMm = 0;
  double usedMaterialMl = 0;
};
// config.ini in SL1's key = value form, plus the display size keys
// (display_pixels_x/y, display_width/height) that SL1 keeps in
// prusaslicer.ini, so the package is self-describing.
std::string sl1ConfigIni(const Sl1Settings& settings);

}  // namespace openfab::exporter
