#include "core/engine/placed_object.h"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <numeric>

#include <tbb/parallel_for.h>

#include "core/common/error.h"

namespace openfab::engine {
namespace {

bool displaces(const PlacedObject& p) {
  const tessellate::SurfacePhase* surface = p.stage->surfacePhase();
  return surface && surface->bound() > 0;
}

// Places a part whose surface phase displaces it: the displaced surface
// must stay inside the build volume, as the mesh itself must. Its exact
// box (DisplacedSurface::displacedBox) is needed only where it can change
// the print's extent or that check: when what the surface can reach lies
// inside the build volume and inside `others` (the box of the undisplaced
// parts; an insect in its block of amber), the reach stands in for it and
// the exact box is never computed (seconds for a flat part at 12 inches).
void placeDisplaced(const world::FabWorld& world, const voxel::VoxelFrame& frame, const geometry::Box3& others,
                    PlacedObject& p, const CancelToken* cancel) {
  p.displaced = std::make_unique<DisplacedSurface>(*p.stage->surfacePhase(), frame, cancel);
  const geometry::Box3 reach = p.displaced->reach();
  geometry::Box3 volume;
  volume.extend(glm::dvec3(0));
  volume.extend(glm::dvec3(world.printer.buildVolumeMm[0], world.printer.buildVolumeMm[1], world.printer.buildVolumeMm[2]));
  // What touches the volume's walls is inside, up to float rounding.
  geometry::Box3 allowed = volume;
  for (int a = 0; a < 3; ++a) {
    allowed.lo[a] -= 1e-9 * world.printer.buildVolumeMm[a];
    allowed.hi[a] += 1e-9 * world.printer.buildVolumeMm[a];
  }
  const geometry::Box3 box = others.contains(reach) && volume.contains(reach) ? reach : p.displaced->displacedBox(allowed);
  for (int a = 0; a < 3; ++a) {
    if (box.lo[a] < allowed.lo[a] || box.hi[a] > allowed.hi[a]) {
      // By how much, to significant digits: a part placed flush on the
      // plate and displaced down by its own bound can miss by micrometres,
      // which "spans -0.000" alone would hide.
      const double by = std::max(volume.lo[a] - box.lo[a], box.hi[a] - volume.hi[a]);
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "its displaced surface leaves the build volume along %c by %.3g mm: spans %.3f..%.3f mm, volume is "
                    "0..%.3f mm",
                    "xyz"[a], by, box.lo[a], box.hi[a], world.printer.buildVolumeMm[a]);
      throw InputError((world.file.empty() ? std::string("fab world") : world.file.string()) + ": object '" +
                           world.objects[p.objectIndex].name + "'",
                       buf);
    }
  }
  p.setBounds(box, frame, world.printer);
}

// Places one part from its mesh.
void placePart(const world::FabWorld& world, const voxel::VoxelFrame& frame,
               const std::vector<std::uint32_t>& triangleIds, PlacedObject& p) {
  const world::Object& o = world.objects[p.objectIndex];
  const auto& mesh = *world.shapes[o.shape].mesh;
  const std::vector<glm::dvec3> moved = world.placedPositions(o);

  geometry::Box3 box;
  p.triangles.reserve(triangleIds.size());
  for (std::uint32_t id : triangleIds) {
    const auto& t = mesh.triangles[id];
    for (auto v : t) box.extend(moved[v]);
    if (auto f = voxel::FixedTriangle::make(moved[t[0]], moved[t[1]], moved[t[2]], frame)) p.triangles.push_back(*f);
  }
  std::stable_sort(p.triangles.begin(), p.triangles.end(),
                   [](const auto& a, const auto& b) { return a.firstLayer < b.firstLayer; });
  p.triangles.shrink_to_fit();
  p.setBounds(box, frame, world.printer);
}

}  // namespace

