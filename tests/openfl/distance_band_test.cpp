// The distance band (distance_band.h): how far from the surface a fablet's
// result can depend on distance(). Sample fablets get the band their
// uniforms imply; anything the analysis cannot follow is unbounded.
#include <gtest/gtest.h>

#include <cstring>

#include "core/openfl/compiler.h"
#include "core/openfl/distance_band.h"
#include "core/openfl/uniform_binder.h"
#include "tests/openfl/sample_source.h"

namespace openfab::openfl {
namespace {

using nlohmann::json;

CompileOptions frontEndOnly() {
  CompileOptions o;
  o.generateSpirv = false;
  return o;
}

// The needs of `source` bound to `values` (materials bound to slot 1).
std::optional<DistanceNeeds> needsOf(const std::string& source, const json& values) {
  CompiledFablet c = compileFablet(source, "band.ofl", frontEndOnly());
  std::vector<std::uint8_t> uniforms = packUniforms(c.reflection, values, [](const std::string&) { return 1; });
  return evaluateDistanceBand(c.reflection, uniforms);
}
bool hasBand(const std::string& source, const json& values) { return needsOf(source, values).has_value(); }

// The band of a fablet that must have one (throws otherwise).
double boundOf(const std::string& source, const json& values) { return needsOf(source, values).value().band; }
double firstStepOf(const std::string& source, const json& values) { return needsOf(source, values).value().firstStep; }

// A fablet with uniforms `Material a; float k; int n;` whose volume body
// is `body` (attr, p = attr.voxelCenter and mc declared).
std::string volumeFablet(const std::string& body, const std::string& helpers = "") {
  return "fablet F {\n  @uniform { Material a; float k; int n; }\n" + helpers +
         "  @Volume(@varying { VolumeAttributes attr }) {\n"
         "    float3 p = attr.voxelCenter;\n    MaterialComposition mc;\n" +
         body + "\n  }\n}\n";
}

const json kValues = {{"a", "x"}, {"k", 0.75}, {"n", 3}};

TEST(DistanceBand, SampleFabletsGetTheBandOfTheirUniforms) {
  const json spikes = {{"light", "a"}, {"dark", "b"}, {"core", "a"}, {"height", 0.8},
                       {"period", 2.0}, {"stripe", 3.0}, {"depth", 0.8}};
  EXPECT_DOUBLE_EQ(boundOf(readSample("Spikes.ofl"), spikes), double(0.8f));
  // A step: the zebra layer is the same whatever the distance within it.
  EXPECT_DOUBLE_EQ(firstStepOf(readSample("Spikes.ofl"), spikes), double(0.8f));
  // 1 mm of skin graded into the core over 2 mm: nothing changes past 3 mm,
  // but the grading reads the distance itself.
  const json shell = {{"skin", "a"}, {"core", "b"}, {"shell", 1.0}, {"grading", 2.0}};
  EXPECT_NEAR(boundOf(readSample("DistanceShell.ofl"), shell), 3.0, 1e-6);
  EXPECT_EQ(firstStepOf(readSample("DistanceShell.ofl"), shell), 0.0);
  const json foam = {{"solid", "a"}, {"cell", 2.0}, {"porosity", 0.4}, {"skin", 1.5}};
  EXPECT_DOUBLE_EQ(boundOf(readSample("Foam.ofl"), foam), 1.5);
  EXPECT_DOUBLE_EQ(firstStepOf(readSample("Foam.ofl"), foam), 1.5);
}

TEST(DistanceBand, ReflectionListsThresholdsOverUniforms) {
  CompiledFablet c = compileFablet(volumeFablet("if (distance(p) > -k) mc.Set(a, 1); return mc;"), "band.ofl",
                                   frontEndOnly());
  EXPECT_EQ(c.reflection.at("distance_band"), json::parse(R"({"steps": true, "thresholds": [{"op": "neg", "args": [{"uniform": "k"}]}]})"));
}

TEST(DistanceBand, FollowsAffineValuesRampsAndHelpers) {
  // abs: both crossings.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("if (abs(distance(p) + 1.0) <= k) mc.Set(a, 1); return mc;"), kValues), 1.75);
  EXPECT_DOUBLE_EQ(firstStepOf(volumeFablet("if (abs(distance(p) + 1.0) <= k) mc.Set(a, 1); return mc;"), kValues), 0.25);
  // smoothstep and step limits, an int uniform converted.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("mc.Set(a, smoothstep(-2.0 * k, -k, distance(p))); return mc;"), kValues), 1.5);
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("mc.Set(a, step(float(-n), distance(p))); return mc;"), kValues), 3.0);
  EXPECT_DOUBLE_EQ(firstStepOf(volumeFablet("mc.Set(a, step(float(-n), distance(p))); return mc;"), kValues), 3.0);
  // Scaled and shifted before a clamp: -2 d - 1 in [0, k] for d in [-0.875, -0.5].
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("float t = clamp(-2.0 * distance(p) - 1.0, 0.0, k); mc.Set(a, t); return mc;"),
                           kValues),
                   0.875);
  // Through a helper that takes the attributes.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("if (depthOf(attr) < k) mc.Set(a, 1); return mc;",
                                        "  float depthOf(VolumeAttributes v) { return -distance(v.voxelCenter); }\n"),
                           kValues),
                   0.75);
  // A choice between two values of the same kind still depends on it.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("mc.Set(a, distance(p) > -k ? p.x : p.y); return mc;"), kValues), 0.75);
  // A per-voxel threshold, once the distance is clamped first.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("float d = clamp(distance(p), -3.0, 0.0);\n"
                                        "if (d < k * perlin(p)) mc.Set(a, 1); return mc;"),
                           kValues),
                   3.0);
  // An early return under the condition.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("if (distance(p) < -k) return mc; mc.Set(a, 1); return mc;"), kValues), 0.75);
  // Only depths count: the voxels the volume phase runs on are inside.
  const std::string twoSides = "if (abs(distance(p) - 0.5) < k) mc.Set(a, 1); return mc;";
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet(twoSides), kValues), 0.25);
  EXPECT_DOUBLE_EQ(firstStepOf(volumeFablet(twoSides), kValues), 0.25);
  EXPECT_DOUBLE_EQ(firstStepOf(volumeFablet("if (distance(p) < -k || distance(p) < -2.0 * k) mc.Set(a, 1); return mc;"),
                               kValues),
                   0.75);
  // A threshold at the surface itself leaves no first step.
  EXPECT_EQ(firstStepOf(volumeFablet("if (distance(p) < 0.0) mc.Set(a, 1); return mc;"), kValues), 0.0);
  // The raw distance, but only where a comparison lets it through: beyond
  // the threshold d keeps its 0.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("float d = 0.0; if (distance(p) > -k) d = distance(p); mc.Set(a, d); return mc;"),
                           kValues),
                   0.75);
  EXPECT_EQ(firstStepOf(volumeFablet("float d = 0.0; if (distance(p) > -k) d = distance(p); mc.Set(a, d); return mc;"),
                        kValues),
            0.0);
  // A distance the result ignores: no query needs to be exact.
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet("float d = distance(p); mc.Set(a, 1); return mc;"), kValues), 0.0);
}

