// 3MF through lib3mf 1.8 (its COM-style C interface). Every build item is
// flattened into one mesh, with build-item and component transforms applied
// and each triangle tagged with its base material.
#include <lib3mf/Model/COM/NMR_DLLInterfaces.h>

#include <map>
#include <memory>

#include <glm/mat4x4.hpp>

#include "core/common/error.h"
#include "core/geometry/mesh_reader.h"

namespace openfab::geometry {
namespace {

using namespace NMR;

struct Releaser {
  void operator()(PLib3MFBase* p) const {
    if (p) lib3mf_release(p);
  }
};
template <class T>
using Handle = std::unique_ptr<T, Releaser>;

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path) {}

  TriangleMesh read() {
    PLib3MFModel* model = nullptr;
    check(lib3mf_createmodel(&model), nullptr, "cannot create 3MF model");
    model_.reset(model);
    PLib3MFModelReader* reader = nullptr;
    check(lib3mf_model_queryreader(model, "3mf", &reader), model, "cannot create 3MF reader");
    Handle<PLib3MFModelReader> readerHandle(reader);
    check(lib3mf_reader_readfromfileutf8(reader, path_.c_str()), reader, "cannot read 3MF file");

    PLib3MFModelBuildItemIterator* items = nullptr;
    check(lib3mf_model_getbuilditems(model, &items), model, "cannot list build items");
    Handle<PLib3MFModelBuildItemIterator> itemsHandle(items);
    BOOL hasNext = false;
    while (lib3mf_builditemiterator_movenext(items, &hasNext) == LIB3MF_OK && hasNext) {
      PLib3MFModelBuildItem* item = nullptr;
      check(lib3mf_builditemiterator_getcurrent(items, &item), items, "cannot read build item");
      Handle<PLib3MFModelBuildItem> itemHandle(item);
      PLib3MFModelObjectResource* object = nullptr;
      check(lib3mf_builditem_getobjectresource(item, &object), item, "build item has no object");
      Handle<PLib3MFModelObjectResource> objectHandle(object);
      MODELTRANSFORM t;
      check(lib3mf_builditem_getobjecttransform(item, &t), item, "cannot read build item transform");
      addObject(object, toMatrix(t), 0);
    }
    return std::move(mesh_);
  }

 private:
  void check(LIB3MFRESULT result, PLib3MFBase* instance, const char* what) {
    if (result == LIB3MF_OK) return;
    std::string detail;
    DWORD code = 0;
    LPCSTR message = nullptr;
    if (instance && lib3mf_getlasterror(instance, &code, &message) == LIB3MF_OK && message)
      detail = std::string(": ") + message;
    throw InputError(path_.string(), std::string(what) + detail);
  }

