#pragma once
// The fab world (thesis §4.1): printer, textures, shapes and the printable
// objects that place shapes with a transform, a priority and a material or
// fablet binding. Built from a .fab file by loadFabWorld() or in code with
// the methods below; both paths end in validate(), so a world built in code
// gets the same checks and messages as one read from a file.
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "core/geometry/mesh_check.h"
#include "core/geometry/triangle_mesh.h"
#include "core/world/printer.h"

namespace openfab::world {

struct Texture {
  std::string name;
  std::filesystem::path path;
  int width = 0, height = 0, channels = 0;
};

struct Shape {
  std::string name;
  std::filesystem::path path;  // empty for meshes built in code
  std::shared_ptr<const geometry::TriangleMesh> mesh;
  geometry::MeshReport report;
  nlohmann::json attributeRules;  // the .fab "attributes" (shape_attributes.h), kept for saving
};

// A fablet bound to an object: the OpenFL source and the values of its
// uniforms (numbers, vectors, texture and material references), kept as
// JSON until the fablet compiler gives them types.
struct FabletBinding {
  std::filesystem::path path;
  nlohmann::json uniforms = nlohmann::json::object();
  // The user's bound on the surface phase's displacement (mm); the engine
  // takes the smaller of it and the bound it infers (thesis §6.1).
  std::optional<double> displacementBoundMm;
};

// An object graded between two printer materials by a material property
// field (digital material design paper §3), without a fablet.
struct GradedBinding {
  int softMaterialId = 0;
  int hardMaterialId = 0;
  nlohmann::json field;  // read by material::fromJson when the stage is made
};

struct Object {
  std::string name;
  int shape = -1;                  // index into FabWorld::shapes
  glm::dmat4 transform{1.0};       // shape coordinates (mm) -> printer (mm)
  int priority = 0;                // higher wins where objects overlap
  std::optional<int> materialId;   // constant material
  // 3MF base material name -> printer material id, for shapes whose
  // triangles carry base materials.
  std::map<std::string, int> fileMaterialMap;
  std::optional<FabletBinding> fablet;
  std::optional<GradedBinding> graded;
};

// Tile dithering (digital material design paper §5) of the voxels graded
// between two printer materials, with a tile library made by
// `openfab tiles build`.
struct TileDitherSettings {
  // The diffusions a world may name, in tiles::TileDiffusion's order.
  static constexpr std::array<const char*, 4> kDiffusions = {"closest", "floyd-steinberg", "tensile",
                                                             "tensile-along-load"};
  std::filesystem::path library;
  int softMaterialId = 0;
  int hardMaterialId = 0;
  std::string diffusion = "tensile";  // one of kDiffusions
  std::optional<int> loadAxis;        // 0 x, 1 y, 2 z; needed by tensile-along-load
  std::optional<int> level;           // library level; unset: the highest
};

struct RenderSettings {
  std::string dither = "threshold";
  bool support = true;
  std::optional<TileDitherSettings> tiles;  // used when dither is "tiles"
};

struct FabWorld {
  std::filesystem::path file;  // the .fab file, empty when built in code
  Printer printer;
  std::vector<Texture> textures;
  std::vector<Shape> shapes;
  std::vector<Object> objects;
  RenderSettings render;

  // C++ API. Each returns the index of what it added.
  int addMaterial(int id, std::string name, Rgb color);
  int addShape(std::string name, geometry::TriangleMesh mesh, std::filesystem::path path = {});
  int addObject(Object object);

  int findShape(const std::string& name) const;
  const Material* findMaterial(int id) const;

  // The object's mesh vertices in printer millimetres (transform applied).
  std::vector<glm::dvec3> placedPositions(const Object& object) const;

  // Checks every cross-reference and limit; throws InputError naming the
  // object and field. The loader calls it; code-built worlds should too.
  void validate() const;
};

}  // namespace openfab::world
