#include "core/openfl/fablet_cache.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/openfl/spirv_compiler.h"

namespace openfab::openfl {
namespace {

constexpr const char* kReflection = "reflection.json";

struct ModuleSlot {
  const char* stem;  // surface, volume, interval_surface
  std::optional<CompiledModule> CompiledFablet::*member;
};

constexpr ModuleSlot kModules[] = {
    {"surface", &CompiledFablet::surface},
    {"volume", &CompiledFablet::volume},
    {"interval_surface", &CompiledFablet::intervalSurface},
};

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::uint32_t> readSpirv(const std::filesystem::path& path) {
  std::string bytes = readFile(path);
  if (bytes.size() < 20 || bytes.size() % 4 != 0) throw InputError(path.string(), "truncated SPIR-V module");
  std::vector<std::uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (std::string problems = validateSpirv(words); !problems.empty())
    throw InputError(path.string(), "invalid SPIR-V module: " + problems);
  return words;
}

}  // namespace

std::filesystem::path defaultCacheRoot() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "openfab" / "fablets";
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : ".") / ".cache" / "openfab" / "fablets";
}

std::filesystem::path storeInCache(const CompiledFablet& fablet, const std::filesystem::path& cacheRoot) {
  std::filesystem::path dir = cacheRoot / fablet.contentHash;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot create the cache folder: " + ec.message());
  for (const ModuleSlot& slot : kModules) {
    const std::optional<CompiledModule>& module = fablet.*slot.member;
    if (!module) continue;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(module->spirv.data());
    writeFileAtomically(dir / (std::string(slot.stem) + ".spv"), {bytes, module->spirv.size() * 4});
    writeFileAtomically(dir / (std::string(slot.stem) + ".comp"), module->glsl);
  }
  writeFileAtomically(dir / kReflection, fablet.reflection.dump(2) + "\n");
  return dir;
}

CompiledFablet loadCachedFablet(const std::filesystem::path& entryDir) {
  std::filesystem::path reflectionPath = entryDir / kReflection;
  CompiledFablet fablet;
  try {
    fablet.reflection = nlohmann::json::parse(readFile(reflectionPath));
    fablet.name = fablet.reflection.at("fablet").get<std::string>();
    fablet.contentHash = fablet.reflection.at("content_hash").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(reflectionPath.string(), std::string("unreadable reflection: ") + e.what());
  }
  for (const ModuleSlot& slot : kModules) {
    const nlohmann::json& entry = fablet.reflection.value(slot.stem, nlohmann::json());
    if (entry.is_null()) continue;
    CompiledModule module;
    module.spirv = readSpirv(entryDir / (std::string(slot.stem) + ".spv"));
    std::filesystem::path glsl = entryDir / (std::string(slot.stem) + ".comp");
    if (std::filesystem::exists(glsl)) module.glsl = readFile(glsl);
    fablet.*slot.member = std::move(module);
  }
  return fablet;
}

CompiledFablet compileCached(std::string_view source, const std::string& path, const std::filesystem::path& cacheRoot,
                             const CompileOptions& options) {
  std::filesystem::path entry = cacheRoot / fabletContentHash(source, options);
  // The cache only saves time: a damaged entry is compiled again and
  // replaced, and a cache that cannot be written (read-only home, full
  // disk) does not stop the render.
  std::error_code ec;
  if (std::filesystem::exists(entry / kReflection, ec)) {
    try {
      return loadCachedFablet(entry);
    } catch (const InputError&) {
    }
  }
  CompiledFablet fablet = compileFablet(source, path, options);
  try {
    storeInCache(fablet, cacheRoot);
  } catch (const std::exception&) {
  }
  return fablet;
}

}  // namespace openfab::openfl
