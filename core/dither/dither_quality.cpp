#include "core/dither/dither_quality.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

namespace openfab::dither {

namespace {
constexpr std::uint64_t kUnits = engine::Shares::kUnits;
}  // namespace

void DitherQuality::Windows::reset(std::size_t windows, int c) {
  channels = c;
  count.assign(windows, 0);
  target.assign(windows * c, 0);
  achieved.assign(windows * c, 0);
}

void DitherQuality::Windows::widen(int c) {
  if (c == channels) return;
  std::vector<std::uint32_t> t(count.size() * c, 0), a(count.size() * c, 0);
  for (std::size_t w = 0; w < count.size(); ++w)
    for (int k = 0; k < channels; ++k) t[w * c + k] = target[w * channels + k], a[w * c + k] = achieved[w * channels + k];
  target = std::move(t), achieved = std::move(a);
  channels = c;
}

void DitherQuality::widenAll() {
  const int C = channels_.count();
  target_.resize(C, 0), achieved_.resize(C, 0);
  error2d_.resize(C, 0), windows2d_.resize(C, 0), error3d_.resize(C, 0), windows3d_.resize(C, 0);
  layer_.widen(C);
  band_.widen(C);
}

void DitherQuality::flush(Windows& w, std::vector<double>& errorSum, std::vector<double>& windowsCounted) {
  const int C = w.channels;
  for (std::size_t i = 0; i < w.count.size(); ++i) {
    if (w.count[i] == 0) continue;
    for (int c = 0; c < C; ++c) {
      const double target = double(w.target[i * C + c]) / kUnits, achieved = double(w.achieved[i * C + c]);
      errorSum[c] += std::abs(target - achieved) / w.count[i];
      windowsCounted[c] += 1;
      w.target[i * C + c] = w.achieved[i * C + c] = 0;
    }
    w.count[i] = 0;
  }
}

void DitherQuality::addLayerToBand() {
  const int C = layer_.channels;
  for (std::size_t i = 0; i < layer_.count.size(); ++i) {
    // A window without solid voxels holds no units (most windows of a
    // layer through a few small parts).
    if (layer_.count[i] == 0) continue;
    voxels_ += layer_.count[i];
    band_.count[i] += layer_.count[i];
    for (int c = 0; c < C; ++c) {
      target_[c] += layer_.target[i * C + c], achieved_[c] += layer_.achieved[i * C + c];
      band_.target[i * C + c] += layer_.target[i * C + c], band_.achieved[i * C + c] += layer_.achieved[i * C + c];
    }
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
    // Rows of windows in parallel: each touches only its own windows.
    tbb::parallel_for(std::size_t(0), wy, [&](std::size_t row) {
      for (int y = int(row) * kWindow; y < std::min(ny_, int(row + 1) * kWindow); ++y) {
        const std::size_t first = z * layerSize + std::size_t(y) * nx_;
        addRow(mixtures, slots, first, first + nx_, row * wx);
      }
    });
    addLayerToBand();
    flush(layer_, error2d_, windows2d_);
  }
}

void DitherQuality::addRow(const engine::MixtureGrid& mixtures, std::span<const std::uint8_t> slots,
                           std::size_t first, std::size_t end, std::size_t window) {
  const int C = layer_.channels;
  for (std::size_t v = mixtures.nextSolid(first, end); v < end; v = mixtures.nextSolid(v, end)) {
    const std::size_t w = window + (v - first) / kWindow;
    const std::size_t stop = std::min(end, first + ((v - first) / kWindow + 1) * kWindow);
    std::uint32_t* target = layer_.target.data() + w * C;
    std::uint32_t* achieved = layer_.achieved.data() + w * C;
    const std::span<const engine::MaterialSlot> materials = mixtures.materials(v);
    // A run of the same mixture to the end of the window is summed in
    // registers and added once. Voxel by voxel, each window's sums were
    // chains of read-modify-writes through memory, every one waiting for
    // the store before it (most of the report's time on the marble table).
    std::size_t u = v;
    if (materials.size() == 1 && slots[v] == materials[0]) {
      // One material alone, dithered to itself: support, constant materials.
      const engine::MaterialSlot m = materials[0];
      while (u < stop && slots[u] == m && mixtures.holdsOnly(u, m)) ++u;
      const auto k = static_cast<std::uint32_t>(u - v);
      const int c = channels_.channelOf(m);
      target[c] += k * kUnits;
      achieved[c] += k;
    } else if (materials.size() == 2) {
      // Two materials, each voxel dithered to one of them; the second's
      // share is what the first's leaves.
      const engine::MaterialSlot a = materials[0], b = materials[1];
      std::uint32_t unitsA = 0, hitsA = 0;
      for (; u < stop && (slots[u] == a || slots[u] == b) && mixtures.holdsOnly(u, a, b); ++u)
        unitsA += mixtures.quantities(u).units(0), hitsA += slots[u] == a;
      const auto k = static_cast<std::uint32_t>(u - v);
      target[channels_.channelOf(a)] += unitsA, target[channels_.channelOf(b)] += k * kUnits - unitsA;
      achieved[channels_.channelOf(a)] += hitsA, achieved[channels_.channelOf(b)] += k - hitsA;
    }
    if (u == v) {
      const engine::Shares shares = mixtures.quantities(v);
      for (std::size_t i = 0; i < materials.size(); ++i) target[channels_.channelOf(materials[i])] += shares.units(i);
      // A slot outside the voxel's mixture still counts as achieved.
      if (slots[v]) achieved[channels_.channelOf(slots[v])] += 1;
      u = v + 1;
    }
    layer_.count[w] += static_cast<std::uint32_t>(u - v);
    v = u;
  }
}

void DitherQuality::finish() { flush(band_, error3d_, windows3d_); }

std::size_t DitherQuality::bytes() const {
  std::size_t n = 0;
  for (const Windows* w : {&layer_, &band_})
    n += w->count.capacity() * sizeof(w->count[0]) + (w->target.capacity() + w->achieved.capacity()) * sizeof(w->target[0]);
  return n;
}

std::vector<DitherQuality::Material> DitherQuality::materials() const {
  std::vector<Material> out;
  for (int c = 0; c < channels_.count(); ++c) {
    Material m;
    m.slot = channels_.slotOf(c);
    if (voxels_)
      m.targetFraction = double(target_[c]) / kUnits / voxels_, m.achievedFraction = double(achieved_[c]) / voxels_;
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
