// Bad input: a clear message naming the file and line or the object and
// field, exit code 2, and no output left behind that looks complete.
#include <unistd.h>

#include <gtest/gtest.h>

#include "tests/cli/run_cli.h"

namespace openfab::testing {
namespace {

namespace fs = std::filesystem;
const std::string kMeshes = std::string(OPENFAB_SAMPLES) + "/meshes/";

std::string world(const std::string& printerExtra, const std::string& shapes, const std::string& objects) {
  return R"({"printer": {"resolution_dpi": [100, 100], "layer_thickness_mm": 0.3, "build_volume_mm": [100, 100, 50],
             "materials": [{"id": 1, "name": "white"}])" + printerExtra + R"(},
             "shapes": [)" + shapes + R"(], "objects": [)" + objects + "]}";
}
const std::string kCube = R"({"name": "c", "file": ")" + kMeshes + R"(cube.obj"})";
const std::string kObject = R"({"name": "box", "shape": "c", "material": 1, "transform": {"scale": 20, "translate": [10, 10, 0]}})";

struct BadCase {
  const char* name;
  std::string fab;         // world file text ("" = use `args` only)
  std::string args;        // extra arguments; WORLD and OUT are substituted
  std::string expected;    // substring of the message
};

// An object bound to the fablet file `fablet` with these uniforms.
std::string fabletObject(const std::string& fablet, const std::string& uniforms) {
  return R"({"name": "box", "shape": "c", "transform": {"scale": 20, "translate": [10, 10, 0]},
             "fablet": {"file": ")" + fablet + R"(", "uniforms": )" + uniforms + "}}";
}

