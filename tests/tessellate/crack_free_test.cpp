// Tessellating a real closed mesh patch by patch, each on its own as the
// engine streams them, must give a closed micro mesh: every shared point
// comes out bit-identical on both sides, before and after a displacement
// that depends on the point's position, normal and uv. Micro edges stay
// close to the target size and the micro mesh covers the base surface.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include <glm/geometric.hpp>

#include "core/geometry/mesh_reader.h"
#include "core/tessellate/micro_patch.h"

namespace openfab::tessellate {
namespace {

const std::string kSamples = OPENFAB_SAMPLES;

using Key = std::tuple<double, double, double>;

struct MicroMesh {
  std::map<Key, std::uint32_t> ids;  // welded by exact position
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  double area = 0, longestEdge = 0;
  std::size_t triangles = 0;
};

// Tessellates every patch of the mesh on its own and welds the micro
// vertices whose (displaced) positions are bit-identical.
template <class Displace>
MicroMesh tessellateAll(const SurfaceFrames& frames, double microEdge, Displace displace) {
  MicroMesh out;
  std::vector<Patch> patches;
  MicroPatterns patterns;
  MicroPatch micro;
  for (std::uint32_t t = 0; t < frames.triangleCount(); ++t) {
    patches.clear();
    splitTriangle(frames, t, 32 * microEdge, patches);
    for (const Patch& p : patches) {
      tessellatePatch(frames, p, microEdge, patterns, micro);
      std::vector<std::uint32_t> id(micro.points.size());
      std::vector<glm::dvec3> at(micro.points.size());
      for (std::size_t k = 0; k < micro.points.size(); ++k) {
        at[k] = frames.position(micro.points[k]) + displace(micro.points[k]);
        id[k] = out.ids.emplace(Key{at[k].x, at[k].y, at[k].z}, std::uint32_t(out.ids.size())).first->second;
      }
      for (const auto& tri : micro.triangles) {
        ++out.triangles;
        out.area += 0.5 * glm::length(glm::cross(at[tri[1]] - at[tri[0]], at[tri[2]] - at[tri[0]]));
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t a = id[tri[k]], b = id[tri[(k + 1) % 3]];
          ++out.edges[{std::min(a, b), std::max(a, b)}];
          out.longestEdge = std::max(out.longestEdge, glm::length(at[tri[k]] - at[tri[(k + 1) % 3]]));
        }
      }
    }
  }
  return out;
}

int edgesNotSharedByTwo(const MicroMesh& m) {
  int bad = 0;
  for (const auto& [e, count] : m.edges) bad += count != 2;
  return bad;
}

SurfaceFrames placed(const geometry::TriangleMesh& mesh, double scale) {
  std::vector<glm::dvec3> p(mesh.positions.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = mesh.positions[i] * scale;
  return SurfaceFrames(mesh, std::move(p));
}

double baseArea(const SurfaceFrames& f) {
  double a = 0;
  for (std::uint32_t t = 0; t < f.triangleCount(); ++t)
    a += 0.5 * glm::length(glm::cross(f.corner(t, 1) - f.corner(t, 0), f.corner(t, 2) - f.corner(t, 0)));
  return a;
}

TEST(CrackFree, BunnyPatchesMeetVertexForVertex) {
  const auto mesh = geometry::readMeshFile(kSamples + "/meshes/bunny-closed-6k.obj");
  // Bunny about 50 mm tall, 0.2 mm micropolygons: most triangles are cut
  // into several patches, so both patch seams and triangle seams are tested.
  const double height = mesh.bounds().size().y;
  const SurfaceFrames frames = placed(mesh, 50.0 / height);
  const MicroMesh flat = tessellateAll(frames, 0.2, [](const SurfacePoint&) { return glm::dvec3(0); });
  EXPECT_GT(flat.triangles, 20 * mesh.triangles.size());
  EXPECT_EQ(edgesNotSharedByTwo(flat), 0);
  EXPECT_NEAR(flat.area, baseArea(frames), 1e-9 * baseArea(frames));
  // Grid edges keep to the target; the strips that stitch a patch's edges
  // to its grid stay within twice it (the engine asks for half a voxel).
  EXPECT_LE(flat.longestEdge, 0.2 * 2.0);

  // A displacement that varies with everything a surface phase reads.
  const MicroMesh bumpy = tessellateAll(frames, 0.2, [&](const SurfacePoint& p) {
    const glm::dvec3 x = frames.position(p);
    return glm::dvec3(frames.normal(p)) * (0.5 + 0.4 * std::sin(x.x) * std::cos(2 * x.y) + 0.1 * p.weights[0]);
  });
  EXPECT_EQ(bumpy.triangles, flat.triangles);
  EXPECT_EQ(bumpy.ids.size(), flat.ids.size());  // no shared point split in two
  EXPECT_EQ(edgesNotSharedByTwo(bumpy), 0);
}

TEST(CrackFree, SharpCreasesAndTextureSeamsStayClosed) {
  // The fandisk has sharp feature edges (corner normals differ across
  // them); the spot mesh has uv seams. Displacing along each side's own
  // normal or by its own uv would open them; owners keep them shut.
  for (const char* name : {"fandisk.obj", "spot.obj", "articulated-butterfly.stl"}) {
    SCOPED_TRACE(name);
    const auto mesh = geometry::readMeshFile(kSamples + "/meshes/" + name);
    const SurfaceFrames frames = placed(mesh, 30.0 / mesh.bounds().size().y);
    const geometry::CornerAttribute* uv = mesh.findAttribute("uv");
    const MicroMesh m = tessellateAll(frames, 0.25, [&](const SurfacePoint& p) {
      double u = 0;
      if (uv)
        for (int c = 0; c < 3; ++c) u += p.weights[c] * std::bit_cast<float>(uv->corner(p.triangle, c)[0]);
      return glm::dvec3(frames.normal(p)) * (0.3 + 0.2 * u);
    });
    EXPECT_EQ(edgesNotSharedByTwo(m), 0);
  }
}

}  // namespace
}  // namespace openfab::tessellate