void PlacedObject::setBounds(const geometry::Box3& b, const voxel::VoxelFrame& frame, const world::Printer& printer) {
  box = b;
  // Voxels whose centres can be inside: centres within the box, and within
  // the build volume (a displaced surface may reach past it).
  auto lo = [&](int a) {
    return static_cast<std::int32_t>(voxel::firstCentreAtOrAbove(frame.toFixed(std::max(box.lo[a], 0.0), a)));
  };
  auto hi = [&](int a) {
    return static_cast<std::int32_t>(
        voxel::lastCentreAtOrBelow(frame.toFixed(std::min(box.hi[a], printer.buildVolumeMm[a]), a)) + 1);
  };
  bounds = {lo(0), hi(0), lo(1), hi(1), lo(2), hi(2)};
}

voxel::VoxelFrame frameOf(const world::Printer& printer) {
  voxel::VoxelFrame f;
  f.voxelSizeMm = {printer.voxelSizeMm(0), printer.voxelSizeMm(1), printer.voxelSizeMm(2)};
  return f;
}

std::unique_ptr<VolumeStage> makeConstantStage(const world::FabWorld& world, const world::Object& o,
                                               std::optional<int> materialId) {
  if (!materialId)
    throw InputError(world.file.string() + ": object '" + o.name + "'",
                     "field 'fablet': this engine was started without the fablet runtime");
  return std::make_unique<ConstantMaterialStage>(static_cast<MaterialSlot>(world.printer.slotOf(*materialId)));
}

std::vector<PlacedObject> placeObjects(const world::FabWorld& world, const voxel::VoxelFrame& frame,
                                       const StageFactory& stages, const CancelToken* cancel) {
  struct Part {
    int object;
    std::optional<int> material;
    std::vector<std::uint32_t> triangles;
    std::string name;
  };
  std::vector<Part> parts;
  for (int i = 0; i < static_cast<int>(world.objects.size()); ++i) {
    const auto& o = world.objects[i];
    const auto& mesh = *world.shapes[o.shape].mesh;
    if (!o.materialId && !o.fablet && !o.graded && !mesh.fileMaterials.empty()) {
      // One solid per base material of the 3MF file.
      for (std::size_t m = 0; m < mesh.fileMaterials.size(); ++m) {
        Part part{i, o.fileMaterialMap.at(mesh.fileMaterials[m].name), {}, o.name + "/" + mesh.fileMaterials[m].name};
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
          if (mesh.triangleMaterial[t] == static_cast<std::int32_t>(m)) part.triangles.push_back(t);
        if (!part.triangles.empty()) parts.push_back(std::move(part));
      }
    } else {
      Part part{i, o.materialId, std::vector<std::uint32_t>(mesh.triangles.size()), o.name};
      std::iota(part.triangles.begin(), part.triangles.end(), 0u);
      parts.push_back(std::move(part));
    }
  }
  std::vector<PlacedObject> placed(parts.size());
  // Stages are made first, since a stage's surface phase decides how its
  // part is placed. Factories are thread-safe and may compile fablets and
  // build their kernels, so the parts' stages are made in parallel (two
  // fablets compile at once); if several fail, the first part's error is
  // the one reported, as a serial loop would.
  std::vector<std::exception_ptr> failed(parts.size());
  tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t k) {
    placed[k].name = parts[k].name;
    placed[k].objectIndex = parts[k].object;
    placed[k].priority = world.objects[parts[k].object].priority;
    try {
      placed[k].stage = stages(world, world.objects[parts[k].object], parts[k].material);
    } catch (...) {
      failed[k] = std::current_exception();
    }
  }, tbb::simple_partitioner());
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  tbb::parallel_for(std::size_t(0), parts.size(), [&](std::size_t k) {
    if (!displaces(placed[k])) placePart(world, frame, parts[k].triangles, placed[k]);
  });
  // Displaced parts run their surface phase on the device, one at a time.
  geometry::Box3 undisplaced;
  for (const auto& p : placed)
    if (!displaces(p)) undisplaced.extend(p.box);
  for (auto& p : placed)
    if (displaces(p)) placeDisplaced(world, frame, undisplaced, p, cancel);
  std::stable_sort(placed.begin(), placed.end(), [](const auto& a, const auto& b) { return a.priority > b.priority; });
  return placed;
}

}  // namespace openfab::engine
