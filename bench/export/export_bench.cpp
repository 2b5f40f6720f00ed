// Exporter benchmark (issue 6): streams a synthetic N^3-voxel print with two
// materials (a sphere of material 1 holding a cube of material 2) through
// one exporter, slab by slab as the engine would, and writes one JSON
// object: voxels/s, wall time, output size, triangles, peak RSS. Run once
// per exporter (peak RSS is per process); bench/export/run.sh runs them all.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/memory.h"
#include "core/export/file_names.h"
#include "core/export/mask_projection_sink.h"
#include "core/export/mask_stack_sink.h"
#include "core/export/surface_mesh_sink.h"
#include "core/export/voxel_png_sink.h"

using namespace openfab;

namespace {

// One layer of the synthetic print: computed per layer so the benchmark
// itself holds no more than a slab, like the engine.
void fillLayer(int n, int z, std::vector<std::uint8_t>& slots) {
  const double c = n / 2.0, r = n * 0.45, half = n * 0.2;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double dx = x + 0.5 - c, dy = y + 0.5 - c, dz = z + 0.5 - c;
      std::uint8_t s = 0;
      if (std::abs(dx) < half && std::abs(dy) < half && std::abs(dz) < half) s = 2;
      else if (dx * dx + dy * dy + dz * dz < r * r) s = 1;
      slots[std::size_t(y) * n + x] = s;
    }
}

std::unique_ptr<exporter::ExportSink> makeSink(const std::string& format, const exporter::ExportTarget& target,
                                               const output::PrintInfo& info) {
  if (format == "meshes") return std::make_unique<exporter::SurfaceMeshSink>(target, 0);
  if (format == "voxel-png") return std::make_unique<exporter::VoxelPngSink>(target, 4);
  exporter::MaskStackOptions o;
  o.format = "material-masks";
  o.channels = exporter::materialChannels(info.printer);
  o.bitDepth = 1;
  o.fileName = [](const std::string& job, int layer) { return exporter::layerFileName(job, layer, 4, ".png"); };
  return std::make_unique<exporter::MaskStackSink>(target, o);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"OpenFab exporter benchmark"};
  int n = 256, slab = 16;
  std::string format = "meshes", out = "/tmp/openfab-bench-export", json;
  app.add_option("--size", n, "Voxels per side of the cubic print")->capture_default_str();
  app.add_option("--slab", slab, "Layers per slab")->capture_default_str();
  app.add_option("--format", format, "meshes | voxel-png | material-masks | mask-projection")->capture_default_str();
  app.add_option("-o,--output", out, "Scratch output folder (emptied)")->capture_default_str();
  app.add_option("--json", json, "Write the result here (default: stdout)");
  CLI11_PARSE(app, argc, argv);

  output::PrintInfo info;
  info.jobName = "bench";
  info.printer.name = "bench";
  info.printer.dpiX = info.printer.dpiY = 508;  // 50 um voxels
  info.printer.layerThicknessMm = 0.05;
  info.printer.materials = {{1, "sphere", {200, 40, 40}}, {2, "cube", {0, 0, 0}}};
  info.width = info.height = info.layerCount = n;
  info.firstLayer = 0;
  info.lastLayer = n - 1;

  std::filesystem::remove_all(out);
  exporter::ExportTarget target{out, false, "bench"};
  std::unique_ptr<exporter::ExportSink> sink;
  if (format == "mask-projection") {
    exporter::MaskProjection projection;
    projection.blockPixels = 2;  // a 2x2 block per voxel on a display that just fits
    projection.displayWidth = projection.displayHeight = 2 * n;
    sink = std::make_unique<exporter::MaskProjectionSink>(target, projection, false);
  } else {
    sink = makeSink(format, target, info);
  }

  const auto start = std::chrono::steady_clock::now();
  sink->begin(info);
  std::vector<std::vector<std::uint8_t>> layers(slab, std::vector<std::uint8_t>(std::size_t(n) * n));
  for (int z0 = 0; z0 < n; z0 += slab) {
    std::vector<output::Slice> slices;
    for (int z = z0; z < std::min(n, z0 + slab); ++z) {
      fillLayer(n, z, layers[z - z0]);
      slices.push_back({z, layers[z - z0]});
    }
    sink->consume(slices);
  }
  sink->finish({});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::uintmax_t bytes = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    if (e.is_regular_file()) bytes += e.file_size();
  const double voxels = double(n) * n * n;
  nlohmann::json result = {{"benchmark", "export"},
                           {"format", format},
                           {"size", n},
                           {"slabLayers", slab},
                           {"voxels", voxels},
                           {"seconds", seconds},
                           {"voxelsPerSecond", voxels / seconds},
                           {"outputBytes", bytes},
                           {"peakResidentBytes", peakResidentBytes()},
                           {"report", sink->report()}};
  result["report"].erase("files");
  const std::string text = result.dump(2) + "\n";
  if (json.empty()) std::fputs(text.c_str(), stdout);
  else writeFileAtomically(json, text);
  return 0;
}
