#pragma once
// The distance band of a fablet: how far from the surface the volume
// phase's result can still depend on distance().
//
// Fablets read distance() to tell a shell from a core (`distance(p) >
// -depth`, `abs(distance(p)) <= textureDepth`) or to grade over a few
// millimetres (`saturate((-distance(p) - shell) / grading)`). Their result
// is then the same for every distance beyond some band B: the comparison
// is false, the ramp saturated. Exact nearest-surface queries, the most
// expensive stage of the engine (thesis chapters 7-8), are only needed
// within B of the surface; beyond it any distance beyond B gives the same
// bytes.
//
// The compiler proves this by abstract interpretation of @Volume (and the
// helpers it calls): each value is independent of distance, an affine
// function a d + b of it (or |a d + b|) with uniform-only a and b, a
// function of d that is constant beyond a set of thresholds (comparisons
// and clamps of an affine value against uniform-only limits), or anything
// else. Control flow joins the conditions it depends on; a condition of
// comparisons knows its value beyond its thresholds, so what it rules out
// there (a @nearest read under `abs(distance(p)) <= depth`) does not count
// beyond them. If the returned composition (and every loop condition,
// since loops may exhaust their budget) is independent of distance or
// constant beyond thresholds, the reflection lists the thresholds as
// expressions over uniforms; B, the deepest of them, is evaluated when
// uniforms are bound. A result built from comparisons alone is also
// constant between its thresholds: in the shell between the surface and
// the first one, any distance there will do, and a query may stop at the
// first surface point it finds that near. Anything the analysis cannot
// follow (distance() of another point than the voxel centre, @nearest
// reads outside such a condition, ramps with a voxel-dependent limit,
// min/max of a distance) makes the band unbounded, and queries stay exact
// everywhere.
#include <cstdint>
#include <optional>
#include <span>

#include <nlohmann/json.hpp>

#include "core/openfl/ast.h"

namespace openfab::openfl {

// Reflection's "distance_band": null when unbounded, else {"thresholds":
// [expression, ...], "steps": bool}, each expression a tree of
// {"const": x}, {"uniform": name} and {"op": neg|add|sub|mul|div|abs|min|max,
// "args": [...]}. An empty list means the result does not depend on
// distance at all; "steps" that it depends on it only through comparisons,
// so it is constant between thresholds too.
nlohmann::json distanceBand(const FabletDecl& fablet);

// What the volume phase needs of distances, in mm, for the voxels it runs
// on (inside the object, d <= 0).
struct DistanceNeeds {
  // B: the result is the same for every d < -B.
  double band = 0;
  // For step results: the result is the same for every d in
  // (-firstStep, 0) (0 when there is no such interval).
  double firstStep = 0;
};

// The needs for the bound uniform buffer (`uniforms`, packed as
// reflection says); nullopt when unbounded or not finite.
std::optional<DistanceNeeds> evaluateDistanceBand(const nlohmann::json& reflection,
                                                  std::span<const std::uint8_t> uniforms);

}  // namespace openfab::openfl