TEST(DistanceBand, IsUnboundedWhereTheAnalysisCannotFollow) {
  const std::vector<std::string> bodies = {
      // The distance itself reaches the result.
      "mc.Set(a, -distance(p)); return mc;",
      // A threshold that varies per voxel.
      "if (distance(p) > -k + 0.0 * p.x) mc.Set(a, 1); return mc;",
      // Another point than the voxel centre.
      "if (distance(p + float3(1.0, 0.0, 0.0)) > -k) mc.Set(a, 1); return mc;",
      // An early exit, then the raw distance.
      "if (distance(p) > -k) return mc; mc.Set(a, -distance(p)); return mc;",
      // One-sided: min(d, k) keeps growing more negative inside.
      "mc.Set(a, -min(distance(p), k)); return mc;",
      // A loop counter as threshold.
      "for (int i = 0; i < 4; ++i) { if (distance(p) < -float(i)) mc.Add(a, 0.25); } return mc;",
      // Written through the attributes, p is no longer the centre.
      "attr.voxelCenter = p + float3(1.0); if (distance(attr.voxelCenter) > -k) mc.Set(a, 1); return mc;",
      // How long a loop runs depends on the raw distance.
      "float s = 0.0; while (s < -distance(p)) { s += 1.0; } mc.Set(a, 1); return mc;",
  };
  for (const std::string& body : bodies) EXPECT_FALSE(hasBand(volumeFablet(body), kValues)) << body;
}

// A fablet whose volume body `body` also reads @nearest varyings uv and
// face (attr, p and mc declared as in volumeFablet).
std::string nearestFablet(const std::string& body) {
  return "fablet F {\n  @uniform { Material a; Material b; float k; }\n"
         "  @Volume(@varying { VolumeAttributes attr, @nearest float2 uv, @nearest int face }) {\n"
         "    float3 p = attr.voxelCenter;\n    MaterialComposition mc;\n" +
         body + "\n  }\n}\n";
}

const json kNearestValues = {{"a", "x"}, {"b", "y"}, {"k", 0.75}};

