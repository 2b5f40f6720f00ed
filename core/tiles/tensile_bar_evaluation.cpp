#include "core/tiles/tensile_bar_evaluation.h"

#include <cmath>

#include "core/fea/tensile_test.h"
#include "core/tiles/tile_dither.h"

namespace openfab::tiles {
namespace {

constexpr int kNx = 12, kNy = 100, kNz = 4;
constexpr double kElement = 0.5e-3;

ModulusGrid gradedBar(Gradient g, const EvaluationOptions& o) {
  ModulusGrid bar{kNx, kNy, kNz, std::vector<double>(std::size_t(kNx) * kNy * kNz)};
  for (int z = 0; z < kNz; ++z)
    for (int y = 0; y < kNy; ++y)
      for (int x = 0; x < kNx; ++x) {
        const double t = (y + 0.5) / kNy;  // element centroid, as in §5
        bar.target[(std::size_t(z) * kNy + y) * kNx + x] =
            g == Gradient::Linear ? o.soft + (o.hard - o.soft) * t : o.soft * std::pow(o.hard / o.soft, t);
      }
  return bar;
}

// Pulls the bar along y, soft end clamped as in the paper's set-up; the
// response is linear, so one solve at 1 N gives every load.
std::vector<double> elongations(const std::vector<double>& modulus, const EvaluationOptions& o) {
  fea::ElasticGrid grid(kNx, kNy, kNz, kElement);
  grid.poisson = o.poisson;
  grid.modulus = modulus;
  fea::TensileSetup setup;
  setup.axis = 1;
  setup.force = 1.0;
  setup.support = fea::Support::Clamped;
  const double perNewton = fea::runTensileTest(grid, setup).elongation;
  std::vector<double> out;
  for (double f : o.loads) out.push_back(perNewton * f);
  return out;
}

}  // namespace

std::string gradientName(Gradient g) { return g == Gradient::Linear ? "linear" : "exponential"; }

GradientResult evaluateTensileBar(Gradient gradient, const EvaluationOptions& o) {
  const ModulusGrid bar = gradedBar(gradient, o);
  GradientResult result{gradient, {}};
  double share = 0;  // the continuous bar's mean hard share, for comparison
  for (double e : bar.target) share += (e - o.soft) / (o.hard - o.soft) / double(bar.target.size());
  result.methods.push_back({"continuous", share, elongations(bar.target, o), 0});

  struct Method {
    int side;
    TileDiffusion diffusion;
    std::string name;
  };
  const Method methods[] = {{1, TileDiffusion::None, "1x1 threshold"},
                            {2, TileDiffusion::None, "2x2 closest"},
                            {2, TileDiffusion::FloydSteinberg, "2x2 Floyd-Steinberg"},
                            {2, TileDiffusion::Tensile, "2x2 tensile"},
                            {2, TileDiffusion::TensileAlongLoad, "2x2 tensile along load"},
                            {3, TileDiffusion::None, "3x3 closest"},
                            {3, TileDiffusion::FloydSteinberg, "3x3 Floyd-Steinberg"},
                            {3, TileDiffusion::Tensile, "3x3 tensile"},
                            {3, TileDiffusion::TensileAlongLoad, "3x3 tensile along load"}};
  LibraryOptions lo;
  lo.soft = o.soft, lo.hard = o.hard, lo.poisson = o.poisson, lo.elementMm = kElement * 1e3;
  std::vector<TilePattern> library;
  int librarySide = 0;
  for (const Method& m : methods) {
    if (m.side != librarySide) {
      lo.side = m.side;
      library = buildLibrary(lo).levels[0];
      librarySide = m.side;
    }
    const std::vector<std::uint8_t> materials = ditherTiles(bar, library, m.diffusion);
    std::vector<double> modulus(materials.size());
    std::size_t hard = 0;
    for (std::size_t e = 0; e < materials.size(); ++e) {
      modulus[e] = materials[e] == 2 ? o.hard : o.soft;
      hard += materials[e] == 2;
    }
    MethodResult r{m.name, double(hard) / double(materials.size()), elongations(modulus, o), 0};
    r.relativeError = std::abs(r.elongation[0] - result.methods[0].elongation[0]) / result.methods[0].elongation[0];
    result.methods.push_back(std::move(r));
  }
  return result;
}

}  // namespace openfab::tiles
