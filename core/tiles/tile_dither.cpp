#include "core/tiles/tile_dither.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace openfab::tiles {
namespace {

// Tile grid over the element grid: tiles of side s (and depth d = s for 3D
// libraries, 1 for 2D ones).
struct TileGrid {
  int s, d, tx, ty, tz;
  std::size_t index(int i, int j, int k) const { return (std::size_t(k) * ty + j) * tx + i; }
  std::size_t count() const { return std::size_t(tx) * ty * tz; }
};

// Mean target modulus of each tile's real elements; 0 for all-dummy tiles.
std::vector<double> tileTargets(const ModulusGrid& g, const TileGrid& t) {
  std::vector<double> sum(t.count(), 0), n(t.count(), 0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const double e = g.target[(std::size_t(z) * g.ny + y) * g.nx + x];
        if (e <= 0) continue;
        const std::size_t i = t.index(x / t.s, y / t.s, z / t.d);
        sum[i] += e, n[i] += 1;
      }
  for (std::size_t i = 0; i < sum.size(); ++i) sum[i] = n[i] > 0 ? sum[i] / n[i] : 0;
  return sum;
}

std::vector<std::size_t> chooseFloydSteinberg(const std::vector<double>& target, const TileGrid& t,
                                              const std::vector<TilePattern>& lib) {
  std::vector<double> adjusted = target;
  std::vector<std::size_t> choice(t.count(), 0);
  struct Tap { int dx, dy; double w; };
  constexpr Tap taps[] = {{1, 0, 7 / 16.0}, {-1, 1, 3 / 16.0}, {0, 1, 5 / 16.0}, {1, 1, 1 / 16.0}};
  for (int k = 0; k < t.tz; ++k)
    for (int j = 0; j < t.ty; ++j)
      for (int i = 0; i < t.tx; ++i) {
        const std::size_t c = t.index(i, j, k);
        if (target[c] <= 0) continue;
        choice[c] = closestPattern(lib, adjusted[c]);
        const double error = adjusted[c] - lib[choice[c]].modulus;
        // Weights of missing (dummy-only) neighbours go to the others.
        double total = 0;
        for (const Tap& tap : taps) {
          const int ni = i + tap.dx, nj = j + tap.dy;
          if (ni >= 0 && ni < t.tx && nj < t.ty && target[t.index(ni, nj, k)] > 0) total += tap.w;
        }
        for (const Tap& tap : taps) {
          const int ni = i + tap.dx, nj = j + tap.dy;
          if (ni >= 0 && ni < t.tx && nj < t.ty && target[t.index(ni, nj, k)] > 0)
            adjusted[t.index(ni, nj, k)] += error * tap.w / total;
        }
      }
  return choice;
}

// The pattern whose compliance 1/E is closest to `compliance`. The tensile
// method diffuses compliance, so it must also round in compliance: rounding
// by modulus instead picks the stiffer neighbour for targets that are
// closer to the softer one in elongation, a bias that diffusion then
// carries along the whole bar.
std::size_t closestCompliance(const std::vector<TilePattern>& lib, double compliance) {
  // A non-positive compliance asks for more than the stiffest tile.
  if (compliance <= 0) return lib.size() - 1;
  const std::size_t near = closestPattern(lib, 1 / compliance);
  std::size_t best = near;
  for (std::size_t i = near > 0 ? near - 1 : 0; i <= std::min(near + 1, lib.size() - 1); ++i)
    if (std::abs(1 / lib[i].modulus - compliance) < std::abs(1 / lib[best].modulus - compliance)) best = i;
  return best;
}

// `loadAxis` < 0: the paper's rule, compliance error along every axis.
// Otherwise compliance error flows only along the load axis (tiles in
// series) and modulus error across it (tiles side by side act in parallel,
// so their moduli add).
std::vector<std::size_t> chooseTensile(const std::vector<double>& target, const TileGrid& t,
                                       const std::vector<TilePattern>& lib, bool acrossLayers, int loadAxis) {
  // Errors each tile hands on: compliance 1/E' - 1/E_chosen and modulus
  // E' - E_chosen.
  std::vector<double> sentCompliance(t.count(), 0), sentModulus(t.count(), 0);
  std::vector<std::size_t> choice(t.count(), 0);
  for (int k = 0; k < t.tz; ++k)
    for (int j = 0; j < t.ty; ++j)
      for (int i = 0; i < t.tx; ++i) {
        const std::size_t c = t.index(i, j, k);
        if (target[c] <= 0) continue;
        double compliance = 0, modulus = 0;
        int inSeries = 0, inParallel = 0;
        const int at[3] = {i, j, k};
        for (int axis = 0; axis < (acrossLayers ? 3 : 2); ++axis) {
          if (at[axis] == 0) continue;
          int up[3] = {i, j, k};
          --up[axis];
          const std::size_t from = t.index(up[0], up[1], up[2]);
          if (target[from] <= 0) continue;
          if (loadAxis < 0 || axis == loadAxis)
            compliance += sentCompliance[from], ++inSeries;
          else
            modulus += sentModulus[from], ++inParallel;
        }
        // Eq. 9 per direction, eq. 10: the mean over the directions that
        // have an upstream tile.
        const double wantedModulus = target[c] + (inParallel ? modulus / inParallel : 0);
        const double wanted = wantedModulus > 0 ? 1 / wantedModulus + (inSeries ? compliance / inSeries : 0) : 0;
        choice[c] = wantedModulus > 0 ? closestCompliance(lib, wanted) : 0;
        const double chosen = lib[choice[c]].modulus;
        sentCompliance[c] = wantedModulus > 0 ? wanted - 1 / chosen : 0;
        sentModulus[c] = (wanted > 0 ? 1 / wanted : lib.back().modulus) - chosen;
      }
  return choice;
}

}  // namespace

