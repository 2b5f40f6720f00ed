#include "core/tiles/tile_library.h"

#include <algorithm>
#include <fstream>

#include <tbb/parallel_for.h>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/fea/tensile_test.h"
#include "core/world/json_fields.h"

namespace openfab::tiles {
namespace {

constexpr const char* kFormatName = "openfab-tile-library";

void computeModuli(std::vector<TilePattern>& patterns, const LibraryOptions& options) {
  tbb::parallel_for(std::size_t(0), patterns.size(),
                    [&](std::size_t i) { patterns[i].modulus = patternModulus(patterns[i], options); });
}

// Sorts by modulus and keeps a strictly increasing chain: patterns with the
// same modulus as a kept one (mirror images, near-equal layouts) add no
// new level.
std::vector<TilePattern> monotoneSelection(std::vector<TilePattern> patterns) {
  std::stable_sort(patterns.begin(), patterns.end(), [](const TilePattern& a, const TilePattern& b) {
    return a.modulus < b.modulus || (a.modulus == b.modulus && a.hardFraction() < b.hardFraction());
  });
  std::vector<TilePattern> out;
  for (TilePattern& p : patterns)
    if (out.empty() || p.modulus > out.back().modulus * (1 + 1e-4)) out.push_back(std::move(p));
  return out;
}

// `count` patterns evenly spaced by index, always the softest and hardest.
std::vector<TilePattern> evenlySpaced(const std::vector<TilePattern>& from, int count) {
  if (count >= int(from.size()) || count < 2) return from;
  std::vector<TilePattern> out;
  for (int i = 0; i < count; ++i) out.push_back(from[std::size_t(i) * (from.size() - 1) / (count - 1)]);
  return out;
}

std::string cellString(const TilePattern& p) {
  std::string s;
  for (std::uint8_t c : p.cells) s += char('0' + c);
  return s;
}

}  // namespace

double patternModulus(const TilePattern& p, const LibraryOptions& options) {
  fea::ElasticGrid bar(p.side * options.repeats, p.side, p.depth(), options.elementMm * 1e-3);
  bar.poisson = options.poisson;
  for (int z = 0; z < bar.nz; ++z)
    for (int y = 0; y < bar.ny; ++y)
      for (int x = 0; x < bar.nx; ++x)
        bar.modulus[bar.element(x, y, z)] = p.at(x % p.side, y, z) ? options.hard : options.soft;
  return fea::runTensileTest(bar, {}).effectiveModulus;
}

TileLibrary buildLibrary(const LibraryOptions& options,
                         const std::function<void(int, std::size_t)>& progress) {
  if (!(options.soft > 0 && options.hard > options.soft))
    throw InputError("tile library", "need 0 < soft modulus < hard modulus");
  if (options.levels < 0 || options.levels > 3) throw InputError("tile library", "levels must be 0..3");
  TileLibrary lib;
  lib.options = options;
  std::vector<TilePattern> level0 = levelZeroCandidates(options.dimension, options.side);
  computeModuli(level0, options);
  lib.levels.push_back(monotoneSelection(std::move(level0)));
  lib.monotone.push_back(true);
  if (progress) progress(0, lib.levels[0].size());
  const std::vector<TilePattern>& basis = lib.levels[0];
  for (int level = 1; level <= options.levels; ++level) {
    const std::vector<TilePattern> inputs = evenlySpaced(lib.levels.back(), options.inputsPerLevel);
    std::vector<TilePattern> grown;
    std::vector<std::pair<double, double>> bounds;  // moduli of each grown pattern's inputs
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      grown.push_back(compose(basis.front(), inputs[i], inputs[i]));  // the input itself, tiled
      bounds.push_back({0, 0});
      if (i + 1 == inputs.size()) break;
      for (std::size_t b = 1; b + 1 < basis.size(); ++b) {
        grown.push_back(compose(basis[b], inputs[i], inputs[i + 1]));
        bounds.push_back({inputs[i].modulus, inputs[i + 1].modulus});
      }
    }
    computeModuli(grown, options);
    bool monotone = true;
    for (std::size_t i = 0; i < grown.size(); ++i)
      if (bounds[i].second > 0)
        monotone = monotone && grown[i].modulus >= bounds[i].first * (1 - 1e-6) &&
                   grown[i].modulus <= bounds[i].second * (1 + 1e-6);
    lib.levels.push_back(monotoneSelection(std::move(grown)));
    lib.monotone.push_back(monotone);
    if (progress) progress(level, lib.levels.back().size());
  }
  return lib;
}

