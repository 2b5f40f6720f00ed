#include "core/tessellate/displaced_patches.h"

#include <algorithm>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "core/tessellate/displacement_memo.h"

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
  out.positions.resize(out.firstPoint.back());
  out.clamped.assign(patches.size(), 0);

  // Patches the memo holds take their micro vertices from it; the others
  // go through the surface phase together.
  DisplacementMemo* memo = phase.memo();
  std::vector<std::size_t> fresh;
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const DisplacementMemo::Displaced* held = memo ? memo->find(patches[k]) : nullptr;
    if (!held) {
      fresh.push_back(k);
      continue;
    }
    if (held->positions.size() != out.micro[k].points.size())
      throw std::logic_error("displacePatches: a patch's memo has another number of micro vertices");
    std::copy(held->positions.begin(), held->positions.end(), out.positions.begin() + out.firstPoint[k]);
    out.clamped[k] = held->clamped;
  }
  std::vector<std::size_t> firstFresh(fresh.size() + 1, 0);
  for (std::size_t j = 0; j < fresh.size(); ++j) firstFresh[j + 1] = firstFresh[j] + out.micro[fresh[j]].points.size();
  std::vector<SurfacePoint> points(firstFresh.back());
  for (std::size_t j = 0; j < fresh.size(); ++j)
    std::copy(out.micro[fresh[j]].points.begin(), out.micro[fresh[j]].points.end(), points.begin() + firstFresh[j]);
  std::vector<glm::dvec3> moves(points.size());
  if (!points.empty()) phase.displace(points, moves);
  const double bound = phase.bound();
  tbb::parallel_for(std::size_t(0), fresh.size(), [&](std::size_t j) {
    const std::size_t k = fresh[j];
    for (std::size_t i = firstFresh[j]; i < firstFresh[j + 1]; ++i) {
      glm::dvec3 d = moves[i];
      const double length = glm::length(d);
      if (length > bound) {
        d *= bound / length;
        ++out.clamped[k];
      }
      out.positions[out.firstPoint[k] + (i - firstFresh[j])] = frames.position(points[i]) + d;
    }
  });
  if (memo)
    for (std::size_t k : fresh)
      memo->keep(patches[k], std::span(out.positions).subspan(out.firstPoint[k], out.micro[k].points.size()),
                 out.clamped[k]);
}

}  // namespace openfab::tessellate
