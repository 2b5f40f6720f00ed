#include "core/world/world_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/geometry/mesh_reader.h"
#include "core/image/image_file.h"
#include "core/world/json_fields.h"
#include "core/world/shape_attributes.h"
#include "core/world/transform.h"

namespace openfab::world {
namespace {

constexpr int kFormatVersion = 1;

Rgb parseColor(const nlohmann::json& v, const JsonFields& owner) {
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    unsigned r = 0, g = 0, b = 0;
    if (s.size() == 7 && s[0] == '#' && std::sscanf(s.c_str() + 1, "%2x%2x%2x", &r, &g, &b) == 3)
      return {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
    owner.fail("color", "expected \"#rrggbb\" or [r, g, b], got \"" + s + "\"");
  }
  auto n = numberArray(v, owner, "color");
  if (n.size() != 3) owner.fail("color", "expected [r, g, b] with 0..255 each");
  Rgb c;
  std::uint8_t* out[3] = {&c.r, &c.g, &c.b};
  for (int i = 0; i < 3; ++i) {
    if (n[i] < 0 || n[i] > 255 || n[i] != std::floor(n[i])) owner.fail("color", "components must be integers 0..255");
    *out[i] = static_cast<std::uint8_t>(n[i]);
  }
  return c;
}

Printer parsePrinter(const nlohmann::json& v, const std::string& file) {
  JsonFields f(v, file + ": printer");
  f.allowOnly({"name", "resolution_dpi", "layer_thickness_mm", "build_volume_mm", "materials", "support_material"});
  Printer p;
  p.name = f.string("name", p.name);
  auto dpi = f.numbers("resolution_dpi", 2, 2);
  p.dpiX = dpi[0];
  p.dpiY = dpi[1];
  for (int a = 0; a < 2; ++a)
    if (!(dpi[a] > 0)) f.fail("resolution_dpi", "must be positive, got " + std::to_string(dpi[a]));
  p.layerThicknessMm = f.number("layer_thickness_mm");
  if (!(p.layerThicknessMm > 0)) f.fail("layer_thickness_mm", "must be positive");
  auto vol = f.numbers("build_volume_mm", 3, 3);
  for (int a = 0; a < 3; ++a) {
    if (!(vol[a] > 0)) f.fail("build_volume_mm", "must be positive");
    p.buildVolumeMm[a] = vol[a];
  }
  const auto& mats = f.at("materials");
  if (!mats.is_array()) f.fail("materials", "expected an array");
  for (std::size_t i = 0; i < mats.size(); ++i) {
    JsonFields m(mats[i], file + ": printer.materials[" + std::to_string(i) + "]");
    m.allowOnly({"id", "name", "color"});
    Material mat;
    mat.id = m.integer("id");
    mat.name = m.string("name", "material " + std::to_string(mat.id));
    mat.color = m.has("color") ? parseColor(m.at("color"), m) : Rgb{200, 200, 200};
    p.materials.push_back(mat);
  }
  if (f.has("support_material")) p.supportMaterialId = f.integer("support_material");
  return p;
}

std::filesystem::path resolve(const std::filesystem::path& base, const std::string& p) {
  std::filesystem::path path(p);
  return path.is_absolute() ? path : (base / path).lexically_normal();
}

TileDitherSettings parseTileDither(const JsonFields& f, const std::filesystem::path& base) {
  f.allowOnly({"library", "soft", "hard", "diffusion", "load_axis", "level"});
  TileDitherSettings t;
  t.library = resolve(base, f.string("library"));
  if (!std::filesystem::is_regular_file(t.library)) f.fail("library", "file not found: " + t.library.string());
  t.softMaterialId = f.integer("soft");
  t.hardMaterialId = f.integer("hard");
  t.diffusion = f.string("diffusion", t.diffusion);
  const auto& known = TileDitherSettings::kDiffusions;
  if (std::find(known.begin(), known.end(), t.diffusion) == known.end()) {
    std::string names;
    for (const char* k : known) names += (names.empty() ? "" : ", ") + std::string(k);
    f.fail("diffusion", "unknown '" + t.diffusion + "' (known: " + names + ")");
  }
  if (f.has("load_axis")) {
    const std::string axis = f.string("load_axis");
    if (axis != "x" && axis != "y" && axis != "z") f.fail("load_axis", "expected \"x\", \"y\" or \"z\"");
    t.loadAxis = axis[0] - 'x';
  }
  if (t.diffusion == "tensile-along-load" && !t.loadAxis) f.fail("load_axis", "tensile-along-load needs the load axis");
  if (f.has("level")) {
    t.level = f.integer("level");
    if (*t.level < 0) f.fail("level", "must be >= 0");
  }
  return t;
}

Texture loadTexture(const JsonFields& f, const std::filesystem::path& base) {
  Texture t;
  t.name = f.string("name");
  t.path = resolve(base, f.string("file"));
  if (!std::filesystem::is_regular_file(t.path)) f.fail("file", "texture not found: " + t.path.string());
  try {
    const image::ImageHeader header = image::readHeader(t.path);
    t.width = header.width;
    t.height = header.height;
    t.channels = header.channels;
  } catch (const image::ImageError& e) {
    f.fail("file", "cannot read texture " + t.path.string() + ": " + e.what());
  }
  return t;
}

Shape loadShape(const JsonFields& f, const std::filesystem::path& base, FabWorld& world) {
  f.allowOnly({"name", "file", "units", "attributes"});
  const std::string name = f.string("name");
  if (world.findShape(name) >= 0) f.fail("name", "shape '" + name + "' is defined twice");
  const auto path = resolve(base, f.string("file"));
  geometry::TriangleMesh mesh;
  try {
    mesh = geometry::readMeshFile(path);
  } catch (const InputError& e) {
    f.fail("file", e.what());
  }
  const std::string units = f.string("units", "mm");
  const double scale = units == "mm" ? 1.0 : units == "cm" ? 10.0 : units == "m" ? 1000.0 : units == "in" ? 25.4 : 0.0;
  if (scale == 0.0) f.fail("units", "expected mm, cm, m or in, got '" + units + "'");
  if (scale != 1.0)
    for (auto& p : mesh.positions) p *= scale;
  nlohmann::json rules;
  if (f.has("attributes")) {
    rules = f.at("attributes");
    applyAttributeRules(rules, f.where(), mesh);
  }
  world.addShape(name, std::move(mesh), path);
  world.shapes.back().attributeRules = rules;
  return world.shapes.back();
}

void parseObject(const nlohmann::json& v, std::size_t index, const std::string& file, FabWorld& world) {
  const std::string name =
      v.is_object() && v.contains("name") && v["name"].is_string() ? v["name"].get<std::string>() : "#" + std::to_string(index);
  JsonFields f(v, file + ": object '" + name + "'");
  f.allowOnly({"name", "shape", "transform", "instances", "priority", "material", "material_map", "fablet", "graded"});
  Object o;
  o.name = name;
  const std::string shapeName = f.string("shape");
  o.shape = world.findShape(shapeName);
  if (o.shape < 0) f.fail("shape", "unknown shape '" + shapeName + "'");
  o.priority = f.integer("priority", 0);
  if (f.has("material")) o.materialId = f.integer("material");
  if (f.has("material_map")) {
    const auto& map = f.at("material_map");
    if (!map.is_object()) f.fail("material_map", "expected an object {\"3MF material name\": printer material id}");
    for (const auto& [key, id] : map.items()) {
      if (!id.is_number_integer()) f.fail("material_map", "'" + key + "' must map to an integer material id");
      o.fileMaterialMap[key] = id.get<int>();
    }
  }
  if (f.has("fablet")) {
    JsonFields fb(f.at("fablet"), f.where() + " fablet");
    fb.allowOnly({"file", "uniforms", "displacement_bound"});
    FabletBinding binding;
    binding.path = resolve(std::filesystem::path(file).parent_path(), fb.string("file"));
    if (!std::filesystem::is_regular_file(binding.path)) fb.fail("file", "fablet not found: " + binding.path.string());
    if (fb.has("uniforms")) {
      if (!fb.at("uniforms").is_object()) fb.fail("uniforms", "expected an object of name: value");
      binding.uniforms = fb.at("uniforms");
    }
    if (fb.has("displacement_bound")) {
      const double bound = fb.number("displacement_bound");
      if (!(bound >= 0) || !std::isfinite(bound))
        fb.fail("displacement_bound", "must be a length in mm, 0 or more");
      binding.displacementBoundMm = bound;
    }
    o.fablet = binding;
  }
  if (f.has("graded")) {
    JsonFields g(f.at("graded"), f.where() + " graded");
    g.allowOnly({"soft", "hard", "field"});
    o.graded = GradedBinding{g.integer("soft"), g.integer("hard"), g.at("field")};
  }
  const auto& mesh = *world.shapes[o.shape].mesh;
  if (f.has("instances")) {
    if (f.has("transform")) f.fail("instances", "use either 'transform' or 'instances', not both");
    const auto& list = f.at("instances");
    if (!list.is_array() || list.empty()) f.fail("instances", "expected a non-empty array of transforms");
    for (std::size_t i = 0; i < list.size(); ++i) {
      Object inst = o;
      inst.name = o.name + "[" + std::to_string(i) + "]";
      inst.transform = parseTransform(list[i], mesh, JsonFields(v, f.where() + " instances[" + std::to_string(i) + "]"));
      world.addObject(std::move(inst));
    }
  } else {
    if (f.has("transform")) o.transform = parseTransform(f.at("transform"), mesh, f);
    world.addObject(std::move(o));
  }
}

}  // namespace

std::pair<int, int> lineAndColumn(const std::string& text, std::size_t offset) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

FabWorld parseFabWorld(const std::string& text, const std::filesystem::path& path) {
  const std::string file = path.string();
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points just past the offending character.
    auto [line, col] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string msg = e.what();
    if (auto p = msg.find("syntax error"); p != std::string::npos) msg = msg.substr(p);
    throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(col), "JSON " + msg);
  }
  JsonFields top(doc, file);
  top.allowOnly({"openfab", "printer", "textures", "shapes", "objects", "render", "comment"});
  const int version = top.integer("openfab", kFormatVersion);
  if (version != kFormatVersion)
    top.fail("openfab", "format version " + std::to_string(version) + " is not supported (this build reads 1)");

  FabWorld world;
  world.file = path;
  world.printer = parsePrinter(top.at("printer"), file);
  const auto base = path.parent_path();
  if (top.has("textures")) {
    const auto& list = top.at("textures");
    if (!list.is_array()) top.fail("textures", "expected an array");
    for (std::size_t i = 0; i < list.size(); ++i) {
      JsonFields f(list[i], file + ": textures[" + std::to_string(i) + "]");
      f.allowOnly({"name", "file"});
      world.textures.push_back(loadTexture(f, base));
    }
  }
  const auto& shapes = top.at("shapes");
  if (!shapes.is_array()) top.fail("shapes", "expected an array");
  for (std::size_t i = 0; i < shapes.size(); ++i)
    loadShape(JsonFields(shapes[i], file + ": shapes[" + std::to_string(i) + "]"), base, world);
  const auto& objects = top.at("objects");
  if (!objects.is_array() || objects.empty()) top.fail("objects", "expected a non-empty array");
  for (std::size_t i = 0; i < objects.size(); ++i) parseObject(objects[i], i, file, world);
  if (top.has("render")) {
    JsonFields r(top.at("render"), file + ": render");
    r.allowOnly({"dither", "support", "tiles"});
    world.render.dither = r.string("dither", world.render.dither);
    world.render.support = r.boolean("support", world.render.support);
    if (r.has("tiles")) world.render.tiles = parseTileDither(JsonFields(r.at("tiles"), r.where() + ".tiles"), base);
  }
  world.validate();
  return world;
}

