#pragma once
// The binary interface between the engine and the image plugin
// (oiio/oiio_plugin.cpp, a shared module built with the engine by the same
// compiler, so C++ types cross it). The plugin exports one C function that
// returns its table; each entry returns an empty string on success, else
// what went wrong.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image/canvas.h"
#include "core/image/image_file.h"

namespace openfab::image {

// Bumped whenever the table or the types it uses change.
inline constexpr int kPluginAbi = 1;
inline constexpr const char* kPluginEntry = "openfab_image_plugin";

struct PluginApi {
  int abi = 0;
  std::string (*readHeader)(const std::string& path, ImageHeader& header) = nullptr;
  std::string (*read8)(const std::string& path, Image8& image) = nullptr;
  std::string (*writeGray16Png)(const std::string& path, int width, int height, const std::uint16_t* values) = nullptr;
  std::string (*writePng)(const std::string& path, const Canvas& canvas) = nullptr;
};

// The loaded plugin's table: loads it on the first call (thread-safe)
// from the first of pluginCandidates() that loads. Throws ImageError
// naming each place it looked and why each failed.
const PluginApi& plugin();

// Where the plugin may be, in order: $OPENFAB_IMAGE_PLUGIN, then the one
// installed beside an installed program, or the build tree's for a program
// run from the build tree (core/common/install_layout.h).
std::vector<std::filesystem::path> pluginCandidates();
// The table of the first of `paths` that is a plugin of this ABI, which
// stays loaded; throws ImageError as plugin() does.
const PluginApi& loadPlugin(const std::vector<std::filesystem::path>& paths);

}  // namespace openfab::image