nlohmann::json TileLibrary::toJson() const {
  nlohmann::json levelList = nlohmann::json::array();
  for (std::size_t n = 0; n < levels.size(); ++n) {
    nlohmann::json patterns = nlohmann::json::array();
    for (const TilePattern& p : levels[n])
      patterns.push_back({{"modulus", p.modulus}, {"hardFraction", p.hardFraction()}, {"cells", cellString(p)}});
    levelList.push_back({{"level", n}, {"side", levels[n].front().side}, {"monotone", bool(monotone[n])},
                         {"patterns", patterns}});
  }
  return {{"format", kFormatName},
          {"version", kFormatVersion},
          {"dimension", options.dimension},
          {"side", options.side},
          {"soft", options.soft},
          {"hard", options.hard},
          {"poisson", options.poisson},
          {"elementMm", options.elementMm},
          {"repeats", options.repeats},
          {"inputsPerLevel", options.inputsPerLevel},
          {"levels", levelList}};
}

TileLibrary TileLibrary::fromJson(const nlohmann::json& json, const std::string& where) {
  const world::JsonFields f(json, where);
  if (f.string("format") != kFormatName) f.fail("format", std::string("expected \"") + kFormatName + "\"");
  if (f.integer("version") != kFormatVersion)
    f.fail("version", "unsupported version (this OpenFab reads version " + std::to_string(kFormatVersion) + ")");
  TileLibrary lib;
  LibraryOptions& o = lib.options;
  o.dimension = f.integer("dimension");
  if (o.dimension != 2 && o.dimension != 3) f.fail("dimension", "must be 2 or 3");
  o.side = f.integer("side");
  o.soft = f.number("soft");
  o.hard = f.number("hard");
  o.poisson = f.number("poisson");
  o.elementMm = f.number("elementMm");
  o.repeats = f.integer("repeats");
  o.inputsPerLevel = f.integer("inputsPerLevel");
  const nlohmann::json& list = f.at("levels");
  if (!list.is_array() || list.empty()) f.fail("levels", "expected a non-empty array");
  o.levels = int(list.size()) - 1;
  for (std::size_t n = 0; n < list.size(); ++n) {
    const world::JsonFields lf(list[n], where + ": levels[" + std::to_string(n) + "]");
    const int side = lf.integer("side");
    std::vector<TilePattern> patterns;
    const nlohmann::json& plist = lf.at("patterns");
    if (!plist.is_array() || plist.empty()) lf.fail("patterns", "expected a non-empty array");
    for (std::size_t i = 0; i < plist.size(); ++i) {
      const world::JsonFields pf(plist[i], lf.where() + ": patterns[" + std::to_string(i) + "]");
      TilePattern p;
      p.dimension = o.dimension;
      p.side = side;
      p.level = int(n);
      p.modulus = pf.number("modulus");
      const std::string cells = pf.string("cells");
      if (cells.size() != p.cellCount() || cells.find_first_not_of("01") != std::string::npos)
        pf.fail("cells", "expected " + std::to_string(p.cellCount()) + " characters 0 or 1");
      for (char c : cells) p.cells.push_back(std::uint8_t(c - '0'));
      if (!patterns.empty() && !(p.modulus > patterns.back().modulus))
        pf.fail("modulus", "patterns must be sorted by strictly increasing modulus");
      patterns.push_back(std::move(p));
    }
    lib.levels.push_back(std::move(patterns));
    lib.monotone.push_back(lf.boolean("monotone", true));
  }
  return lib;
}

void TileLibrary::save(const std::filesystem::path& path) const { writeFileAtomically(path, toJson().dump(1)); }

TileLibrary TileLibrary::load(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot open tile library");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path.string(), std::string("not valid JSON: ") + e.what());
  }
  return fromJson(j, path.string());
}

}  // namespace openfab::tiles
