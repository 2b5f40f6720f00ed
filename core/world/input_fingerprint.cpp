#include "core/world/input_fingerprint.h"

#include <fstream>
#include <iterator>
#include <set>
#include <vector>

#include "core/common/checksum.h"

namespace openfab::world {

std::string inputFingerprint(const FabWorld& world) {
  std::set<std::filesystem::path> files;
  for (const auto& s : world.shapes)
    if (!s.path.empty()) files.insert(s.path);
  for (const auto& t : world.textures) files.insert(t.path);
  for (const auto& o : world.objects)
    if (o.fablet) files.insert(o.fablet->path);
  std::string out;
  for (const auto& path : files) {
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    out += path.string() + "=" + crc32Hex(crc32Of(bytes)) + "\n";
  }
  return out;
}

}  // namespace openfab::world
