#include "core/world/fab_world.h"

#include <cmath>
#include <set>

#include "core/common/error.h"

namespace openfab::world {
namespace {

// Printers the engine can address: 2^20 voxels per axis keeps fixed-point
// voxelization exact in 64-bit arithmetic (see core/voxel).
constexpr double kMaxVoxelsPerAxis = 1 << 20;

std::string label(const FabWorld& w) { return w.file.empty() ? std::string("fab world") : w.file.string(); }

std::string objectWhere(const FabWorld& w, const Object& o) { return label(w) + ": object '" + o.name + "'"; }

}  // namespace

int FabWorld::addMaterial(int id, std::string name, Rgb color) {
  printer.materials.push_back({id, std::move(name), color});
  return static_cast<int>(printer.materials.size()) - 1;
}

int FabWorld::addShape(std::string name, geometry::TriangleMesh mesh, std::filesystem::path path) {
  Shape s;
  s.name = std::move(name);
  s.path = std::move(path);
  s.report = geometry::checkMesh(mesh);
  s.mesh = std::make_shared<const geometry::TriangleMesh>(std::move(mesh));
  shapes.push_back(std::move(s));
  return static_cast<int>(shapes.size()) - 1;
}

int FabWorld::addObject(Object object) {
  objects.push_back(std::move(object));
  return static_cast<int>(objects.size()) - 1;
}

std::vector<glm::dvec3> FabWorld::placedPositions(const Object& object) const {
  const auto& positions = shapes[object.shape].mesh->positions;
  std::vector<glm::dvec3> out(positions.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::dvec3(object.transform * glm::dvec4(positions[i], 1.0));
  return out;
}

int FabWorld::findShape(const std::string& name) const {
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].name == name) return static_cast<int>(i);
  return -1;
}

const Material* FabWorld::findMaterial(int id) const {
  const int slot = printer.slotOf(id);
  return slot ? &printer.material(slot) : nullptr;
}

void FabWorld::validate() const {
  const std::string where = label(*this) + ": printer";
  const Printer& p = printer;
  auto positive = [&](double v, const char* field) {
    if (!(v > 0) || !std::isfinite(v))
      throw InputError(where, std::string("field '") + field + "' must be a positive number, got " + std::to_string(v));
  };
  positive(p.dpiX, "resolution_dpi[0]");
  positive(p.dpiY, "resolution_dpi[1]");
  positive(p.layerThicknessMm, "layer_thickness_mm");
  for (int a = 0; a < 3; ++a) {
    positive(p.buildVolumeMm[a], "build_volume_mm");
    if (p.buildVolumeMm[a] / p.voxelSizeMm(a) > kMaxVoxelsPerAxis)
      throw InputError(where, "build volume of " + std::to_string(p.buildVolumeMm[a]) + " mm along " +
                                  "xyz"[a] + " is more than 2^20 voxels at this resolution");
  }
  if (p.materials.empty()) throw InputError(where, "field 'materials': at least one material is required");
  if (p.materials.size() > 64)
    throw InputError(where, "field 'materials': at most 64 materials, got " + std::to_string(p.materials.size()));
  std::set<int> ids;
  for (const auto& m : p.materials)
    if (!ids.insert(m.id).second)
      throw InputError(where, "field 'materials': material id " + std::to_string(m.id) + " is used twice");
  if (p.supportMaterialId && !findMaterial(*p.supportMaterialId))
    throw InputError(where, "field 'support_material': unknown material id " + std::to_string(*p.supportMaterialId));

  std::set<std::string> names;
  for (const auto& o : objects) {
    const std::string ow = objectWhere(*this, o);
    if (!names.insert(o.name).second) throw InputError(ow, "object name is used twice");
    if (o.shape < 0 || o.shape >= static_cast<int>(shapes.size()))
      throw InputError(ow, "field 'shape': unknown shape");
    const Shape& shape = shapes[o.shape];
    const bool fileMaterials = !shape.mesh->fileMaterials.empty();
    if (o.graded)
      for (int id : {o.graded->softMaterialId, o.graded->hardMaterialId})
        if (!findMaterial(id)) throw InputError(ow, "field 'graded': unknown material id " + std::to_string(id));
    if (!o.materialId && !o.fablet && !o.graded && !(fileMaterials && !o.fileMaterialMap.empty()))
      throw InputError(ow, fileMaterials ? "needs 'material', 'fablet' or 'material_map' (its 3MF has base materials)"
                                         : "needs a 'material', 'graded' or a 'fablet'");
    if (o.materialId && !findMaterial(*o.materialId))
      throw InputError(ow, "field 'material': unknown material id " + std::to_string(*o.materialId));
    for (const auto& [name, id] : o.fileMaterialMap)
      if (!findMaterial(id))
        throw InputError(ow, "field 'material_map': '" + name + "' maps to unknown material id " + std::to_string(id));
    if (!o.materialId && !o.fablet && !o.graded)
      for (const auto& fm : shape.mesh->fileMaterials)
        if (!o.fileMaterialMap.count(fm.name))
          throw InputError(ow, "field 'material_map': no printer material for 3MF base material '" + fm.name + "'");
    // Bounds after the transform must fit the build volume.
    geometry::Box3 box;
    for (const auto& q : placedPositions(o)) box.extend(q);
    for (int a = 0; a < 3; ++a) {
      const double eps = 1e-9 * p.buildVolumeMm[a];
      if (box.lo[a] < -eps || box.hi[a] > p.buildVolumeMm[a] + eps) {
        char buf[256];
        std::snprintf(buf, sizeof buf, "outside the build volume along %c: spans %.3f..%.3f mm, volume is 0..%.3f mm",
                      "xyz"[a], box.lo[a], box.hi[a], p.buildVolumeMm[a]);
        throw InputError(ow, buf);
      }
    }
  }
  if (render.tiles) {
    const std::string tw = label(*this) + ": render.tiles";
    for (auto [id, field] : {std::pair{render.tiles->softMaterialId, "soft"}, {render.tiles->hardMaterialId, "hard"}})
      if (!findMaterial(id)) throw InputError(tw, std::string("field '") + field + "': unknown material id " + std::to_string(id));
    if (render.tiles->softMaterialId == render.tiles->hardMaterialId)
      throw InputError(tw, "fields 'soft' and 'hard' name the same material");
  }
}

}  // namespace openfab::world
