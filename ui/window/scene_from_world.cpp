#include "ui/window/scene_from_world.h"

#include <glm/mat4x4.hpp>

namespace openfab::ui {
namespace {

std::array<std::uint8_t, 3> objectColor(const world::FabWorld& world, const world::Object& o) {
  std::optional<int> id = o.materialId;
  if (!id && o.fablet)
    for (const auto& [name, value] : o.fablet->uniforms.items())
      if (value.is_number_integer() && world.findMaterial(value.get<int>())) {
        id = value.get<int>();
        break;
      }
  if (id)
    if (const world::Material* m = world.findMaterial(*id)) return {m->color.r, m->color.g, m->color.b};
  const world::Shape& shape = world.shapes[o.shape];
  if (shape.mesh && !shape.mesh->fileMaterials.empty()) return shape.mesh->fileMaterials.front().color;
  return {190, 190, 195};
}

}  // namespace

std::vector<SceneMesh> sceneMeshes(const world::FabWorld& world) {
  std::vector<SceneMesh> meshes;
  for (const world::Object& o : world.objects) {
    if (o.shape < 0 || o.shape >= int(world.shapes.size()) || !world.shapes[o.shape].mesh) continue;
    const geometry::TriangleMesh& mesh = *world.shapes[o.shape].mesh;
    SceneMesh scene;
    scene.name = o.name;
    scene.rgb = objectColor(world, o);
    scene.positions.reserve(mesh.positions.size() * 3);
    for (const glm::dvec3& p : mesh.positions) {
      const glm::dvec4 q = o.transform * glm::dvec4(p, 1.0);
      scene.positions.insert(scene.positions.end(), {float(q.x), float(q.y), float(q.z)});
    }
    scene.triangles.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) scene.triangles.insert(scene.triangles.end(), t.begin(), t.end());
    meshes.push_back(std::move(scene));
  }
  return meshes;
}

}  // namespace openfab::ui
