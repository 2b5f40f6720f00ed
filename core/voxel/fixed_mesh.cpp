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

FixedMesh::FixedMesh(const std::vector<glm::dvec3>& positions, std::size_t first, std::size_t count,
                     const std::vector<std::array<std::uint32_t, 3>>& triangles, const VoxelFrame& frame) {
  if (count > kMaxVertices) throw std::length_error("FixedMesh: more than 65536 vertices");
  vertices_.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::dvec3& p = positions[first + i];
    vertices_[i] = {static_cast<std::int32_t>(frame.toFixed(p.x, 0)), static_cast<std::int32_t>(frame.toFixed(p.y, 1)),
                    static_cast<std::int32_t>(frame.toFixed(p.z, 2))};
  }
  firstLayer_ = std::numeric_limits<int>::max();
  lastLayer_ = std::numeric_limits<int>::min();
  for (const auto& tri : triangles) {
    std::array<std::uint16_t, 3> corners{std::uint16_t(tri[0]), std::uint16_t(tri[1]), std::uint16_t(tri[2])};
    const auto made = FixedTriangle::fromSnapped(unsnapped(vertices_[corners[0]], vertices_[corners[1]], vertices_[corners[2]]));
    if (!made) continue;
    // fromSnapped swaps the last two corners to orient it; they differ, or
    // it would have been dropped.
    if (made->y[1] != vertices_[corners[1]].y || made->z[1] != vertices_[corners[1]].z || made->x[1] != vertices_[corners[1]].x)
      std::swap(corners[1], corners[2]);
    triangles_.push_back(corners);
    firstLayer_ = std::min(firstLayer_, made->firstLayer);
    lastLayer_ = std::max(lastLayer_, made->lastLayer);
  }
  if (triangles_.empty()) firstLayer_ = 0, lastLayer_ = -1;
  sortByLastLayer();
  // Most micro triangles of a flat region cut no layer centre; keep only
  // the vertices of those kept.
  dropUnusedVertices();
}

int FixedMesh::lastLayerOf(const std::array<std::uint16_t, 3>& t) const {
  return static_cast<int>(lastCentreAtOrBelow(std::max({vertices_[t[0]].z, vertices_[t[1]].z, vertices_[t[2]].z})));
}

void FixedMesh::sortByLastLayer() {
  // Counting sort: a patch spans a few dozen layers.
  std::vector<int> key(triangles_.size());
  for (std::size_t i = 0; i < key.size(); ++i) key[i] = lastLayerOf(triangles_[i]) - firstLayer_;
  std::vector<std::uint32_t> start(std::size_t(std::max(lastLayer_ - firstLayer_, 0)) + 2, 0);
  for (const int k : key) ++start[std::size_t(k) + 1];
  for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<std::array<std::uint16_t, 3>> sorted(triangles_.size());
  for (std::size_t i = 0; i < key.size(); ++i) sorted[start[std::size_t(key[i])]++] = triangles_[i];
  triangles_ = std::move(sorted);
}

void FixedMesh::dropUnusedVertices() {
  constexpr std::uint32_t kUnused = ~0u;
  std::vector<std::uint32_t> renumber(vertices_.size(), kUnused);
  std::vector<glm::i32vec3> kept;
  for (auto& tri : triangles_)
    for (std::uint16_t& v : tri) {
      if (renumber[v] == kUnused) {
        renumber[v] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(vertices_[v]);
      }
      v = static_cast<std::uint16_t>(renumber[v]);
    }
  vertices_ = std::move(kept);
  vertices_.shrink_to_fit();
  triangles_.shrink_to_fit();
}

void FixedMesh::dropBelow(int layer) {
  const auto passed = std::partition_point(triangles_.begin(), triangles_.end(),
                                           [&](const auto& t) { return lastLayerOf(t) < layer; });
  const std::size_t n = std::size_t(passed - triangles_.begin());
  if (4 * n < triangles_.size() || n == 0) return;
  triangles_.erase(triangles_.begin(), passed);
  if (triangles_.empty()) {
    *this = FixedMesh();
    return;
  }
  dropUnusedVertices();
}

FixedTriangle FixedMesh::triangle(std::size_t i) const {
  const auto& t = triangles_[i];
  return *FixedTriangle::fromSnapped(unsnapped(vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]));
}

std::size_t FixedMesh::bytes() const {
  return vertices_.capacity() * sizeof(vertices_[0]) + triangles_.capacity() * sizeof(triangles_[0]);
}

}  // namespace openfab::voxel
