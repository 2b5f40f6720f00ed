#pragma once
// The growing mesh of one material, kept on disk while slabs stream by: two
// append-only files (lattice points, triangles) in the exporter's work
// folder. Memory stays bounded by a slab during the print; the whole mesh is
// read back only once, when the mesh files are written. The files also make
// the mesh resumable: a journal entry records their lengths after each
// slab, and resume() cuts off whatever a crash left after that.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

#include "core/export/slab_contour.h"

namespace openfab::exporter {

class MeshSpool {
 public:
  MeshSpool(std::filesystem::path pointsPath, std::filesystem::path trianglesPath);
  ~MeshSpool();
  MeshSpool(const MeshSpool&) = delete;
  MeshSpool& operator=(const MeshSpool&) = delete;

  // Starts empty, or (resume) keeps the first `points` / `triangles`
  // records of existing files.
  void start();
  void resume(std::uint64_t points, std::uint64_t triangles);

  void append(std::span<const LatticePoint> points, std::span<const std::array<std::uint32_t, 3>> triangles);
  // Makes everything appended so far durable (before the journal says so).
  void sync();

  std::uint64_t pointCount() const { return points_; }
  std::uint64_t triangleCount() const { return triangles_; }

  // Reads the spooled mesh back in chunks, in order.
  void forEachPoint(const std::function<void(std::span<const LatticePoint>)>& visit) const;
  void forEachTriangle(const std::function<void(std::span<const std::array<std::uint32_t, 3>>)>& visit) const;
  void removeFiles();

 private:
  void open(bool truncate);
  void close();
  std::filesystem::path pointsPath_, trianglesPath_;
  int pointsFd_ = -1, trianglesFd_ = -1;
  std::uint64_t points_ = 0, triangles_ = 0;
};

}  // namespace openfab::exporter
