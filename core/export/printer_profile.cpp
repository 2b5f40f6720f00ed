#include "core/export/printer_profile.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "core/common/install_layout.h"
#include "core/export/export_limits.h"
#include "core/world/world_file.h"

namespace openfab::exporter {
namespace {

using nlohmann::json;

// Field access that names the profile file and the JSON path of the field in
// every error, so a user editing their own profile finds the mistake.
class Fields {
 public:
  Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {
    if (!object_.is_object()) fail("", "must be a JSON object");
  }
  bool has(const char* key) const { return object_.contains(key); }
  const std::string& where() const { return where_; }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(key.empty() ? where_ : where_ + "." + key, problem);
  }
  double number(const char* key, double lo, double hi) const {
    const json& v = at(key);
    if (!v.is_number()) fail(key, "must be a number");
    double d = v.get<double>();
    if (!(d >= lo && d <= hi))
      fail(key, "must be between " + fmt(lo) + " and " + fmt(hi) + ", got " + fmt(d));
    return d;
  }
  double number(const char* key, double lo, double hi, double fallback) const {
    return has(key) ? number(key, lo, hi) : fallback;
  }
  int integer(const char* key, int lo, int hi) const {
    const json& v = at(key);
    if (!v.is_number_integer()) fail(key, "must be an integer");
    std::int64_t i = v.get<std::int64_t>();
    if (i < lo || i > hi)
      fail(key, "must be between " + std::to_string(lo) + " and " + std::to_string(hi) +
                    ", got " + std::to_string(i));
    return static_cast<int>(i);
  }
  int integer(const char* key, int lo, int hi, int fallback) const {
    return has(key) ? integer(key, lo, hi) : fallback;
  }
  std::string text(const char* key) const {
    const json& v = at(key);
    if (!v.is_string() || v.get<std::string>().empty()) fail(key, "must be a non-empty string");
    return v.get<std::string>();
  }
  Fields object(const char* key) const { return Fields(at(key), where_ + "." + key); }
  const json& array(const char* key) const {
    if (!at(key).is_array()) fail(key, "must be an array");
    return at(key);
  }

 private:
  const json& at(const char* key) const {
    auto it = object_.find(key);
    if (it == object_.end()) fail(key, "is missing");
    return *it;
  }
  static std::string fmt(double d) {
    std::ostringstream s;
    s << d;
    return s.str();
  }
  const json& object_;
  std::string where_;
};

world::Rgb parseColor(const Fields& f, const char* key) {
  const json& a = f.array(key);
  if (a.size() != 3) f.fail(key, "must be [r, g, b]");
  std::uint8_t c[3];
  for (int i = 0; i < 3; ++i) {
    if (!a[i].is_number_integer() || a[i].get<int>() < 0 || a[i].get<int>() > 255)
      f.fail(key, "components must be integers 0..255");
    c[i] = static_cast<std::uint8_t>(a[i].get<int>());
  }
  return {c[0], c[1], c[2]};
}

ExportFormat parseFormat(const std::string& name, const Fields& f) {
  static const std::pair<const char*, ExportFormat> kNames[] = {
      {"voxel-png", ExportFormat::VoxelPngStack},
      {"material-masks", ExportFormat::MaterialMasks},
      {"mask-projection", ExportFormat::MaskProjection},
      {"meshes", ExportFormat::SurfaceMeshes},
      {"support-map", ExportFormat::SupportMap},
  };
  for (const auto& [n, format] : kNames)
    if (name == n) return format;
  f.fail("formats", "unknown format '" + name +
                        "' (known: voxel-png, material-masks, mask-projection, meshes, support-map)");
}

MaskProjection parseMaskProjection(const Fields& f) {
  MaskProjection m;
  m.blockPixels = f.integer("blockPixels", 1, 256);
  Fields display = f.object("display");
  m.displayWidth = display.integer("widthPixels", 1, kMaxImageSide);
  m.displayHeight = display.integer("heightPixels", 1, kMaxImageSide);
  if (f.has("exposure")) {
    Fields e = f.object("exposure");
    m.exposure.layerSeconds = e.number("layerSeconds", 0.1, 600);
    m.exposure.bottomLayerSeconds = e.number("bottomLayerSeconds", 0.1, 600, m.exposure.layerSeconds);
    m.exposure.bottomLayers = e.integer("bottomLayers", 0, 1000, m.exposure.bottomLayers);
  }
  return m;
}

}  // namespace

bool ExportSettings::wants(ExportFormat f) const {
  return std::find(formats.begin(), formats.end(), f) != formats.end();
}

