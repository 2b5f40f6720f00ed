#pragma once
// A small mesh snapped to the fixed-point voxel lattice: shared vertices
// and index triples, a quarter of the memory of the same triangles as
// FixedTriangle (12 bytes a triangle instead of 44). Displaced surfaces
// keep their micro geometry this way while the stream passes it, since a
// band of layers through a flat part can cut millions of micro triangles.
//
// Triangles are kept as FixedTriangle::make would keep them: oriented
// counter-clockwise in (y, z), without those edge-on from x or spanning no
// layer centre, so voxelizing either form gives the same crossings. They
// are in order of their last layer, so a stream can drop the ones it has
// passed (dropBelow).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "core/voxel/fixed_triangle.h"
#include "core/voxel/voxel_frame.h"

namespace openfab::voxel {

class FixedMesh {
 public:
  // A mesh holds at most this many vertices (a displaced patch holds a
  // few hundred).
  static constexpr std::size_t kMaxVertices = 65536;

  // Snaps `positions` (mm) and keeps the triangles of `triangles` (index
  // triples into it) that FixedTriangle::make would keep. Throws
  // std::length_error beyond kMaxVertices.
  FixedMesh(const std::vector<glm::dvec3>& positions, std::size_t first, std::size_t count,
            const std::vector<std::array<std::uint32_t, 3>>& triangles, const VoxelFrame& frame);
  FixedMesh() = default;

  std::size_t size() const { return triangles_.size(); }
  // Drops the triangles that cut no layer from `layer` up, and the vertices
  // only they use, once they are a quarter of the mesh: a patch that the
  // stream passes in many bands is copied a few times, not every band.
  void dropBelow(int layer);

  // Triangle i, as FixedTriangle::make makes it.
  FixedTriangle triangle(std::size_t i) const;
  std::span<const glm::i32vec3> vertices() const { return vertices_; }
  std::span<const std::array<std::uint16_t, 3>> triangles() const { return triangles_; }
  // The corners as a FixedTriangle, without its layers.
  static FixedTriangle unsnapped(const glm::i32vec3& a, const glm::i32vec3& b, const glm::i32vec3& c);
  // The layers whose centres its triangles cut (firstLayer > lastLayer
  // when it has none).
  int firstLayer() const { return firstLayer_; }
  int lastLayer() const { return lastLayer_; }
  std::size_t bytes() const;

 private:
  int lastLayerOf(const std::array<std::uint16_t, 3>& triangle) const;
  void sortByLastLayer();  // stable
  // Keeps only the vertices the triangles use, renumbered in order of use.
  void dropUnusedVertices();

  std::vector<glm::i32vec3> vertices_;
  std::vector<std::array<std::uint16_t, 3>> triangles_;
  int firstLayer_ = 0, lastLayer_ = -1;
};

}  // namespace openfab::voxel