std::vector<BadCase> cases() {
  // A folder per process: every test_cli process builds this list, and
  // CTest runs them side by side; one rewriting a shared file while
  // another's openfab read it made a case fail now and then.
  const fs::path files = fs::temp_directory_path() / ("openfab_bad_input_" + std::to_string(::getpid()));
  fs::create_directories(files);
  static const struct Removed {
    fs::path folder;
    ~Removed() {
      std::error_code ignored;
      fs::remove_all(folder, ignored);
    }
  } removed{files};
  const std::string garbage = (files / "openfab_garbage.obj").string();
  writeText(garbage, "v 1 2\nf 1 2 3 4 5\nthis is not an obj file\n");
  const std::string broken = (files / "openfab_broken.ofl").string();
  writeText(broken, "fablet Broken {\n  @Volume(@varying { VolumeAttributes attr }) {\n    return mc;\n  }\n}\n");
  const std::string marble = std::string(OPENFAB_SAMPLES) + "/fablets/Marble.ofl";
  const std::string postcard = std::string(OPENFAB_SAMPLES) + "/fablets/MagicPostcard.ofl";
  return {
      {"missing_world", "", "render /nonexistent/w.fab -o OUT", "/nonexistent/w.fab: file not found"},
      {"json_syntax", "{\n  \"printer\": {\n    \"resolution_dpi\": [100 100]\n", "render WORLD -o OUT", "w.fab:3:30: JSON syntax error"},
      {"unknown_material", world("", kCube, R"({"name": "box", "shape": "c", "material": 5})"), "render WORLD -o OUT",
       "object 'box': field 'material': unknown material id 5"},
      {"missing_mesh", world("", R"({"name": "c", "file": "nowhere.obj"})", kObject), "render WORLD -o OUT", "mesh file not found"},
      {"negative_resolution", world("", kCube, kObject).replace(world("", kCube, kObject).find("[100, 100]"), 10, "[-100, 100]"),
       "render WORLD -o OUT", "field 'resolution_dpi': must be positive"},
      {"outside_build_volume", world("", kCube, R"({"name": "box", "shape": "c", "material": 1, "transform": {"scale": 20, "translate": [90, 10, 0]}})"),
       "render WORLD -o OUT", "object 'box': outside the build volume along x"},
      {"unknown_shape", world("", kCube, R"({"name": "box", "shape": "nope", "material": 1})"), "render WORLD -o OUT",
       "field 'shape': unknown shape 'nope'"},
      {"malformed_mesh", world("", R"({"name": "c", "file": ")" + garbage + R"("})", kObject), "render WORLD -o OUT", "openfab_garbage.obj"},
      {"unsupported_format", world("", R"({"name": "c", "file": ")" + std::string(OPENFAB_SAMPLES) + R"(/default.fab"})", kObject),
       "render WORLD -o OUT", "unsupported mesh format '.fab'"},
      {"absurd_size", world("", kCube, kObject).replace(world("", kCube, kObject).find("[100, 100, 50]"), 14, "[1000000, 100, 50]"),
       "render WORLD -o OUT", "more than 2^20 voxels"},
      {"budget_too_small", world("", kCube, kObject), "render WORLD -o OUT --memory-budget 0.001", "cannot hold one layer"},
      {"unwritable_output", world("", kCube, kObject), "render WORLD -o /proc/openfab-out", "/proc/openfab-out: cannot create output folder"},
      {"slices_out_of_range", world("", kCube, kObject), "render WORLD -o OUT --slices 5:9999", "--slices: range 5:9999 is outside"},
      {"misspelt_field", world("", kCube, R"({"name": "box", "shape": "c", "materal": 1})"), "render WORLD -o OUT",
       "field 'materal': unknown field"},
      {"duplicate_material", world(R"(, "support_material": 1)", kCube, kObject).replace(
                                 world(R"(, "support_material": 1)", kCube, kObject).find("{\"id\": 1"), 1, "{\"id\": 1}, {"),
       "render WORLD -o OUT", "material id 1 is used twice"},
      {"unknown_support_material", world(R"(, "support_material": 4)", kCube, kObject), "render WORLD -o OUT",
       "field 'support_material': unknown material id 4"},
      {"unknown_dither", world("", kCube, kObject), "render WORLD -o OUT --dither sparkle", "unknown ditherer 'sparkle'"},
      {"bad_color", world("", kCube, kObject).replace(world("", kCube, kObject).find("\"name\": \"white\""), 15,
                                                       "\"name\": \"white\", \"color\": \"red\""),
       "render WORLD -o OUT", "field 'color': expected \"#rrggbb\""},
      {"no_objects", world("", kCube, ""), "render WORLD -o OUT", "field 'objects': expected a non-empty array"},
      {"fablet_compile_error", world("", kCube, fabletObject(broken, "{}")), "render WORLD -o OUT",
       "openfab_broken.ofl:3:12: error"},
      {"fablet_unbound_uniform", world("", kCube, fabletObject(marble, R"({"light": "white", "dark": "white"})")),
       "render WORLD -o OUT", "uniform 'scale'"},
      {"fablet_unknown_material",
       world("", kCube, fabletObject(marble, R"({"light": "white", "dark": "onyx", "scale": 1, "distortion": 1})")),
       "render WORLD -o OUT", "'onyx' is not a material of the printer"},
      {"fablet_unknown_texture",
       world("", kCube, fabletObject(postcard, R"({"border": [0.1, 0.1], "textureDepth": 0.3, "maxThickness": 1,
                                                   "fg": "t", "bg": "t", "white": "white", "black": "white"})")),
       "render WORLD -o OUT", "unknown texture 't'"},
  };
}

// Keeps gtest from dumping the struct's bytes in test names and failures.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ClearMessageExitTwoNothingComplete) {
  const BadCase& c = GetParam();
  const fs::path dir = freshDir(std::string("bad_") + c.name);
  const fs::path fab = dir / "w.fab";
  if (!c.fab.empty()) writeText(fab, c.fab);
  std::string args = c.args;
  for (auto [key, value] : {std::pair<std::string, std::string>{"WORLD", fab.string()}, {"OUT", (dir / "out").string()}})
    if (auto p = args.find(key); p != std::string::npos) args.replace(p, key.size(), value);
  auto r = runCli(args);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find(c.expected), std::string::npos) << "expected: " << c.expected << "\ngot: " << r.output;
  EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "manifest.json"));
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInput, ::testing::ValuesIn(cases()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace openfab::testing