  // lib3mf stores the affine map as 3 rows of 4: x' = f[0][0..2]·x + f[0][3].
  static glm::dmat4 toMatrix(const MODELTRANSFORM& t) {
    glm::dmat4 m(1.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m[c][r] = t.m_fFields[r][c];
    return m;
  }

  void addObject(PLib3MFModelObjectResource* object, const glm::dmat4& transform, int depth) {
    if (depth > 32) throw InputError(path_.string(), "3MF components nest too deeply (cycle?)");
    BOOL isMesh = false, isComponents = false;
    lib3mf_object_ismeshobject(object, &isMesh);
    lib3mf_object_iscomponentsobject(object, &isComponents);
    if (isMesh) {
      addMesh(object, transform);
    } else if (isComponents) {
      DWORD count = 0;
      check(lib3mf_componentsobject_getcomponentcount(object, &count), object, "cannot read components");
      for (DWORD i = 0; i < count; ++i) {
        PLib3MFModelComponent* component = nullptr;
        check(lib3mf_componentsobject_getcomponent(object, i, &component), object, "cannot read component");
        Handle<PLib3MFModelComponent> componentHandle(component);
        PLib3MFModelObjectResource* child = nullptr;
        check(lib3mf_component_getobjectresource(component, &child), component, "component has no object");
        Handle<PLib3MFModelObjectResource> childHandle(child);
        MODELTRANSFORM t;
        check(lib3mf_component_gettransform(component, &t), component, "cannot read component transform");
        addObject(child, transform * toMatrix(t), depth + 1);
      }
    }
  }

  void addMesh(PLib3MFModelMeshObject* object, const glm::dmat4& transform) {
    DWORD vertexCount = 0, triangleCount = 0;
    check(lib3mf_meshobject_getvertexcount(object, &vertexCount), object, "cannot read vertices");
    check(lib3mf_meshobject_gettrianglecount(object, &triangleCount), object, "cannot read triangles");
    std::vector<MODELMESHVERTEX> vertices(vertexCount);
    std::vector<MODELMESHTRIANGLE> triangles(triangleCount);
    if (vertexCount)
      check(lib3mf_meshobject_getvertices(object, vertices.data(), vertexCount, nullptr), object,
            "cannot read vertices");
    if (triangleCount)
      check(lib3mf_meshobject_gettriangleindices(object, triangles.data(), triangleCount, nullptr),
            object, "cannot read triangles");

    // Per-triangle base materials; group id 0 means "no base material".
    std::vector<DWORD> groups(triangleCount), indices(triangleCount);
    PLib3MFPropertyHandler* properties = nullptr;
    if (triangleCount && lib3mf_meshobject_createpropertyhandler(object, &properties) == LIB3MF_OK) {
      Handle<PLib3MFPropertyHandler> propertiesHandle(properties);
      lib3mf_propertyhandler_getbasematerialarray(properties, groups.data(), indices.data());
    }

    // Triangles without their own property take the object's (pid/pindex).
    DWORD defaultGroup = 0, defaultIndex = 0;
    PLib3MFDefaultPropertyHandler* defaults = nullptr;
    if (lib3mf_object_createdefaultpropertyhandler(object, &defaults) == LIB3MF_OK) {
      Handle<PLib3MFDefaultPropertyHandler> defaultsHandle(defaults);
      if (lib3mf_defaultpropertyhandler_getbasematerial(defaults, &defaultGroup, &defaultIndex) != LIB3MF_OK)
        defaultGroup = 0;
    }
    for (DWORD i = 0; i < triangleCount; ++i)
      if (groups[i] == 0) {
        groups[i] = defaultGroup;
        indices[i] = defaultIndex;
      }

    const std::uint32_t base = static_cast<std::uint32_t>(mesh_.positions.size());
    for (const auto& v : vertices) {
      const glm::dvec4 p = transform * glm::dvec4(v.m_fPosition[0], v.m_fPosition[1], v.m_fPosition[2], 1.0);
      mesh_.positions.emplace_back(p.x, p.y, p.z);
    }
    for (DWORD i = 0; i < triangleCount; ++i) {
      const auto& t = triangles[i];
      for (DWORD k : t.m_nIndices)
        if (k >= vertexCount) throw InputError(path_.string(), "triangle references a missing vertex");
      mesh_.triangles.push_back({base + t.m_nIndices[0], base + t.m_nIndices[1], base + t.m_nIndices[2]});
      mesh_.triangleMaterial.push_back(groups[i] ? materialIndex(groups[i], indices[i]) : -1);
    }
  }

  // Index into mesh_.fileMaterials of a (group, index) base material.
  std::int32_t materialIndex(DWORD group, DWORD index) {
    auto key = std::make_pair(group, index);
    if (auto it = materialIds_.find(key); it != materialIds_.end()) return it->second;
    PLib3MFModelBaseMaterial* materials = nullptr;
    FileMaterial m;
    if (lib3mf_model_getbasematerialbyid(model_.get(), group, &materials) == LIB3MF_OK) {
      Handle<PLib3MFModelBaseMaterial> materialsHandle(materials);
      ULONG needed = 0;
      lib3mf_basematerial_getnameutf8(materials, index, nullptr, 0, &needed);
      std::string name(needed + 1, '\0');
      lib3mf_basematerial_getnameutf8(materials, index, name.data(), needed + 1, &needed);
      name.resize(needed);
      m.name = name;
      BYTE r = 0, g = 0, b = 0, a = 0;
      if (lib3mf_basematerial_getdisplaycolor(materials, index, &r, &g, &b, &a) == LIB3MF_OK) m.color = {r, g, b};
    }
    if (m.name.empty()) m.name = "material " + std::to_string(group) + ":" + std::to_string(index);
    const auto id = static_cast<std::int32_t>(mesh_.fileMaterials.size());
    mesh_.fileMaterials.push_back(m);
    materialIds_[key] = id;
    return id;
  }

  std::filesystem::path path_;
  Handle<PLib3MFModel> model_;
  TriangleMesh mesh_;
  std::map<std::pair<DWORD, DWORD>, std::int32_t> materialIds_;
};

}  // namespace

TriangleMesh readWith3mf(const std::filesystem::path& path) {
  TriangleMesh mesh = Reader(path).read();
  // Files without any base material carry no per-triangle tags.
  if (mesh.fileMaterials.empty()) mesh.triangleMaterial.clear();
  return mesh;
}

}  // namespace openfab::geometry
