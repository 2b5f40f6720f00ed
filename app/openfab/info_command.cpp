// `openfab info WORLD.fab`: what a render would produce, without rendering.
#include <cstdio>

#include "app/openfab/cli_support.h"
#include "app/openfab/commands.h"
#include "core/dither/tile_ditherer.h"
#include "core/engine/render.h"
#include "core/world/world_file.h"

namespace openfab::cli {
namespace {

void runInfo(const std::string& path) {
  const world::FabWorld world = world::loadFabWorld(path);
  warnAboutShapes(world);
  const auto& p = world.printer;
  std::printf("printer  %s: %g x %g DPI, %g mm layers, build volume %g x %g x %g mm\n", p.name.c_str(), p.dpiX, p.dpiY,
              p.layerThicknessMm, p.buildVolumeMm[0], p.buildVolumeMm[1], p.buildVolumeMm[2]);
  for (const auto& m : p.materials)
    std::printf("material %d %-20s #%02x%02x%02x%s\n", m.id, m.name.c_str(), m.color.r, m.color.g, m.color.b,
                p.supportMaterialId == m.id ? "  (support)" : "");
  for (const auto& s : world.shapes) {
    std::printf("shape    %-20s %s: %s\n", s.name.c_str(), s.path.string().c_str(), s.report.summary().c_str());
    for (const auto& fm : s.mesh->fileMaterials)
      std::printf("           3MF base material '%s' #%02x%02x%02x\n", fm.name.c_str(), fm.color[0], fm.color[1], fm.color[2]);
  }
  const voxel::VoxelFrame frame = engine::frameOf(p);
  const auto placed = engine::placeObjects(world, frame, [](const auto& w, const auto& o, auto m) {
    // info only needs geometry; a constant stage stands in for fablets.
    return std::make_unique<engine::ConstantMaterialStage>(static_cast<engine::MaterialSlot>(m ? w.printer.slotOf(*m) : 0));
  });
  for (const auto& o : placed) {
    const auto& b = o.bounds;
    std::printf("object   %-20s priority %d, %zu triangles cut layers, x %.2f..%.2f y %.2f..%.2f z %.2f..%.2f mm, %d x %d x %d voxels\n",
                o.name.c_str(), o.priority, o.triangles.size(), b.colLo * frame.voxelSizeMm.x, b.colHi * frame.voxelSizeMm.x,
                b.rowLo * frame.voxelSizeMm.y, b.rowHi * frame.voxelSizeMm.y, b.layerLo * frame.voxelSizeMm.z,
                b.layerHi * frame.voxelSizeMm.z, b.colHi - b.colLo, b.rowHi - b.rowLo, b.layerHi - b.layerLo);
  }
  const auto extent = engine::printExtent(placed);
  const auto& e = extent.voxels;
  const double voxels = double(e.colHi - e.colLo) * (e.rowHi - e.rowLo) * e.layerHi;
  std::printf("slices   %d of %d x %d voxels (%.2f x %.2f mm)\n", e.layerHi, e.colHi - e.colLo, e.rowHi - e.rowLo,
              (e.colHi - e.colLo) * frame.voxelSizeMm.x, (e.rowHi - e.rowLo) * frame.voxelSizeMm.y);
  std::printf("voxels   %.0f (%svoxels)\n", voxels, humanCount(voxels).c_str());
  std::printf("render   dither %s, support %s\n", world.render.dither.c_str(),
              world.render.support && p.supportMaterialId ? "on" : "off");
  if (world.render.dither == "tiles") {
    // Reads the library now, so a bad one is reported before a render.
    const dither::TileDitherSpec tiles = dither::TileDitherSpec::fromWorld(world);
    const auto& t = *world.render.tiles;
    const auto& first = tiles.patterns.front();
    std::printf("tiles    %s: %zu patterns of %d x %d%s elements, %s diffusion, E %g..%g Pa\n", t.library.string().c_str(),
                tiles.patterns.size(), first.side, first.side, first.dimension == 3 ? (" x " + std::to_string(first.side)).c_str() : "",
                t.diffusion.c_str(), tiles.softModulus, tiles.hardModulus);
  }
}

}  // namespace

void addInfoCommand(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("info", "Print a fab world's objects, bounds, slice count and voxel count");
  sub->add_option("world", *path, "The fab world (.fab)")->required();
  sub->callback([path] { runInfo(*path); });
}

}  // namespace openfab::cli