TEST(DistanceBand, NearestVaryingsCountOnlyWhereAComparisonLetsThemThrough) {
  // @nearest values are anything, as the raw distance is; but a condition
  // known beyond its thresholds decides the result there without them.
  // No first step: within the band the result reads them.
  const json postcard = {{"border", {0.05, 0.05}}, {"textureDepth", 0.35}, {"maxThickness", 1.0},  // textures apart
                         {"white", "w"}, {"black", "k"}};
  CompiledFablet c = compileFablet(readSample("MagicPostcard.ofl"), "MagicPostcard.ofl", frontEndOnly());
  std::vector<std::uint8_t> uniforms = packUniforms(c.reflection, postcard, [](const std::string&) { return 1; });
  const std::optional<DistanceNeeds> needs = evaluateDistanceBand(c.reflection, uniforms);
  ASSERT_TRUE(needs.has_value());
  EXPECT_DOUBLE_EQ(needs->band, double(0.35f));
  EXPECT_EQ(needs->firstStep, 0.0);
  const std::vector<std::string> bounded = {
      "if (face == 0 && abs(distance(p)) <= k) mc.Set(a, uv.x); else mc.Set(b, 1); return mc;",
      "if (abs(distance(p)) <= k && face == 0) mc.Set(a, uv.x); else mc.Set(b, 1); return mc;",
      "mc.Set(a, distance(p) > -k ? uv.x : 1.0); return mc;",
      "if (distance(p) < -k || face == 1) mc.Set(b, 1); else mc.Set(a, uv.y); return mc;",
      "if (distance(p) > -k) { if (face == 0) mc.Set(a, uv.x); } return mc;",
      "if (!(distance(p) <= -k) && face == 0) mc.Set(a, uv.x); return mc;",
      "if (-distance(p) < k) { mc.Set(a, uv.x); return mc; } mc.Set(b, 1); return mc;",
      // The raw distance in the mixture, under the condition.
      "if (face == 0 && distance(p) >= -k) mc.Set(a, uv.x - distance(p)); return mc;",
      // An early return beyond the threshold, then uv.
      "if (distance(p) < -k) { mc.Set(b, 1); return mc; } mc.Set(a, uv.x); return mc;",
      "if (distance(p) >= -k) { mc.Set(a, uv.x); } else { return mc; } mc.Add(b, uv.y); return mc;",
  };
  for (const std::string& body : bounded) {
    ASSERT_TRUE(hasBand(nearestFablet(body), kNearestValues)) << body;
    EXPECT_DOUBLE_EQ(boundOf(nearestFablet(body), kNearestValues), 0.75) << body;
    EXPECT_EQ(firstStepOf(nearestFablet(body), kNearestValues), 0.0) << body;
  }
  const std::vector<std::string> unbounded = {
      // Beyond the threshold || is decided by the face.
      "if (face == 0 || abs(distance(p)) <= k) mc.Set(a, uv.x); return mc;",
      // The condition holds beyond it: uv reaches the result there.
      "if (abs(distance(p)) > k) mc.Set(a, uv.x); return mc;",
      "if (face == 0 && abs(distance(p)) <= k) {} mc.Set(a, uv.x); return mc;",
      // Which way d k goes deep inside depends on the sign of k.
      "if (distance(p) * k > -1.0 && face == 0) mc.Set(a, uv.x); return mc;",
      // An early return within the band: beyond it uv is read.
      "if (distance(p) > -k) { mc.Set(b, 1); return mc; } mc.Set(a, uv.x); return mc;",
      // A return beyond it only for some faces.
      "if (distance(p) < -k) { if (face == 0) return mc; } mc.Set(a, uv.x); return mc;",
      // A loop may not run at all: what follows it runs beyond too.
      "for (float t = 0.0; t < k; t += 1.0) { if (distance(p) < -k) { mc.Set(b, 1); return mc; } }"
      " mc.Set(a, uv.x); return mc;",
      // A continue still runs the loop's step, which reads uv.
      "for (float t = 0.0; t < 1.0; t += uv.x) { if (distance(p) < -k) continue; mc.Add(a, 0.1); } return mc;",
  };
  for (const std::string& body : unbounded) EXPECT_FALSE(hasBand(nearestFablet(body), kNearestValues)) << body;
}

TEST(DistanceBand, GivesUpQuicklyOnCodeThatWouldGrowIt) {
  // Doubling an expression 40 times would make 2^40 nodes.
  std::string doubling = "float s = k;\n";
  for (int i = 0; i < 40; ++i) doubling += "s = s + s;\n";
  EXPECT_FALSE(hasBand(volumeFablet(doubling + "if (distance(p) > -s) mc.Set(a, 1); return mc;"), kValues));
  // Six nested loops, each iterated to a fixed point.
  std::string nested, close;
  for (int i = 0; i < 6; ++i) {
    nested += "for (int i" + std::to_string(i) + " = 0; i" + std::to_string(i) + " < 3; ++i" + std::to_string(i) + ") {\n";
    close += "}\n";
  }
  const std::string body = nested + "if (distance(p) > -k) mc.Add(a, 0.01);\n" + close + "return mc;";
  EXPECT_DOUBLE_EQ(boundOf(volumeFablet(body), kValues), 0.75);
}

TEST(DistanceBand, ABoundThatIsNotFiniteIsUnbounded) {
  // d k > -1 crosses at d = -1 / k: nowhere for k = 0.
  const std::string source = volumeFablet("if (distance(p) * k > -1.0) mc.Set(a, 1); return mc;");
  EXPECT_FALSE(hasBand(source, {{"a", "x"}, {"k", 0.0}, {"n", 1}}));
  EXPECT_DOUBLE_EQ(boundOf(source, {{"a", "x"}, {"k", 0.5}, {"n", 1}}), 2.0);
}

}  // namespace
}  // namespace openfab::openfl