PrinterProfile parsePrinterProfile(const std::string& text, const std::filesystem::path& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, column] = world::lineAndColumn(text, e.byte);
    throw InputError(source.string() + ":" + std::to_string(line) + ":" + std::to_string(column),
                     std::string("invalid JSON: ") + e.what());
  }
  Fields f(doc, source.string());
  PrinterProfile p;
  p.source = source;
  p.printer.name = f.text("name");
  p.description = f.has("description") ? f.text("description") : std::string();

  Fields res = f.object("resolution");
  p.printer.dpiX = res.number("dpiX", 1, 20000);
  p.printer.dpiY = res.number("dpiY", 1, 20000);
  p.printer.layerThicknessMm = res.number("layerThicknessMm", 0.001, 10);

  const json& volume = f.array("buildVolumeMm");
  if (volume.size() != 3) f.fail("buildVolumeMm", "must be [x, y, z] in millimetres");
  for (int axis = 0; axis < 3; ++axis) {
    if (!volume[axis].is_number() || volume[axis].get<double>() <= 0 || volume[axis].get<double>() > 10000)
      f.fail("buildVolumeMm", "components must be numbers in (0, 10000] mm");
    p.printer.buildVolumeMm[axis] = volume[axis].get<double>();
  }

  if (f.has("supportMaterial")) {
    Fields s = f.object("supportMaterial");
    world::Material m;
    m.id = s.integer("id", 1, 1 << 30);
    m.name = s.text("name");
    m.color = parseColor(s, "color");
    p.printer.materials.push_back(m);
    p.printer.supportMaterialId = m.id;
  }

  ExportSettings& e = p.settings;
  e.maxModelMaterials = f.integer("maxModelMaterials", 1, 63, 63);
  e.maxTriangles = f.integer("maxTriangles", 0, 2000000000, 0);
  if (f.has("slices")) {
    Fields s = f.object("slices");
    e.sliceDigits = s.integer("digits", 1, 9, e.sliceDigits);
  }
  if (f.has("maskProjection")) e.maskProjection = parseMaskProjection(f.object("maskProjection"));
  for (const json& name : f.array("formats")) {
    if (!name.is_string()) f.fail("formats", "entries must be strings");
    e.formats.push_back(parseFormat(name.get<std::string>(), f));
  }
  if (e.formats.empty()) f.fail("formats", "must name at least one format");
  if (e.wants(ExportFormat::MaskProjection) && !e.maskProjection)
    f.fail("maskProjection", "is required by the mask-projection format");
  checkPrintableVolume(p.printer, source.string());
  return p;
}

std::vector<std::filesystem::path> profileSearchPath() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("OPENFAB_PRINTERS")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');)
      if (!dir.empty()) dirs.emplace_back(dir);
  }
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg)
    dirs.emplace_back(std::filesystem::path(xdg) / "openfab" / "printers");
  else if (const char* home = std::getenv("HOME"); home && *home)
    dirs.emplace_back(std::filesystem::path(home) / ".config" / "openfab" / "printers");
  dirs.push_back(install::dataDir() / "printers");
  return dirs;
}

std::vector<std::string> availableProfiles() {
  std::set<std::string> names;
  for (const auto& dir : profileSearchPath()) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.path().extension() == ".json") names.insert(entry.path().stem().string());
  }
  return {names.begin(), names.end()};
}

PrinterProfile loadPrinterProfile(const std::string& nameOrPath) {
  std::filesystem::path path;
  if (nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json")) {
    path = nameOrPath;
  } else {
    for (const auto& dir : profileSearchPath()) {
      std::error_code ec;
      if (std::filesystem::is_regular_file(dir / (nameOrPath + ".json"), ec)) {
        path = dir / (nameOrPath + ".json");
        break;
      }
    }
    if (path.empty()) {
      std::string known;
      for (const auto& n : availableProfiles()) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--printer " + nameOrPath, "no such printer profile (known: " + known + ")");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot read printer profile");
  std::ostringstream text;
  text << in.rdbuf();
  return parsePrinterProfile(text.str(), path);
}

world::Printer printerForWorld(const PrinterProfile& profile, const world::Printer& worldPrinter) {
  world::Printer out = profile.printer;
  std::vector<world::Material> model;
  for (const auto& m : worldPrinter.materials)
    if (!worldPrinter.supportMaterialId || m.id != *worldPrinter.supportMaterialId) model.push_back(m);
  if (static_cast<int>(model.size()) > profile.settings.maxModelMaterials)
    throw InputError(profile.source.string() + ".maxModelMaterials",
                     "the world uses " + std::to_string(model.size()) + " materials but printer '" +
                         out.name + "' holds at most " +
                         std::to_string(profile.settings.maxModelMaterials));
  for (const auto& m : model)
    if (out.supportMaterialId && m.id == *out.supportMaterialId)
      throw InputError("material '" + m.name + "'.id", "id " + std::to_string(m.id) +
                           " is the support material id of printer '" + out.name + "'");
  // Model materials first: their palette slots stay those of the world.
  model.insert(model.end(), out.materials.begin(), out.materials.end());
  out.materials = std::move(model);
  return out;
}

}  // namespace openfab::exporter
