#include "core/fablet/fablet_surface_phase.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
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
      microEdge_(microEdge) {
  const std::size_t T = frames_->triangleCount();
  const double user = userBound.value_or(std::numeric_limits<double>::infinity());
  constexpr double kUnbounded = std::numeric_limits<double>::infinity();
  geometry::Box3 anywhere;
  anywhere.extend(glm::dvec3(-kUnbounded));
  anywhere.extend(glm::dvec3(kUnbounded));
  std::vector<double> own(T, kUnbounded);
  std::vector<geometry::Box3> ownMotion(T, anywhere);
  if (interval) inferMotions(*interval, own, ownMotion);
  inferred_ = T ? *std::max_element(own.begin(), own.end()) : 0.0;
  bound_ = std::min(inferred_, user);
  // Each triangle's bound and box cover the owners of its edge and corner
  // points: the largest own bound, and the boxes, around each of its
  // corners. The bound is not the box's longest vector: boxes of different
  // triangles joined hold vectors longer than any of them can move by.
  std::vector<double> around(frames_->mesh().positions.size(), 0.0);
  std::vector<geometry::Box3> aroundMotion(around.size());
  for (std::uint32_t t = 0; t < T; ++t)
    for (int c = 0; c < 3; ++c) {
      around[frames_->point(t, c)] = std::max(around[frames_->point(t, c)], own[t]);
      aroundMotion[frames_->point(t, c)].extend(ownMotion[t]);
    }
  triangleBounds_.resize(T);
  triangleMotions_.resize(T);
  for (std::uint32_t t = 0; t < T; ++t) {
    double b = 0;
    geometry::Box3 motion;
    motion.extend(glm::dvec3(0.0));
    for (int c = 0; c < 3; ++c) {
      b = std::max(b, around[frames_->point(t, c)]);
      motion.extend(aroundMotion[frames_->point(t, c)]);
    }
    triangleBounds_[t] = std::min(b, bound_);
    // Displacements are shortened to the bound (a user's may be smaller).
    motion.lo = glm::max(motion.lo, glm::dvec3(-triangleBounds_[t]));
    motion.hi = glm::min(motion.hi, glm::dvec3(triangleBounds_[t]));
    triangleMotions_[t] = motion;
  }
  if (!std::isfinite(bound_)) {
    const auto& why = fablet.reflection.at("interval_surface_unavailable");
    throw InputError(where + " field 'fablet'",
                     "fablet " + fablet.name + " can displace the surface, but its displacement cannot be bounded " +
                         (why.is_string() ? "automatically (" + why.get<std::string>() + " has no interval form)"
                                          : "automatically (its interval variant is unbounded)") +
                         "; give the binding a \"displacement_bound\" in millimetres");
  }
}

void FabletSurfacePhase::inferMotions(Kernel& interval, std::vector<double>& bounds,
                                      std::vector<geometry::Box3>& motions) const {
  const std::uint32_t stride = records_.stride();
  const std::size_t T = frames_->triangleCount();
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
      geometry::Box3& motion = motions[first + k];
      for (int a = 0; a < 3; ++a) {
        const double lo = std::bit_cast<float>(out[k * 6 + a]), hi = std::bit_cast<float>(out[k * 6 + 3 + a]);
        if (std::isnan(lo) || std::isnan(hi)) {
          squared = std::numeric_limits<double>::infinity();
          continue;  // the axis stays unbounded
        }
        squared += std::max(lo * lo, hi * hi);
        // Bounds come from float arithmetic: keep a relative float ulp of
        // slack.
        const double slack = 1e-6 * std::max(std::abs(lo), std::abs(hi));
        motion.lo[a] = lo - slack;
        motion.hi[a] = hi + slack;
      }
      bounds[first + k] = std::sqrt(squared) * (1.0 + 1e-6);
    }
  }
}

template <class Visit>
void FabletSurfacePhase::run(std::span<const tessellate::SurfacePoint> points, Visit visit) {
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
    // Points come a patch at a time, so a range of them mostly shares one
    // triangle, whose fields are looked up once.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), [&](const tbb::blocked_range<std::size_t>& range) {
      SurfaceRecords::Triangle tri;
      for (std::size_t k = range.begin(); k < range.end(); ++k) {
        const tessellate::SurfacePoint& p = points[first + k];
        if (p.triangle != tri.t) tri = records_.triangle(p.triangle);
        const int integerCorner = int(std::max_element(&p.weights[0], &p.weights[0] + 3) - &p.weights[0]);
        std::uint32_t* record = items.data() + k * lanes * stride;
        if (!quads_) {
          records_.write(tri, p.weights, integerCorner, record);
          continue;
        }
        const double s1 = microEdge_ / std::max(glm::length(tri.corner[1] - tri.corner[0]), 1e-12);
        const double s2 = microEdge_ / std::max(glm::length(tri.corner[2] - tri.corner[0]), 1e-12);
        const glm::dvec3 d1(-s1, s1, 0.0), d2(-s2, 0.0, s2);
        const glm::dvec3 quad[4] = {p.weights, p.weights + d1, p.weights + d2, p.weights + d1 + d2};
        for (std::size_t lane = 0; lane < lanes; ++lane)
          records_.write(tri, quad[lane], integerCorner, record + lane * stride);
      }
    });
    surface_->run(static_cast<std::uint32_t>(count * lanes));
    const auto result = surface_->words("output");
    for (std::size_t k = 0; k < count; ++k) visit(first + k, result.data() + k * lanes * outStride_);
  }
}

void FabletSurfacePhase::displace(std::span<const tessellate::SurfacePoint> points, std::span<glm::dvec3> out) {
  run(points, [&](std::size_t i, const std::uint32_t* r) {
    out[i] = glm::dvec3(std::bit_cast<float>(r[0]), std::bit_cast<float>(r[1]), std::bit_cast<float>(r[2]));
    if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z)) {
      const glm::dvec3 at = frames_->position(points[i]);
      char buf[160];
      std::snprintf(buf, sizeof buf, "at (%.3f, %.3f, %.3f) mm", at.x, at.y, at.z);
      throw InputError(where_, "fablet " + fablet_ + ", @Surface: the displacement is not a finite number " + buf);
    }
  });
}

void FabletSurfacePhase::outputs(std::span<const tessellate::SurfacePoint> points, std::span<std::uint32_t> out) {
  run(points, [&](std::size_t i, const std::uint32_t* r) { std::copy_n(r, outStride_, out.data() + i * outStride_); });
}

}  // namespace openfab::fablet
