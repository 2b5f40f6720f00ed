#include "synthetic_print.h"

#include <algorithm>
#include <cmath>

namespace openfab::exporter::testing {

std::vector<std::int64_t> SyntheticPrint::slotCounts() const {
  std::vector<std::int64_t> counts(info.printer.materials.size() + 1, 0);
  for (std::uint8_t s : voxels) ++counts[s];
  return counts;
}

world::Printer testPrinter(double dpi, double layerMm) {
  world::Printer p;
  p.name = "test";
  p.dpiX = p.dpiY = dpi;
  p.layerThicknessMm = layerMm;
  p.materials = {{1, "Red", {200, 30, 30}}, {2, "Black", {0, 0, 0}}, {9, "Support", {128, 128, 128}}};
  p.supportMaterialId = 9;
  return p;
}

SyntheticPrint makePrint(int width, int height, int layers,
                         const std::function<std::uint8_t(int, int, int)>& slotAt, world::Printer printer) {
  SyntheticPrint print;
  print.info.jobName = "part";
  print.info.printer = std::move(printer);
  print.info.width = width;
  print.info.height = height;
  print.info.layerCount = layers;
  print.info.firstLayer = 0;
  print.info.lastLayer = layers - 1;
  print.voxels.resize(std::size_t(width) * height * layers);
  std::size_t i = 0;
  for (int z = 0; z < layers; ++z)
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) print.voxels[i++] = slotAt(x, y, z);
  return print;
}

SyntheticPrint makeTwoMaterialPrint(int size) {
  const double c = size * 0.35, r = size * 0.3;
  return makePrint(size * 2, size, size, [=](int x, int y, int z) -> std::uint8_t {
    const double dx = x + 0.5 - c, dy = y + 0.5 - c, dz = z + 0.5 - c;
    if (std::abs(dx) < r * 0.4 && std::abs(dy) < r * 0.4 && std::abs(dz) < r * 0.4) return 2;
    if (dx * dx + dy * dy + dz * dz < r * r) return 1;
    // A ring (a square torus) of material 2 beside the sphere.
    const double rx = x + 0.5 - size * 1.45, ry = y + 0.5 - c;
    const double ring = std::sqrt(rx * rx + ry * ry);
    if (ring > r * 0.5 && ring < r && std::abs(dz) < r * 0.3) return 2;
    // Support under the ring, down to the platform.
    if (ring > r * 0.5 && ring < r && dz <= -r * 0.3) return 3;
    return 0;
  });
}

void feed(output::SliceSink& sink, const SyntheticPrint& print, int slabLayers, bool callBegin,
          int stopAfterSlabs) {
  if (callBegin) sink.begin(print.info);
  int from = sink.resumeFromLayer();
  if (from < print.info.firstLayer) from = print.info.firstLayer;
  int slabs = 0;
  for (int z = from; z <= print.info.lastLayer; z += slabLayers) {
    if (stopAfterSlabs >= 0 && slabs == stopAfterSlabs) return;
    std::vector<output::Slice> slab;
    for (int k = z; k < std::min(z + slabLayers, print.info.lastLayer + 1); ++k)
      slab.push_back({k, print.layer(k)});
    sink.consume(slab);
    ++slabs;
  }
  if (stopAfterSlabs < 0) sink.finish({});
}

}  // namespace openfab::exporter::testing
