#include "core/fablet/fablet_surface_phase.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>
#include <tbb/parallel_for.h>

#include "core/common/error.h"

namespace openfab::fablet {

FabletSurfacePhase::FabletSurfacePhase(std::shared_ptr<const tessellate::SurfaceFrames> frames,
                                       const openfl::CompiledFablet& fablet, std::unique_ptr<Kernel> surface,
                                       std::unique_ptr<Kernel> interval, double microEdge,
                                       std::optional<double> userBound, const std::string& where)
    : frames_(std::move(frames)),
      records_(fablet, *frames_, where),
      surface_(std::move(surface)),
      outStride_(fablet.reflection.at("surface").at("output_stride_words")),
      quads_(fablet.reflection.at("surface").at("requires_subgroup_quad").get<bool>()),
      fablet_(fablet.name),
      where_(where),
      microEdge_(microEdge),
      inferred_(interval ? inferBound(*interval) : std::numeric_limits<double>::infinity()) {
  bound_ = std::min(inferred_, userBound.value_or(std::numeric_limits<double>::infinity()));
  if (!std::isfinite(bound_)) {
    const auto& why = fablet.reflection.at("interval_surface_unavailable");
    throw InputError(where + " field 'fablet'",
                     "fablet " + fablet.name + " can displace the surface, but its displacement cannot be bounded " +
                         (why.is_string() ? "automatically (" + why.get<std::string>() + " has no interval form)"
                                          : "automatically (its interval variant is unbounded)") +
                         "; give the binding a \"displacement_bound\" in millimetres");
  }
}

double FabletSurfacePhase::inferBound(Kernel& interval) const {
  const std::uint32_t stride = records_.stride();
  const std::size_t T = frames_->triangleCount();
  double bound = 0;
  for (std::size_t first = 0; first < T; first += interval.capacity()) {
    const std::size_t count = std::min(interval.capacity(), T - first);
    auto items = interval.words("items");
    for (std::size_t k = 0; k < count; ++k) {
      std::uint32_t* lo = items.data() + k * 2 * stride;
      records_.writeBounds(static_cast<std::uint32_t>(first + k), lo, lo + stride);
    }
    interval.run(static_cast<std::uint32_t>(count));
    const auto out = interval.words("output");
    for (std::size_t k = 0; k < count; ++k) {
      double squared = 0;
      for (int a = 0; a < 3; ++a) {
        const double lo = std::bit_cast<float>(out[k * 6 + a]), hi = std::bit_cast<float>(out[k * 6 + 3 + a]);
        if (std::isnan(lo) || std::isnan(hi)) return std::numeric_limits<double>::infinity();
        squared += std::max(lo * lo, hi * hi);
      }
      bound = std::max(bound, std::sqrt(squared));
    }
  }
  // Bounds come from float arithmetic: keep a relative float ulp of slack.
  return bound * (1.0 + 1e-6);
}

void FabletSurfacePhase::displace(std::span<const tessellate::SurfacePoint> points, std::span<glm::dvec3> out) {
  // With derivatives (texture filtering), each point is lane 0 of a quad
  // whose other lanes step one micropolygon along the owner triangle's
  // edges from corner 0, so quad differences are derivatives per
  // micropolygon. Without, a point is one lane.
  const std::size_t lanes = quads_ ? 4 : 1;
  const std::size_t perChunk = surface_->capacity() / lanes;
  const std::uint32_t stride = records_.stride();
  for (std::size_t first = 0; first < points.size(); first += perChunk) {
    const std::size_t count = std::min(perChunk, points.size() - first);
    auto items = surface_->words("items");
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t k) {
      const tessellate::SurfacePoint& p = points[first + k];
      const int integerCorner = int(std::max_element(&p.weights[0], &p.weights[0] + 3) - &p.weights[0]);
      std::uint32_t* record = items.data() + k * lanes * stride;
      records_.write(p.triangle, p.weights, integerCorner, record);
      if (!quads_) return;
      const double s1 = microEdge_ / std::max(glm::length(frames_->corner(p.triangle, 1) - frames_->corner(p.triangle, 0)), 1e-12);
      const double s2 = microEdge_ / std::max(glm::length(frames_->corner(p.triangle, 2) - frames_->corner(p.triangle, 0)), 1e-12);
      const glm::dvec3 d1(-s1, s1, 0.0), d2(-s2, 0.0, s2);
      records_.write(p.triangle, p.weights + d1, integerCorner, record + stride);
      records_.write(p.triangle, p.weights + d2, integerCorner, record + 2 * stride);
      records_.write(p.triangle, p.weights + d1 + d2, integerCorner, record + 3 * stride);
    });
    surface_->run(static_cast<std::uint32_t>(count * lanes));
    const auto result = surface_->words("output");
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t* r = result.data() + k * lanes * outStride_;
      out[first + k] = glm::dvec3(std::bit_cast<float>(r[0]), std::bit_cast<float>(r[1]), std::bit_cast<float>(r[2]));
      if (!std::isfinite(out[first + k].x) || !std::isfinite(out[first + k].y) || !std::isfinite(out[first + k].z)) {
        const glm::dvec3 at = frames_->position(points[first + k]);
        char buf[160];
        std::snprintf(buf, sizeof buf, "at (%.3f, %.3f, %.3f) mm", at.x, at.y, at.z);
        throw InputError(where_, "fablet " + fablet_ + ", @Surface: the displacement is not a finite number " + buf);
      }
    }
  }
}

}  // namespace openfab::fablet
