#include "core/export/printer_export.h"

#include "core/common/atomic_file.h"
#include "core/export/file_names.h"
#include "core/export/mask_projection_sink.h"
#include "core/export/mask_stack_sink.h"
#include "core/export/surface_mesh_sink.h"
#include "core/export/voxel_png_sink.h"
#include "core/output/render_stats_json.h"

namespace openfab::exporter {
namespace {

const char* formatName(ExportFormat f) {
  switch (f) {
    case ExportFormat::VoxelPngStack: return "voxel-png";
    case ExportFormat::MaterialMasks: return "material-masks";
    case ExportFormat::MaskProjection: return "mask-projection";
    case ExportFormat::SurfaceMeshes: return "meshes";
    case ExportFormat::SupportMap: return "support-map";
  }
  return "";
}

}  // namespace

PrinterExport::PrinterExport(PrinterProfile profile, PrinterExportOptions options)
    : profile_(std::move(profile)), options_(std::move(options)) {}

PrinterExport::~PrinterExport() = default;

void PrinterExport::begin(const output::PrintInfo& info) {
  info_ = info;
  createOutputFolder(options_.outputDir);
  // The old manifest would describe another export; it comes back at the end.
  std::error_code ec;
  std::filesystem::remove(manifestFile(), ec);

  const ExportSettings& s = profile_.settings;
  sinks_.clear();
  auto target = [&](ExportFormat f) {
    return ExportTarget{formatFolder(formatName(f)), options_.resume, options_.renderKey};
  };
  auto counts = std::make_unique<VoxelCountSink>(ExportTarget{options_.outputDir, options_.resume, options_.renderKey});
  counts_ = counts.get();
  sinks_.push_back(std::move(counts));
  for (ExportFormat f : s.formats) {
    switch (f) {
      case ExportFormat::VoxelPngStack:
        sinks_.push_back(std::make_unique<VoxelPngSink>(target(f), s.sliceDigits));
        break;
      case ExportFormat::MaterialMasks: {
        MaskStackOptions o;
        o.format = formatName(f);
        o.channels = materialChannels(info.printer);
        o.bitDepth = 1;
        const int digits = s.sliceDigits;
        o.fileName = [digits](const std::string& job, int layer) { return layerFileName(job, layer, digits, ".png"); };
        sinks_.push_back(std::make_unique<MaskStackSink>(target(f), o));
        break;
      }
      case ExportFormat::MaskProjection:
        sinks_.push_back(std::make_unique<MaskProjectionSink>(target(f), *s.maskProjection, s.maxModelMaterials == 1));
        break;
      case ExportFormat::SurfaceMeshes:
        sinks_.push_back(std::make_unique<SurfaceMeshSink>(target(f), s.maxTriangles));
        break;
      case ExportFormat::SupportMap:
        sinks_.push_back(std::make_unique<SupportMapSink>(target(f), options_.supportHeightMap));
        break;
    }
  }
  std::vector<output::SliceSink*> raw;
  for (auto& sink : sinks_) raw.push_back(sink.get());
  fanOut_ = std::make_unique<FanOutSink>(raw);
  fanOut_->begin(info);
}

void PrinterExport::finish(const output::RenderStats& stats) {
  fanOut_->finish(stats);
  const auto& p = info_.printer;
  nlohmann::json m;
  m["format"] = "openfab-export";
  m["version"] = 1;
  m["job"] = info_.jobName;
  m["profile"] = {{"name", p.name},
                  {"source", profile_.source.string()},
                  {"description", profile_.description},
                  {"resolutionDpi", {p.dpiX, p.dpiY}},
                  {"layerThicknessMm", p.layerThicknessMm},
                  {"buildVolumeMm", p.buildVolumeMm}};
  m["slice"] = {{"width", info_.width},
                {"height", info_.height},
                {"originVoxel", {info_.originVoxel[0], info_.originVoxel[1], info_.originVoxel[2]}},
                {"voxelSizeMm", {p.voxelSizeMm(0), p.voxelSizeMm(1), p.voxelSizeMm(2)}}};
  m["layers"] = {{"count", info_.layerCount}, {"first", info_.firstLayer + 1}, {"last", info_.lastLayer + 1}};
  m["voxels"] = counts_->report();
  nlohmann::json outputs = nlohmann::json::array();
  for (std::size_t i = 1; i < sinks_.size(); ++i) {
    nlohmann::json r = sinks_[i]->report();
    r["folder"] = std::filesystem::relative(formatFolder(r["format"].get<std::string>()), options_.outputDir).string();
    r["seconds"] = fanOut_->sinkSeconds()[i];
    outputs.push_back(r);
  }
  m["outputs"] = outputs;
  m["timings"] = output::toJson(stats);
  writeFileAtomically(manifestFile(), m.dump(2) + "\n", Durable::yes);
}

}  // namespace openfab::exporter
