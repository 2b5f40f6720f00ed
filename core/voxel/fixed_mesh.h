#pragma once
// A small mesh snapped to the fixed-point voxel lattice: shared vertices
// and index triples, a quarter of the memory of the same triangles as
// FixedTriangle (about 12 bytes a triangle instead of 44). Vertices are
// 16-bit offsets from the mesh's lowest corner when it spans at most 256
// voxels along each axis (a patch does, but for huge displacements), and
// 32-bit coordinates otherwise. Displaced surfaces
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

#include <glm/gtc/type_precision.hpp>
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
  glm::i32vec3 vertex(std::size_t i) const { return far_.empty() ? origin_ + glm::i32vec3(near_[i]) : far_[i]; }
  std::size_t vertexCount() const { return far_.empty() ? near_.size() : far_.size(); }
  std::span<const std::array<std::uint16_t, 3>> triangles() const { return triangles_; }
  // The corners as a FixedTriangle, without its layers.
  static FixedTriangle unsnapped(const glm::i32vec3& a, const glm::i32vec3& b, const glm::i32vec3& c);
  // The layers whose centres its triangles cut (firstLayer > lastLayer
  // when it has none).
  int firstLayer() const { return firstLayer_; }
  int lastLayer() const { return lastLayer_; }
  std::size_t bytes() const;

 private:
  using Triangle = std::array<std::uint16_t, 3>;
  void sortByLastLayer(std::span<const glm::i32vec3> vertices);  // stable
  // Keeps the vertices the triangles use, renumbered in order of use.
  void keepUsed(std::span<const glm::i32vec3> vertices);

  glm::i32vec3 origin_{0};
  std::vector<glm::u16vec3> near_;  // offsets from origin_, or
  std::vector<glm::i32vec3> far_;   // coordinates
  std::vector<Triangle> triangles_;
  int firstLayer_ = 0, lastLayer_ = -1;
};

}  // namespace openfab::voxel
