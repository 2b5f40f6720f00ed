#include "core/export/surface_mesh_sink.h"

#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/export/export_limits.h"
#include "core/export/file_names.h"
#include "core/export/mesh_files.h"

namespace openfab::exporter {

SurfaceMeshSink::SurfaceMeshSink(ExportTarget target, std::int64_t maxTriangles)
    : target_(std::move(target)), maxTriangles_(maxTriangles) {}

std::filesystem::path SurfaceMeshSink::layerFile(int layer) const {
  return workDir_ / ("layer-" + std::to_string(layer) + ".slots");
}

void SurfaceMeshSink::begin(const output::PrintInfo& info) {
  info_ = info;
  checkImageSize("meshes: slice of " + info.jobName, info.width, info.height);
  createOutputFolder(target_.dir);
  workDir_ = target_.dir / ".openfab-mesh-work";
  createOutputFolder(workDir_);
  materials_.clear();
  for (std::size_t k = 0; k < info.printer.materials.size(); ++k) {
    const auto& m = info.printer.materials[k];
    if (info.printer.supportMaterialId && m.id == *info.printer.supportMaterialId) continue;
    MaterialState state;
    state.slot = std::uint8_t(k + 1);
    const std::string base = "slot" + std::to_string(k + 1);
    state.spool = std::make_unique<MeshSpool>(workDir_ / (base + ".points"), workDir_ / (base + ".triangles"));
    materials_.push_back(std::move(state));
  }
  journal_.open(workDir_ / "journal", info, target_.renderKey, target_.resume);
  if (journal_.entries().empty()) {
    for (auto& m : materials_) m.spool->start();
    previous_.assign(std::size_t(info.width) * info.height, 0);
    previousLayer_ = info.firstLayer - 1;
  } else {
    restore();
  }
}

void SurfaceMeshSink::restore() {
  const nlohmann::json& last = journal_.entries().back();
  previousLayer_ = last["lastLayer"].get<int>();
  std::ifstream in(layerFile(previousLayer_), std::ios::binary);
  previous_.assign(std::size_t(info_.width) * info_.height, 0);
  if (!in.read(reinterpret_cast<char*>(previous_.data()), std::streamsize(previous_.size())))
    throw InputError(layerFile(previousLayer_).string(), "missing or short; run again without --resume");
  for (auto& m : materials_) {
    const nlohmann::json& counts = last["meshes"].at(std::to_string(m.slot));
    m.spool->resume(counts[0].get<std::uint64_t>(), counts[1].get<std::uint64_t>());
    // The seam is the part of the mesh on the last layer's plane.
    std::vector<std::pair<LatticePoint, std::uint32_t>> seam;
    std::uint32_t index = 0;
    m.spool->forEachPoint([&](std::span<const LatticePoint> points) {
      for (const auto& p : points) {
        if (SeamStitcher::onLayer(p, previousLayer_)) seam.emplace_back(p, index);
        ++index;
      }
    });
    m.stitcher.restore(index, seam);
  }
}

int SurfaceMeshSink::resumeFromLayer() {
  return journal_.entries().empty() ? -1 : journal_.nextLayer();
}

void SurfaceMeshSink::contour(const std::vector<std::span<const std::uint8_t>>& layers, int firstLayer) {
  bool present[256] = {};
  for (const auto& layer : layers)
    for (std::uint8_t s : layer) present[s] = true;
  std::vector<std::uint8_t> slots;
  std::vector<MaterialState*> states;
  for (auto& m : materials_)
    if (present[m.slot]) {
      slots.push_back(m.slot);
      states.push_back(&m);
    }
  SlotLayers input{info_.width, info_.height, firstLayer, layers};
  const auto pieces = contourSlots(input, slots);
  const int topLayer = firstLayer + int(layers.size()) - 1;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto added = states[i]->stitcher.add(pieces[i], firstLayer, topLayer);
    states[i]->spool->append(added.newPoints, added.triangles);
  }
  std::uint64_t total = 0;
  for (const auto& m : materials_) total += m.spool->triangleCount();
  if (maxTriangles_ > 0 && std::int64_t(total) > maxTriangles_)
    throw InputError("printer '" + info_.printer.name + "'.maxTriangles",
                     "the meshes exceed the printer driver's limit of " + std::to_string(maxTriangles_) +
                         " triangles (" + std::to_string(total) + " by layer " + std::to_string(topLayer + 1) +
                         "); export fewer or smaller objects, or a coarser printer");
}

void SurfaceMeshSink::checkpoint(int lastLayer) {
  for (auto& m : materials_) m.spool->sync();
  writeFileAtomically(layerFile(lastLayer), std::span<const std::uint8_t>(previous_));
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& m : materials_)
    counts[std::to_string(m.slot)] = {m.spool->pointCount(), m.spool->triangleCount()};
  journal_.append({{"lastLayer", lastLayer}, {"meshes", counts}});
  std::error_code ec;
  std::filesystem::remove(layerFile(previousLayer_), ec);
}

void SurfaceMeshSink::consume(std::span<const output::Slice> slices) {
  std::vector<std::span<const std::uint8_t>> layers{previous_};
  int expected = previousLayer_ + 1;
  for (const auto& s : slices) {
    if (s.layer <= previousLayer_) continue;  // already meshed by a resumed run
    if (s.layer != expected)
      throw std::logic_error("meshes: slice " + std::to_string(s.layer) + " out of order");
    layers.push_back(s.slots);
    ++expected;
  }
  if (layers.size() < 2) return;
  contour(layers, previousLayer_);
  previous_.assign(layers.back().begin(), layers.back().end());
  const int lastLayer = expected - 1;
  checkpoint(lastLayer);  // still knows previousLayer_, whose file it drops
  previousLayer_ = lastLayer;
}

void SurfaceMeshSink::finish(const output::RenderStats&) {
  // Close the tops of the meshes against a void layer above the print.
  std::vector<std::uint8_t> voidLayer(previous_.size(), 0);
  contour({previous_, voidLayer}, previousLayer_);

  LatticeFrame frame;
  for (int axis = 0; axis < 3; ++axis) {
    frame.voxelMm[axis] = info_.printer.voxelSizeMm(axis);
    frame.originMm[axis] = double(info_.originVoxel[axis]) * frame.voxelMm[axis];
  }
  std::vector<MaterialMesh> meshes;
  files_.clear();
  triangleCounts_.clear();
  for (const auto& m : materials_) {
    if (m.spool->triangleCount() == 0) continue;
    MaterialMesh mesh{info_.printer.material(m.slot), m.spool.get()};
    const auto path = target_.dir / materialFileName(info_.jobName, m.slot, mesh.material.name, ".stl");
    writeBinaryStl(path, mesh, frame);
    files_.push_back(describeFile(target_.dir, path));
    triangleCounts_.emplace_back(mesh.material.name, m.spool->triangleCount());
    meshes.push_back(mesh);
  }
  if (!meshes.empty()) {
    const auto path = target_.dir / (info_.jobName + ".3mf");
    writeThreeMf(path, meshes, frame);
    files_.push_back(describeFile(target_.dir, path));
  }
  for (auto& m : materials_) m.spool->removeFiles();
  std::error_code ec;
  std::filesystem::remove_all(workDir_, ec);
}

nlohmann::json SurfaceMeshSink::report() const {
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : files_) files.push_back(toJson(f));
  nlohmann::json triangles = nlohmann::json::object();
  for (const auto& [name, count] : triangleCounts_) triangles[name] = count;
  return {{"format", "meshes"}, {"files", files}, {"triangles", triangles}};
}

}  // namespace openfab::exporter
