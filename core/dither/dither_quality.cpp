#include "core/dither/dither_quality.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

namespace openfab::dither {

void DitherQuality::Windows::reset(std::size_t windows, int channels) {
  count.assign(windows, 0);
  target.assign(channels, std::vector<double>(windows, 0));
  achieved.assign(channels, std::vector<double>(windows, 0));
}

void DitherQuality::Windows::widen(int channels) {
  target.resize(channels, std::vector<double>(count.size(), 0));
  achieved.resize(channels, std::vector<double>(count.size(), 0));
}

void DitherQuality::widenAll() {
  const int C = channels_.count();
  target_.resize(C, 0), achieved_.resize(C, 0);
  error2d_.resize(C, 0), windows2d_.resize(C, 0), error3d_.resize(C, 0), windows3d_.resize(C, 0);
  layer_.widen(C);
  band_.widen(C);
}

void DitherQuality::flush(Windows& w, std::vector<double>& errorSum, std::vector<double>& windowsCounted) {
  for (std::size_t i = 0; i < w.count.size(); ++i) {
    if (w.count[i] == 0) continue;
    for (int c = 0; c < channels_.count(); ++c) {
      errorSum[c] += std::abs(w.target[c][i] - w.achieved[c][i]) / w.count[i];
      windowsCounted[c] += 1;
      w.target[c][i] = w.achieved[c][i] = 0;
    }
    w.count[i] = 0;
  }
}

void DitherQuality::addSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                            std::span<const std::uint8_t> slots) {
  if (nx_ == 0) {
    nx_ = shape.nx, ny_ = shape.ny;
  } else if (nx_ != shape.nx || ny_ != shape.ny) {
    throw std::invalid_argument("DitherQuality: slabs of one print must share nx and ny");
  }
  channels_.addFrom(mixtures);
  const std::size_t wx = (nx_ + kWindow - 1) / kWindow, wy = (ny_ + kWindow - 1) / kWindow;
  if (layer_.count.empty()) layer_.reset(wx * wy, channels_.count()), band_.reset(wx * wy, channels_.count());
  widenAll();
  const std::size_t layerSize = std::size_t(nx_) * ny_;
  for (int z = 0; z < shape.nz; ++z) {
    const int band = (shape.firstLayer + z) / kWindow;
    if (band != band_index_) {
      flush(band_, error3d_, windows3d_);
      band_index_ = band;
    }
    // Rows of windows in parallel: each touches only its own windows, and
    // its share of the totals is added in row order, so the report does
    // not depend on the thread count.
    std::vector<Totals> rows(wy, Totals{0, std::vector<double>(channels_.count(), 0.0),
                                        std::vector<double>(channels_.count(), 0.0)});
    tbb::parallel_for(std::size_t(0), wy, [&](std::size_t row) {
      Totals& t = rows[row];
      for (int y = int(row) * kWindow; y < std::min(ny_, int(row + 1) * kWindow); ++y)
        for (int x = 0; x < nx_; ++x) {
          const std::size_t v = z * layerSize + std::size_t(y) * nx_ + x;
          const auto materials = mixtures.materials(v);
          if (materials.empty()) continue;
          const std::size_t w = row * wx + x / kWindow;
          const auto quantities = mixtures.quantities(v);
          ++t.voxels;
          layer_.count[w] += 1, band_.count[w] += 1;
          for (std::size_t i = 0; i < materials.size(); ++i) {
            const int c = channels_.channelOf(materials[i]);
            t.target[c] += quantities[i];
            layer_.target[c][w] += quantities[i];
            band_.target[c][w] += quantities[i];
          }
          // A slot outside the voxel's mixture still counts as achieved.
          const int got = slots[v] ? channels_.channelOf(slots[v]) : -1;
          if (got >= 0) t.achieved[got] += 1, layer_.achieved[got][w] += 1, band_.achieved[got][w] += 1;
        }
    });
    for (const Totals& t : rows) {
      voxels_ += t.voxels;
      for (int c = 0; c < channels_.count(); ++c) target_[c] += t.target[c], achieved_[c] += t.achieved[c];
    }
    flush(layer_, error2d_, windows2d_);
  }
}

void DitherQuality::finish() { flush(band_, error3d_, windows3d_); }

std::vector<DitherQuality::Material> DitherQuality::materials() const {
  std::vector<Material> out;
  for (int c = 0; c < channels_.count(); ++c) {
    Material m;
    m.slot = channels_.slotOf(c);
    if (voxels_) m.targetFraction = target_[c] / voxels_, m.achievedFraction = achieved_[c] / voxels_;
    if (windows2d_[c]) m.localError2d = error2d_[c] / windows2d_[c];
    if (windows3d_[c]) m.localError3d = error3d_[c] / windows3d_[c];
    out.push_back(m);
  }
  return out;
}

nlohmann::json DitherQuality::toJson() const {
  nlohmann::json list = nlohmann::json::array();
  double mean2d = 0, mean3d = 0;
  const auto ms = materials();
  for (const Material& m : ms) {
    list.push_back({{"slot", m.slot},
                    {"target", m.targetFraction},
                    {"achieved", m.achievedFraction},
                    {"localError8x8", m.localError2d},
                    {"localError8x8x8", m.localError3d}});
    mean2d += m.localError2d / ms.size();
    mean3d += m.localError3d / ms.size();
  }
  return {{"voxels", voxels_}, {"materials", list}, {"localError8x8", mean2d}, {"localError8x8x8", mean3d}};
}

}  // namespace openfab::dither
