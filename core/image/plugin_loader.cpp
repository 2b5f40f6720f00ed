#include "core/image/image_plugin.h"

#include <dlfcn.h>

#include <cstdlib>

#include "core/common/install_layout.h"

namespace openfab::image {

std::vector<std::filesystem::path> pluginCandidates() {
  std::vector<std::filesystem::path> paths;
  if (const char* env = std::getenv("OPENFAB_IMAGE_PLUGIN"); env && *env) paths.emplace_back(env);
  // An installed program loads the plugin installed beside it, a build-tree
  // one the plugin built with it (install_layout.h says why not both).
  if (const auto& prefix = install::installedPrefix())
    paths.push_back(*prefix / OPENFAB_IMAGE_PLUGIN_INSTALLED);
  else
    paths.emplace_back(OPENFAB_IMAGE_PLUGIN_BUILT);
  return paths;
}

const PluginApi& loadPlugin(const std::vector<std::filesystem::path>& paths) {
  std::string tried;
  for (const std::filesystem::path& path : paths) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      tried += "\n  " + path.string() + ": not found";
      continue;
    }
    // RTLD_LOCAL: OpenImageIO's own dependencies stay out of the global
    // symbol scope the rest of the program resolves against.
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      tried += "\n  " + path.string() + ": " + dlerror();
      continue;
    }
    using Entry = const PluginApi* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(module, kPluginEntry));
    const PluginApi* api = entry ? entry() : nullptr;
    if (api && api->abi == kPluginAbi) return *api;  // stays loaded for the process
    tried += "\n  " + path.string() + ": " + (api ? "built for another version of OpenFab" : "not an OpenFab image plugin");
    dlclose(module);
  }
  throw ImageError("cannot load the OpenFab image plugin (OpenImageIO); tried:" + tried);
}

const PluginApi& plugin() {
  static const PluginApi& api = loadPlugin(pluginCandidates());
  return api;
}

}  // namespace openfab::image