std::size_t closestPattern(const std::vector<TilePattern>& lib, double modulus) {
  const auto above = std::lower_bound(lib.begin(), lib.end(), modulus,
                                      [](const TilePattern& p, double m) { return p.modulus < m; });
  if (above == lib.begin()) return 0;
  if (above == lib.end()) return lib.size() - 1;
  const auto below = above - 1;
  return std::size_t((modulus - below->modulus <= above->modulus - modulus ? below : above) - lib.begin());
}

std::vector<std::uint8_t> ditherTiles(const ModulusGrid& g, const std::vector<TilePattern>& lib,
                                      TileDiffusion diffusion, int loadAxis) {
  if (lib.empty()) throw std::invalid_argument("ditherTiles: empty library");
  if (g.target.size() != std::size_t(g.nx) * g.ny * g.nz) throw std::invalid_argument("ditherTiles: grid size");
  const TilePattern& shape = lib.front();
  const int s = shape.side, d = shape.depth();
  const TileGrid t{s, d, (g.nx + s - 1) / s, (g.ny + s - 1) / s, (g.nz + d - 1) / d};
  const std::vector<double> target = tileTargets(g, t);
  std::vector<std::size_t> choice(t.count(), 0);
  switch (diffusion) {
    case TileDiffusion::None:
      for (std::size_t c = 0; c < t.count(); ++c)
        if (target[c] > 0) choice[c] = closestPattern(lib, target[c]);
      break;
    case TileDiffusion::FloydSteinberg:
      choice = chooseFloydSteinberg(target, t, lib);
      break;
    case TileDiffusion::Tensile:
      choice = chooseTensile(target, t, lib, shape.dimension == 3, -1);
      break;
    case TileDiffusion::TensileAlongLoad:
      choice = chooseTensile(target, t, lib, shape.dimension == 3, loadAxis);
      break;
  }
  std::vector<std::uint8_t> out(g.target.size(), 0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const std::size_t e = (std::size_t(z) * g.ny + y) * g.nx + x;
        if (g.target[e] <= 0) continue;
        const TilePattern& p = lib[choice[t.index(x / s, y / s, z / d)]];
        out[e] = 1 + p.at(x % s, y % s, z % d);
      }
  return out;
}

}  // namespace openfab::tiles
