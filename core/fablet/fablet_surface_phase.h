#pragma once
// A fablet's @Surface as the engine's surface phase (thesis §4.3, §6.1
// "Bounds" and "Surface fablet phase"): the kernel runs on micro vertices,
// each as a 2x2 quad spanning one micropolygon so texture filter widths
// match the micropolygon size, and returns their displacement.
//
// The displacement bound is the smaller of the binding's
// "displacement_bound" and the bound inferred by running the fablet's
// interval kernel over every base triangle.
//
// A kernel that takes no derivatives (reflection: requires_subgroup_quad
// false) runs one lane per micro vertex instead of four.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/fablet/kernel.h"
#include "core/fablet/surface_records.h"
#include "core/tessellate/displacement_memo.h"
#include "core/tessellate/surface_phase.h"

namespace openfab::fablet {

class FabletSurfacePhase final : public tessellate::SurfacePhase {
 public:
  // `interval` may be null (the fablet has no interval variant); then the
  // user's bound is required, and its absence is an InputError naming
  // `where`.
  FabletSurfacePhase(std::shared_ptr<const tessellate::SurfaceFrames> frames, const openfl::CompiledFablet& fablet,
                     std::unique_ptr<Kernel> surface, std::unique_ptr<Kernel> interval, double microEdge,
                     std::optional<double> userBound, const std::string& where);

  const tessellate::SurfaceFrames& frames() const override { return *frames_; }
  double bound() const override { return bound_; }
  double triangleBound(std::uint32_t t) const override { return triangleBounds_[t]; }
  geometry::Box3 triangleMotion(std::uint32_t t) const override { return triangleMotions_[t]; }
  double microEdge() const override { return microEdge_; }
  // Throws an InputError naming the object and the point when the fablet
  // returns a displacement that is not a finite number.
  void displace(std::span<const tessellate::SurfacePoint> points, std::span<glm::dvec3> out) override;

  // The kernel's whole output record (outputStride() words: the
  // displacement, then the out varyings) at each point, each run as a
  // micro vertex there would be: what @nearest surface outputs read.
  std::uint32_t outputStride() const { return outStride_; }
  void outputs(std::span<const tessellate::SurfacePoint> points, std::span<std::uint32_t> out);

  // The bound the interval kernel inferred (infinity without one).
  double inferredBound() const { return inferred_; }
  std::size_t bytes() const { return surface_->bytes() + (memo_ ? memo_->bytes() : 0); }

  // Keeps up to `capBytes` of displaced patches for displacePatches, from
  // now on: for a surface that more than the voxelizer displaces.
  void keepDisplacedPatches(std::size_t capBytes) { memo_ = std::make_unique<tessellate::DisplacementMemo>(capBytes); }
  tessellate::DisplacementMemo* memo() override { return memo_.get(); }

 private:
  // The interval kernel's bound of each base triangle's displacement, and
  // its box (`bounds` and `motions` come unbounded; an axis the kernel
  // cannot bound stays so).
  void inferMotions(Kernel& interval, std::vector<double>& bounds, std::vector<geometry::Box3>& motions) const;
  // Runs the kernel on `points` a dispatch at a time; visit(i, record)
  // sees point i's output record.
  template <class Visit>
  void run(std::span<const tessellate::SurfacePoint> points, Visit visit);

  std::shared_ptr<const tessellate::SurfaceFrames> frames_;
  SurfaceRecords records_;
  std::unique_ptr<Kernel> surface_;
  std::uint32_t outStride_ = 0;
  bool quads_ = false;  // the kernel takes derivatives: run points as 2x2 quads
  std::string fablet_, where_;
  double microEdge_;
  double inferred_;
  double bound_;
  std::vector<double> triangleBounds_;
  std::vector<geometry::Box3> triangleMotions_;
  std::unique_ptr<tessellate::DisplacementMemo> memo_;
};

}  // namespace openfab::fablet
