#pragma once
// Test support: worlds built in code with the C++ API, procedural meshes
// with known volumes, and a sink that keeps slices in memory.
#include <cmath>
#include <map>
#include <vector>

#include "core/engine/render.h"
#include "core/output/slice_sink.h"
#include "core/world/fab_world.h"
#include "core/world/transform.h"

namespace openfab::testing {

// Axis-aligned box [lo, hi] (mm), outward winding.
inline geometry::TriangleMesh boxMesh(glm::dvec3 lo, glm::dvec3 hi) {
  geometry::TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[1]), std::uint32_t(f[2])});
    m.triangles.push_back({std::uint32_t(f[0]), std::uint32_t(f[2]), std::uint32_t(f[3])});
  }
  return m;
}

// UV sphere with `n` segments; its own mesh volume is exact via enclosedVolume.
inline geometry::TriangleMesh sphereMesh(glm::dvec3 c, double r, int n) {
  geometry::TriangleMesh m;
  const int rings = n / 2;
  m.positions.push_back(c + glm::dvec3(0, 0, -r));
  for (int i = 1; i < rings; ++i) {
    const double t = M_PI * i / rings - M_PI / 2;
    for (int j = 0; j < n; ++j) {
      const double p = 2 * M_PI * j / n;
      m.positions.push_back(c + r * glm::dvec3(std::cos(t) * std::cos(p), std::cos(t) * std::sin(p), std::sin(t)));
    }
  }
  m.positions.push_back(c + glm::dvec3(0, 0, r));
  const auto top = std::uint32_t(m.positions.size() - 1);
  auto at = [&](int ring, int j) { return std::uint32_t(1 + (ring - 1) * n + (j % n)); };
  for (int j = 0; j < n; ++j) m.triangles.push_back({0, at(1, j + 1), at(1, j)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    }
  for (int j = 0; j < n; ++j) m.triangles.push_back({at(rings - 1, j), at(rings - 1, j + 1), top});
  return m;
}

inline world::FabWorld emptyWorld(double dpi, double layerMm, glm::dvec3 volume) {
  world::FabWorld w;
  w.printer.dpiX = w.printer.dpiY = dpi;
  w.printer.layerThicknessMm = layerMm;
  w.printer.buildVolumeMm = {volume.x, volume.y, volume.z};
  w.addMaterial(1, "a", {255, 0, 0});
  w.addMaterial(2, "b", {0, 255, 0});
  w.addMaterial(3, "c", {0, 0, 255});
  return w;
}

inline void addObject(world::FabWorld& w, const std::string& name, geometry::TriangleMesh mesh, int material,
                      int priority = 0) {
  const int shape = w.addShape(name, std::move(mesh));
  world::Object o;
  o.name = name;
  o.shape = shape;
  o.materialId = material;
  o.priority = priority;
  w.addObject(o);
}

// Keeps every slice; counts voxels per palette slot.
class MemorySink final : public output::SliceSink {
 public:
  void begin(const output::PrintInfo& info) override { info_ = info; }
  void consume(std::span<const output::Slice> slices) override {
    if (!slices.empty()) slabs_.push_back({slices.front().layer, static_cast<int>(slices.size())});
    for (const auto& s : slices) {
      layers_[s.layer].assign(s.slots.begin(), s.slots.end());
      for (auto v : s.slots) ++counts_[v];
    }
  }
  void finish(const output::RenderStats& stats) override { stats_ = stats; }

  std::int64_t count(int slot) const { return counts_.count(slot) ? counts_.at(slot) : 0; }
  const output::PrintInfo& info() const { return info_; }
  const std::map<int, std::vector<std::uint8_t>>& layers() const { return layers_; }
  // Each slab the engine streamed: its first layer and its layer count.
  const std::vector<std::pair<int, int>>& slabs() const { return slabs_; }
  // Slot of build-volume voxel (i, j, k), 0 outside the slices.
  int at(int i, int j, int k) const {
    const int x = i - int(info_.originVoxel[0]), y = j - int(info_.originVoxel[1]);
    auto it = layers_.find(k);
    if (it == layers_.end() || x < 0 || y < 0 || x >= info_.width || y >= info_.height) return 0;
    return it->second[std::size_t(y) * info_.width + x];
  }

 private:
  output::PrintInfo info_;
  output::RenderStats stats_;
  std::map<int, std::vector<std::uint8_t>> layers_;
  std::map<int, std::int64_t> counts_;
  std::vector<std::pair<int, int>> slabs_;
};

inline double voxelVolumeMm3(const world::Printer& p) { return p.voxelSizeMm(0) * p.voxelSizeMm(1) * p.voxelSizeMm(2); }

}  // namespace openfab::testing
