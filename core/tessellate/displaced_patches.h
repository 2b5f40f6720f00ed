#pragma once
// Patches tessellated into micropolygons and moved by the surface phase
// (thesis §4.3): the one place that turns base patches into displaced
// micro geometry, so the voxelizer (engine/displaced_surface.h) and the
// nearest-surface queries (fablet/displaced_nearest.h) see bit-identical
// surfaces.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/tessellate/micro_patch.h"
#include "core/tessellate/micro_triangulation.h"
#include "core/tessellate/patches.h"
#include "core/tessellate/surface_phase.h"

namespace openfab::tessellate {

// Patches are cut no longer than this many micropolygons along an edge: a
// few hundred micro triangles per cache entry, and a patch's height a
// small part of a slab.
constexpr double kPatchMicroEdges = 32.0;

// The longest patch edge (mm) for a surface phase.
inline double patchEdge(const SurfacePhase& phase) { return kPatchMicroEdges * phase.microEdge(); }

struct DisplacedPatches {
  std::vector<MicroPatch> micro;        // per patch
  std::vector<std::size_t> firstPoint;  // of each patch in `positions`, plus the end
  std::vector<glm::dvec3> positions;    // displaced micro vertices (mm)
  // Displacements held to the bound, per patch: a patch displaced twice
  // (engine/displaced_surface.h) is counted once.
  std::vector<std::int64_t> clamped;

  const glm::dvec3& position(std::size_t patch, std::uint32_t vertex) const {
    return positions[firstPoint[patch] + vertex];
  }
};

// Micro patterns for each thread of the task arena, kept by whoever
// displaces batch after batch of patches (a stream, a cache), so they
// outlive a batch. By arena slot, not by thread: a render's calling thread
// is whichever thread the Studio's pool lends it, and per-thread storage
// would keep a set for every thread that ever called.
class PatternsPerThread {
 public:
  // Makes room for every slot of the current arena; call before its
  // threads tessellate.
  void reserve();
  // The calling thread's, by its slot in the current arena (reserved).
  MicroPatterns& local();
  // Read between batches: not while a thread tessellates.
  std::size_t bytes() const;

 private:
  std::vector<MicroPatterns> slots_;
};

// Tessellates `patches` (in parallel) and displaces every micro vertex with
// `phase` in one call, but for the patches the phase's memo holds, which
// it keeps the others in. A displacement longer than the phase's bound is
// shortened to it: the streaming (object bounds, working sets, the support
// map, nearest-query candidates) assumed the bound, so the surface is held
// to it.
void displacePatches(SurfacePhase& phase, std::span<const Patch> patches, PatternsPerThread& patterns,
                     DisplacedPatches& out);

}  // namespace openfab::tessellate
