// One 3MF with a base material group and one mesh object per material,
// through lib3mf 1.8's C interface.
#include <lib3mf/Model/COM/NMR_DLLInterfaces.h>

#include <memory>

#include "core/common/error.h"
#include "core/export/export_limits.h"
#include "core/export/mesh_files.h"
#include "core/export/staged_file.h"

namespace openfab::exporter {
namespace {

using namespace NMR;

struct Releaser {
  void operator()(PLib3MFBase* p) const { lib3mf_release(p); }
};
using Handle = std::unique_ptr<PLib3MFBase, Releaser>;

class ThreeMfBuilder {
 public:
  explicit ThreeMfBuilder(std::filesystem::path path) : path_(std::move(path)) {
    PLib3MFModel* model = nullptr;
    check(lib3mf_createmodel(&model), nullptr, "cannot create 3MF model");
    model_.reset(model);
    check(lib3mf_model_setunit(model, MODELUNIT_MILLIMETER), model, "cannot set unit");
    PLib3MFModelBaseMaterial* group = nullptr;
    check(lib3mf_model_addbasematerialgroup(model, &group), model, "cannot add base materials");
    group_.reset(group);
    check(lib3mf_basematerial_getresourceid(group, &groupId_), group, "cannot read resource id");
  }

  void addMesh(const MaterialMesh& mesh, const LatticeFrame& frame) {
    DWORD materialIndex = 0;
    const auto& c = mesh.material.color;
    check(lib3mf_basematerial_addmaterialutf8(group_.get(), mesh.material.name.c_str(), c.r, c.g, c.b,
                                              &materialIndex),
          group_.get(), "cannot add base material");
    const MillimetreMesh loaded = loadMesh(*mesh.spool, frame);
    std::vector<MODELMESHVERTEX> vertices;
    vertices.reserve(loaded.positions.size());
    for (const auto& p : loaded.positions) vertices.push_back({{p[0], p[1], p[2]}});
    std::vector<MODELMESHTRIANGLE> triangles;
    triangles.reserve(loaded.triangles.size());
    for (const auto& t : loaded.triangles) triangles.push_back({{t[0], t[1], t[2]}});

    PLib3MFModelMeshObject* object = nullptr;
    check(lib3mf_model_addmeshobject(model_.get(), &object), model_.get(), "cannot add mesh object");
    Handle objectHandle(object);
    check(lib3mf_object_setnameutf8(object, mesh.material.name.c_str()), object, "cannot name object");
    check(lib3mf_meshobject_setgeometry(object, vertices.data(), DWORD(vertices.size()), triangles.data(),
                                        DWORD(triangles.size())),
          object, "cannot set mesh geometry");
    PLib3MFDefaultPropertyHandler* defaults = nullptr;
    check(lib3mf_object_createdefaultpropertyhandler(object, &defaults), object, "cannot set material");
    Handle defaultsHandle(defaults);
    check(lib3mf_defaultpropertyhandler_setbasematerial(defaults, groupId_, materialIndex), defaults,
          "cannot set material");
    PLib3MFModelBuildItem* item = nullptr;
    check(lib3mf_model_addbuilditem(model_.get(), object, nullptr, &item), model_.get(), "cannot add build item");
    Handle itemHandle(item);
  }

  void write() {
    PLib3MFModelWriter* writer = nullptr;
    check(lib3mf_model_querywriter(model_.get(), "3mf", &writer), model_.get(), "cannot create 3MF writer");
    Handle writerHandle(writer);
    StagedFile staged(path_);
    check(lib3mf_writer_writetofileutf8(writer, staged.tempPath().c_str()), writer, "cannot write 3MF file");
    staged.commit();
  }

 private:
  void check(LIB3MFRESULT result, PLib3MFBase* instance, const char* what) const {
    if (result == LIB3MF_OK) return;
    DWORD code = 0;
    LPCSTR message = nullptr;
    std::string detail;
    if (instance && lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message) detail = message;
    throw InputError(path_.string(), std::string(what) + (detail.empty() ? "" : ": " + detail));
  }

  std::filesystem::path path_;
  Handle model_;
  Handle group_;
  DWORD groupId_ = 0;
};

}  // namespace

void writeThreeMf(const std::filesystem::path& path, const std::vector<MaterialMesh>& meshes,
                  const LatticeFrame& frame) {
  for (const auto& m : meshes)
    if (std::int64_t(m.spool->triangleCount()) > kMax3mfTriangles ||
        std::int64_t(m.spool->pointCount()) > kMax3mfTriangles)
      throw InputError(path.string(), "material '" + m.material.name + "' exceeds lib3mf's limit of " +
                                          std::to_string(kMax3mfTriangles) + " triangles per mesh");
  ThreeMfBuilder builder(path);
  for (const auto& m : meshes) builder.addMesh(m, frame);
  builder.write();
}

}  // namespace openfab::exporter
