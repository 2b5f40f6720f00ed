#include "core/voxel/fixed_mesh.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace openfab::voxel {

FixedTriangle FixedMesh::unsnapped(const glm::i32vec3& a, const glm::i32vec3& b, const glm::i32vec3& c) {
  FixedTriangle t{};
  const glm::i32vec3* v[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    t.x[i] = v[i]->x;
    t.y[i] = v[i]->y;
    t.z[i] = v[i]->z;
  }
  return t;
}

namespace {

template <class Vertex>
int lastLayerOf(const std::array<std::uint16_t, 3>& t, Vertex vertex) {
  return static_cast<int>(lastCentreAtOrBelow(std::max({vertex(t[0]).z, vertex(t[1]).z, vertex(t[2]).z})));
}

}  // namespace

FixedMesh::FixedMesh(const std::vector<glm::dvec3>& positions, std::size_t first, std::size_t count,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles, const VoxelFrame& frame) {
  if (count > kMaxVertices) throw std::length_error("FixedMesh: more than 65536 vertices");
  std::vector<glm::i32vec3> vertices(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec3& p = positions[first + i];
    vertices[i] = {static_cast<std::int32_t>(frame.toFixed(p.x, 0)), static_cast<std::int32_t>(frame.toFixed(p.y, 1)),
                   static_cast<std::int32_t>(frame.toFixed(p.z, 2))};
  }
  firstLayer_ = std::numeric_limits<int>::max();
  lastLayer_ = std::numeric_limits<int>::min();
  for (const auto& tri : triangles) {
    Triangle corners{std::uint16_t(tri[0]), std::uint16_t(tri[1]), std::uint16_t(tri[2])};
    const auto made = FixedTriangle::fromSnapped(unsnapped(vertices[corners[0]], vertices[corners[1]], vertices[corners[2]]));
    if (!made) continue;
    // fromSnapped swaps the last two corners to orient it; they differ, or
    // it would have been dropped.
    if (made->y[1] != vertices[corners[1]].y || made->z[1] != vertices[corners[1]].z || made->x[1] != vertices[corners[1]].x)
      std::swap(corners[1], corners[2]);
    triangles_.push_back(corners);
    firstLayer_ = std::min(firstLayer_, made->firstLayer);
    lastLayer_ = std::max(lastLayer_, made->lastLayer);
  }
  if (triangles_.empty()) firstLayer_ = 0, lastLayer_ = -1;
  sortByLastLayer(vertices);
  // Most micro triangles of a flat region cut no layer centre; keep only
  // the vertices of those kept.
  keepUsed(vertices);
}

void FixedMesh::sortByLastLayer(std::span<const glm::i32vec3> vertices) {
  // Counting sort: a patch spans a few dozen layers.
  std::vector<int> key(triangles_.size());
  for (std::size_t i = 0; i < key.size(); ++i)
    key[i] = lastLayerOf(triangles_[i], [&](std::uint16_t v) { return vertices[v]; }) - firstLayer_;
  std::vector<std::uint32_t> start(std::size_t(std::max(lastLayer_ - firstLayer_, 0)) + 2, 0);
  for (const int k : key) ++start[std::size_t(k) + 1];
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<Triangle> sorted(triangles_.size());
  for (std::size_t i = 0; i < key.size(); ++i) sorted[start[std::size_t(key[i])]++] = triangles_[i];
  triangles_ = std::move(sorted);
}

void FixedMesh::keepUsed(std::span<const glm::i32vec3> vertices) {
  constexpr std::uint32_t kUnused = ~0u;
  std::vector<std::uint32_t> renumber(vertices.size(), kUnused);
  std::vector<glm::i32vec3> kept;
  glm::i32vec3 lo(std::numeric_limits<std::int32_t>::max()), hi(std::numeric_limits<std::int32_t>::min());
  for (auto& tri : triangles_)
    for (std::uint16_t& v : tri) {
      if (renumber[v] == kUnused) {
        renumber[v] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(vertices[v]);
        lo = glm::min(lo, vertices[v]);
        hi = glm::max(hi, vertices[v]);
      }
      v = static_cast<std::uint16_t>(renumber[v]);
    }
  near_.clear();
  far_.clear();
  origin_ = glm::i32vec3(0);
  constexpr std::int64_t kNear = std::numeric_limits<std::uint16_t>::max();
  if (kept.empty() || (std::int64_t(hi.x) - lo.x <= kNear && std::int64_t(hi.y) - lo.y <= kNear &&
                       std::int64_t(hi.z) - lo.z <= kNear)) {
    origin_ = kept.empty() ? glm::i32vec3(0) : lo;
    near_.resize(kept.size());
    for (std::size_t i = 0; i < kept.size(); ++i) near_[i] = glm::u16vec3(kept[i] - lo);
  } else {
    far_ = std::move(kept);
  }
  near_.shrink_to_fit();
  far_.shrink_to_fit();
  triangles_.shrink_to_fit();
}

void FixedMesh::dropBelow(int layer) {
  const auto vertex = [&](std::uint16_t v) { return this->vertex(v); };
  const auto passed = std::partition_point(triangles_.begin(), triangles_.end(),
                                           [&](const Triangle& t) { return lastLayerOf(t, vertex) < layer; });
  const std::size_t n = std::size_t(passed - triangles_.begin());
  if (4 * n < triangles_.size() || n == 0) return;
  triangles_.erase(triangles_.begin(), passed);
  if (triangles_.empty()) {
    *this = FixedMesh();
    return;
  }
  std::vector<glm::i32vec3> vertices(vertexCount());
  for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = this->vertex(i);
  keepUsed(vertices);
}

FixedTriangle FixedMesh::triangle(std::size_t i) const {
  const auto& t = triangles_[i];
  return *FixedTriangle::fromSnapped(unsnapped(vertex(t[0]), vertex(t[1]), vertex(t[2])));
}

std::size_t FixedMesh::bytes() const {
  return near_.capacity() * sizeof(near_[0]) + far_.capacity() * sizeof(far_[0]) +
         triangles_.capacity() * sizeof(triangles_[0]);
}

}  // namespace openfab::voxel
