#include "core/tessellate/displaced_patches.h"

#include <stdexcept>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace openfab::tessellate {

void PatternsPerThread::reserve() {
  const auto slots = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  if (slots_.size() < slots) slots_.resize(slots);
}

MicroPatterns& PatternsPerThread::local() {
  const int slot = tbb::this_task_arena::current_thread_index();
  if (slot < 0 || static_cast<std::size_t>(slot) >= slots_.size())
    throw std::logic_error("PatternsPerThread: a thread outside the arena it was reserved for");
  return slots_[static_cast<std::size_t>(slot)];
}

std::size_t PatternsPerThread::bytes() const {
  std::size_t total = slots_.capacity() * sizeof(MicroPatterns);
  for (const MicroPatterns& p : slots_) total += p.bytes();
  return total;
}

void displacePatches(SurfacePhase& phase, std::span<const Patch> patches, PatternsPerThread& patterns,
                     DisplacedPatches& out) {
  const SurfaceFrames& frames = phase.frames();
  out.micro.resize(patches.size());
  patterns.reserve();
  tbb::parallel_for(std::size_t(0), patches.size(), [&](std::size_t k) {
    tessellatePatch(frames, patches[k], phase.microEdge(), patterns.local(), out.micro[k]);
  });
  out.firstPoint.assign(patches.size() + 1, 0);
  for (std::size_t k = 0; k < patches.size(); ++k)
    out.firstPoint[k + 1] = out.firstPoint[k] + out.micro[k].points.size();
  std::vector<SurfacePoint> points(out.firstPoint.back());
  for (std::size_t k = 0; k < patches.size(); ++k)
    std::copy(out.micro[k].points.begin(), out.micro[k].points.end(), points.begin() + out.firstPoint[k]);

  out.positions.resize(points.size());
  phase.displace(points, out.positions);
  const double bound = phase.bound();
  out.clamped.assign(patches.size(), 0);
  tbb::parallel_for(std::size_t(0), patches.size(), [&](std::size_t k) {
    for (std::size_t i = out.firstPoint[k]; i < out.firstPoint[k + 1]; ++i) {
      glm::dvec3 d = out.positions[i];
      const double length = glm::length(d);
      if (length > bound) {
        d *= bound / length;
        ++out.clamped[k];
      }
      out.positions[i] = frames.position(points[i]) + d;
    }
  });
}

}  // namespace openfab::tessellate
