#pragma once
// Watertight surface meshes, one per model material (thesis §7: the Connex
// 500 takes per-material meshes): each slab is contoured with VTK's discrete
// flying edges together with the last layer of the previous slab, the seam
// is stitched by exact lattice position, and the growing meshes are spooled
// to disk, so memory stays bounded by a slab. finish() writes one binary STL
// per material (OpenMesh) and one 3MF with base materials (lib3mf).
//
// Support material is not meshed: printers that take meshes build their own
// support from them.
#include <memory>
#include <vector>

#include "core/export/export_sink.h"
#include "core/export/layer_journal.h"
#include "core/export/mesh_spool.h"
#include "core/export/seam_stitcher.h"

namespace openfab::exporter {

class SurfaceMeshSink final : public ExportSink {
 public:
  // maxTriangles: the printer driver's limit over all meshes (0 = none).
  SurfaceMeshSink(ExportTarget target, std::int64_t maxTriangles);

  void begin(const output::PrintInfo& info) override;
  int resumeFromLayer() override;
  void consume(std::span<const output::Slice> slices) override;
  void finish(const output::RenderStats& stats) override;
  nlohmann::json report() const override;

 private:
  struct MaterialState {
    std::uint8_t slot = 0;
    std::unique_ptr<MeshSpool> spool;
    SeamStitcher stitcher;
  };
  void contour(const std::vector<std::span<const std::uint8_t>>& layers, int firstLayer);
  void checkpoint(int lastLayer);
  void restore();
  std::filesystem::path layerFile(int layer) const;

  ExportTarget target_;
  std::int64_t maxTriangles_ = 0;
  output::PrintInfo info_;
  std::filesystem::path workDir_;
  LayerJournal journal_;
  std::vector<MaterialState> materials_;
  std::vector<std::uint8_t> previous_;  // last layer contoured (void below the print)
  int previousLayer_ = 0;
  std::vector<WrittenFile> files_;
  std::vector<std::pair<std::string, std::uint64_t>> triangleCounts_;
};

}  // namespace openfab::exporter
