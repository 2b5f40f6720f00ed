#include "core/export/export_world.h"

#include <fstream>
#include <sstream>

#include "core/common/checksum.h"
#include "core/world/input_fingerprint.h"
#include "core/world/world_file.h"

namespace openfab::exporter {

std::string exportRenderKey(const world::FabWorld& world, const PrinterProfile& profile,
                            const engine::RenderOptions& render) {
  std::ifstream profileFile(profile.source, std::ios::binary);
  std::ostringstream text;
  text << world::toJson(world, world.file.parent_path()).dump() << '\n'
       << world::inputFingerprint(world) << '\n'
       << profileFile.rdbuf() << '\n'
       << render.dither << '\n'
       << (render.layers ? std::to_string(render.layers->first) + ":" + std::to_string(render.layers->second) : "all");
  const std::string key = text.str();
  return crc32Hex(crc32Of({reinterpret_cast<const std::uint8_t*>(key.data()), key.size()}));
}

output::RenderStats exportWorld(world::FabWorld world, const PrinterProfile& profile, PrinterExportOptions output,
                                const engine::RenderOptions& render) {
  world.printer = printerForWorld(profile, world.printer);
  world.validate();  // the objects must fit the profile's build volume
  if (output.renderKey.empty()) output.renderKey = exportRenderKey(world, profile, render);
  PrinterExport sink(profile, std::move(output));
  return engine::render(world, render, sink);
}

}  // namespace openfab::exporter
