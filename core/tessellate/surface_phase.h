#pragma once
// The surface phase as the engine sees it (thesis §4.3): a function from
// points of an object's base surface to their displacement. The fablet
// runtime implements it by running a fablet's @Surface kernel; the engine
// tessellates, displaces and voxelizes with it, and never needs to know
// about kernels.
#include <cstdint>
#include <memory>
#include <span>

#include <glm/vec3.hpp>

#include "core/tessellate/surface_frames.h"

namespace openfab::tessellate {

class DisplacementMemo;

class SurfacePhase {
 public:
  virtual ~SurfacePhase() = default;

  // The object's base surface, in printer millimetres.
  virtual const SurfaceFrames& frames() const = 0;

  // The largest length a displacement can have (mm): the smaller of the
  // user's bound and the one inferred by interval arithmetic. The engine
  // clamps longer displacements to it so its streaming stays conservative.
  // 0 means the surface is not displaced.
  virtual double bound() const = 0;

  // A bound of the displacement of every micro vertex of base triangle t
  // (mm, at most bound()). Points on t's edges and corners are displaced
  // as their owners (surface_frames.h), which may be the triangles around
  // t's corners, so it covers those too. 0 means every micro vertex of t
  // stays where it is: t's micro geometry is t itself.
  virtual double triangleBound(std::uint32_t t) const = 0;

  // A box holding the displacement of every micro vertex of base triangle
  // t (mm, axis by axis), as triangleBound covers t's edge and corner
  // points: within triangleBound(t) on each axis, and tighter where the
  // interval kernel tells the axes apart (a face displaced along its
  // normal moves along that alone, so the MagicPostcard's back face
  // reaches neither sideways nor up). It holds the zero vector, so a
  // displacement shortened to the bound stays inside.
  virtual geometry::Box3 triangleMotion(std::uint32_t t) const = 0;

  // The micropolygon edge length the phase evaluates for (its derivative
  // quads span one micropolygon, which sets texture filter widths).
  virtual double microEdge() const = 0;

  // Displacement (printer mm) of every point. One caller at a time.
  virtual void displace(std::span<const SurfacePoint> points, std::span<glm::dvec3> out) = 0;

  // Where displacePatches keeps the displaced micro vertices of the
  // patches displaced last (displacement_memo.h), or null: none are kept.
  virtual DisplacementMemo* memo() { return nullptr; }
};

}  // namespace openfab::tessellate