FabWorld loadFabWorld(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), std::filesystem::exists(path) ? "cannot read file" : "file not found");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseFabWorld(ss.str(), path);
}

std::vector<std::filesystem::path> fabletFiles(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  std::vector<std::filesystem::path> files;
  if (!doc.is_object() || !doc.contains("objects") || !doc.at("objects").is_array()) return files;
  for (const nlohmann::json& o : doc.at("objects")) {
    if (!o.is_object() || !o.contains("fablet") || !o.at("fablet").is_object()) continue;
    const nlohmann::json& file = o.at("fablet").value("file", nlohmann::json());
    if (!file.is_string()) continue;
    const std::filesystem::path resolved = resolve(path.parent_path(), file.get<std::string>());
    if (std::find(files.begin(), files.end(), resolved) == files.end()) files.push_back(resolved);
  }
  return files;
}

nlohmann::json toJson(const FabWorld& world, const std::filesystem::path& relativeTo) {
  auto rel = [&](const std::filesystem::path& p) {
    auto r = p.lexically_relative(relativeTo);
    return (r.empty() ? p : r).generic_string();
  };
  nlohmann::json j;
  j["openfab"] = kFormatVersion;
  const Printer& p = world.printer;
  nlohmann::json printer = {{"name", p.name},
                            {"resolution_dpi", {p.dpiX, p.dpiY}},
                            {"layer_thickness_mm", p.layerThicknessMm},
                            {"build_volume_mm", p.buildVolumeMm}};
  for (const auto& m : p.materials) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", m.color.r, m.color.g, m.color.b);
    printer["materials"].push_back({{"id", m.id}, {"name", m.name}, {"color", hex}});
  }
  if (p.supportMaterialId) printer["support_material"] = *p.supportMaterialId;
  j["printer"] = printer;
  for (const auto& t : world.textures) j["textures"].push_back({{"name", t.name}, {"file", rel(t.path)}});
  for (const auto& s : world.shapes) {
    nlohmann::json shape = {{"name", s.name}, {"file", rel(s.path)}};
    if (!s.attributeRules.is_null()) shape["attributes"] = s.attributeRules;
    j["shapes"].push_back(shape);
  }
  for (const auto& o : world.objects) {
    nlohmann::json obj = {{"name", o.name}, {"shape", world.shapes[o.shape].name}, {"priority", o.priority}};
    std::vector<double> m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m.push_back(o.transform[c][r]);
    obj["transform"] = {{"matrix", m}};
    if (o.materialId) obj["material"] = *o.materialId;
    if (!o.fileMaterialMap.empty()) obj["material_map"] = o.fileMaterialMap;
    if (o.fablet) {
      obj["fablet"] = {{"file", rel(o.fablet->path)}, {"uniforms", o.fablet->uniforms}};
      if (o.fablet->displacementBoundMm) obj["fablet"]["displacement_bound"] = *o.fablet->displacementBoundMm;
    }
    if (o.graded)
      obj["graded"] = {{"soft", o.graded->softMaterialId}, {"hard", o.graded->hardMaterialId}, {"field", o.graded->field}};
    j["objects"].push_back(obj);
  }
  j["render"] = {{"dither", world.render.dither}, {"support", world.render.support}};
  if (const auto& t = world.render.tiles) {
    nlohmann::json tiles = {{"library", rel(t->library)}, {"soft", t->softMaterialId}, {"hard", t->hardMaterialId},
                            {"diffusion", t->diffusion}};
    if (t->loadAxis) tiles["load_axis"] = std::string(1, char('x' + *t->loadAxis));
    if (t->level) tiles["level"] = *t->level;
    j["render"]["tiles"] = tiles;
  }
  return j;
}

void saveFabWorld(const FabWorld& world, const std::filesystem::path& path) {
  writeFileAtomically(path, toJson(world, path.parent_path()).dump(2) + "\n");
}

}  // namespace openfab::world
