#include "core/tiles/tile_chooser.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace openfab::tiles {
namespace {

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

}  // namespace

std::size_t closestPattern(const std::vector<TilePattern>& lib, double modulus) {
  const auto above = std::lower_bound(lib.begin(), lib.end(), modulus,
                                      [](const TilePattern& p, double m) { return p.modulus < m; });
  if (above == lib.begin()) return 0;
  if (above == lib.end()) return lib.size() - 1;
  const auto below = above - 1;
  return std::size_t((modulus - below->modulus <= above->modulus - modulus ? below : above) - lib.begin());
}

TileChooser::TileChooser(const std::vector<TilePattern>& library, TileDiffusion diffusion, int loadAxis,
                         int tilesX, int tilesY)
    : lib_(library), diffusion_(diffusion), loadAxis_(loadAxis), tx_(tilesX), ty_(tilesY) {
  if (lib_.empty()) throw std::invalid_argument("TileChooser: empty library");
  if (tx_ <= 0 || ty_ <= 0) throw std::invalid_argument("TileChooser: empty tile layer");
  acrossLayers_ = lib_.front().dimension == 3;
  const std::size_t n = std::size_t(tx_) * ty_;
  if (diffusion_ == TileDiffusion::FloydSteinberg) adjusted_.resize(n);
  if (diffusion_ == TileDiffusion::Tensile || diffusion_ == TileDiffusion::TensileAlongLoad) {
    sentCompliance_.resize(n), sentModulus_.resize(n), real_.resize(n);
    if (acrossLayers_) belowCompliance_.resize(n), belowModulus_.resize(n), belowReal_.resize(n);
  }
}

std::size_t TileChooser::bytesFor(int tilesX, int tilesY) {
  // The most any diffusion keeps: four doubles and two flags per tile.
  return std::size_t(tilesX) * tilesY * (4 * sizeof(double) + 2);
}

std::size_t TileChooser::bytes() const {
  return (adjusted_.capacity() + sentCompliance_.capacity() + sentModulus_.capacity() + belowCompliance_.capacity() +
          belowModulus_.capacity()) * sizeof(double) + real_.capacity() + belowReal_.capacity();
}

void TileChooser::chooseLayer(std::span<const double> target, std::span<std::uint32_t> choice) {
  const std::size_t n = std::size_t(tx_) * ty_;
  if (target.size() != n || choice.size() != n) throw std::invalid_argument("TileChooser: layer size");
  switch (diffusion_) {
    case TileDiffusion::None:
      for (std::size_t c = 0; c < n; ++c) choice[c] = target[c] > 0 ? std::uint32_t(closestPattern(lib_, target[c])) : 0;
      break;
    case TileDiffusion::FloydSteinberg:
      chooseFloydSteinberg(target, choice);
      break;
    case TileDiffusion::Tensile:
      chooseTensile(target, choice, -1);
      break;
    case TileDiffusion::TensileAlongLoad:
      chooseTensile(target, choice, loadAxis_);
      break;
  }
}

void TileChooser::chooseFloydSteinberg(std::span<const double> target, std::span<std::uint32_t> choice) {
  std::copy(target.begin(), target.end(), adjusted_.begin());
  struct Tap { int dx, dy; double w; };
  constexpr Tap taps[] = {{1, 0, 7 / 16.0}, {-1, 1, 3 / 16.0}, {0, 1, 5 / 16.0}, {1, 1, 1 / 16.0}};
  for (int j = 0; j < ty_; ++j)
    for (int i = 0; i < tx_; ++i) {
      const std::size_t c = index(i, j);
      choice[c] = 0;
      if (target[c] <= 0) continue;
      choice[c] = std::uint32_t(closestPattern(lib_, adjusted_[c]));
      const double error = adjusted_[c] - lib_[choice[c]].modulus;
      // Weights of missing (dummy-only) neighbours go to the others.
      auto present = [&](const Tap& tap) {
        const int ni = i + tap.dx, nj = j + tap.dy;
        return ni >= 0 && ni < tx_ && nj < ty_ && target[index(ni, nj)] > 0;
      };
      double total = 0;
      for (const Tap& tap : taps)
        if (present(tap)) total += tap.w;
      for (const Tap& tap : taps)
        if (present(tap)) adjusted_[index(i + tap.dx, j + tap.dy)] += error * tap.w / total;
    }
}

// `loadAxis` < 0: the paper's rule, compliance error along every axis.
// Otherwise compliance error flows only along the load axis (tiles in
// series) and modulus error across it (tiles side by side act in parallel,
// so their moduli add).
void TileChooser::chooseTensile(std::span<const double> target, std::span<std::uint32_t> choice, int loadAxis) {
  for (int j = 0; j < ty_; ++j)
    for (int i = 0; i < tx_; ++i) {
      const std::size_t c = index(i, j);
      real_[c] = target[c] > 0;
      sentCompliance_[c] = sentModulus_[c] = 0;
      choice[c] = 0;
      if (!real_[c]) continue;
      double compliance = 0, modulus = 0;
      int inSeries = 0, inParallel = 0;
      auto receive = [&](int axis, double sentC, double sentM) {
        if (loadAxis < 0 || axis == loadAxis)
          compliance += sentC, ++inSeries;
        else
          modulus += sentM, ++inParallel;
      };
      if (i > 0 && real_[c - 1]) receive(0, sentCompliance_[c - 1], sentModulus_[c - 1]);
      if (j > 0 && real_[c - tx_]) receive(1, sentCompliance_[c - tx_], sentModulus_[c - tx_]);
      if (acrossLayers_ && belowValid_ && belowReal_[c]) receive(2, belowCompliance_[c], belowModulus_[c]);
      // Eq. 9 per direction, eq. 10: the mean over the directions that
      // have an upstream tile.
      const double wantedModulus = target[c] + (inParallel ? modulus / inParallel : 0);
      const double wanted = wantedModulus > 0 ? 1 / wantedModulus + (inSeries ? compliance / inSeries : 0) : 0;
      choice[c] = wantedModulus > 0 ? std::uint32_t(closestCompliance(lib_, wanted)) : 0;
      const double chosen = lib_[choice[c]].modulus;
      sentCompliance_[c] = wantedModulus > 0 ? wanted - 1 / chosen : 0;
      sentModulus_[c] = (wanted > 0 ? 1 / wanted : lib_.back().modulus) - chosen;
    }
  if (acrossLayers_) {
    std::swap(sentCompliance_, belowCompliance_);
    std::swap(sentModulus_, belowModulus_);
    std::swap(real_, belowReal_);
    belowValid_ = true;
  }
}

}  // namespace openfab::tiles
