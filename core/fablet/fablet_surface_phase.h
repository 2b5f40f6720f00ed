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

#include "core/fablet/kernel.h"
#include "core/fablet/surface_records.h"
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
  double microEdge() const override { return microEdge_; }
  // Throws an InputError naming the object and the point when the fablet
  // returns a displacement that is not a finite number.
  void displace(std::span<const tessellate::SurfacePoint> points, std::span<glm::dvec3> out) override;

  // The bound the interval kernel inferred (infinity without one).
  double inferredBound() const { return inferred_; }
  std::size_t bytes() const { return surface_->bytes(); }

 private:
  double inferBound(Kernel& interval) const;

  std::shared_ptr<const tessellate::SurfaceFrames> frames_;
  SurfaceRecords records_;
  std::unique_ptr<Kernel> surface_;
  std::uint32_t outStride_ = 0;
  bool quads_ = false;  // the kernel takes derivatives: run points as 2x2 quads
  std::string fablet_, where_;
  double microEdge_;
  double inferred_;
  double bound_;
};

}  // namespace openfab::fablet
