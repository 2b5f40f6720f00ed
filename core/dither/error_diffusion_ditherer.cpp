#include "core/dither/error_diffusion_ditherer.h"

#include <algorithm>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace openfab::dither {
namespace {

struct Tap {
  int dx, dy;  // dx along the scan direction
  float weight;
};
// Floyd-Steinberg: 7 ahead, 3/5/1 on the next row.
constexpr Tap kLayerTaps[] = {{1, 0, 7}, {-1, 1, 3}, {0, 1, 5}, {1, 1, 1}};
// Next layer: binomial 3x3, centred under the voxel.
constexpr Tap kVolumeTaps[] = {{-1, -1, 1}, {0, -1, 2}, {1, -1, 1}, {-1, 0, 2}, {0, 0, 4},
                               {1, 0, 2},   {-1, 1, 1}, {0, 1, 2},  {1, 1, 1}};
// Volume mode: the rest goes up a layer. With half or more going up, the
// first layers of a region under-produce (their own error cannot reach the
// threshold) and the next ones over-produce, an oscillation between layers
// that decays slowly; a quarter up keeps layers within a few percent.
constexpr float kInLayerShare = 0.75f;

// Diffuses one layer. Row buffers: `cur`/`next` carry in-layer error for
// this row and the next. In Volume mode `plane` holds, on entry, the error
// sent up from the layer below; it is overwritten cell by cell, right after
// each cell is read, with the error this layer sends up. Error bound for a
// cell of this plane that has not been read yet waits in `pendCur` (this
// row, ahead of the scan) or `pendNext` (next row).
class LayerDiffuser {
 public:
  LayerDiffuser(const engine::MixtureGrid& mix, const MaterialChannels& channels, int nx, int ny)
      : mix_(mix), channels_(channels), nx_(nx), ny_(ny), C_(channels.count()),
        cur_(std::size_t(nx) * C_), next_(cur_.size()), error_(C_) {}

  // `debt` (one float per channel) carries error that found no voxel able
  // to take it; it persists across calls.
  void run(std::size_t base, int globalLayer, float* plane, float* debt, std::span<std::uint8_t> out) {
    base_ = base;
    plane_ = plane;
    debt_ = debt;
    std::fill(cur_.begin(), cur_.end(), 0.f);
    std::fill(next_.begin(), next_.end(), 0.f);
    if (plane_) {
      pendCur_.assign(cur_.size(), 0.f);
      pendNext_.assign(cur_.size(), 0.f);
    }
    for (int y = 0; y < ny_; ++y) {
      const int dir = ((y + globalLayer) & 1) ? -1 : 1;
      for (int i = 0; i < nx_; ++i) {
        const int x = dir > 0 ? i : nx_ - 1 - i;
        out[std::size_t(y) * nx_ + x] = visit(x, y, dir);
      }
      std::swap(cur_, next_);
      std::fill(next_.begin(), next_.end(), 0.f);
      if (plane_) {
        std::swap(pendCur_, pendNext_);
        std::fill(pendNext_.begin(), pendNext_.end(), 0.f);
      }
    }
  }

 private:
  bool solid(int x, int y) const {
    return x >= 0 && x < nx_ && y >= 0 && y < ny_ && mix_.size(base_ + std::size_t(y) * nx_ + x) > 0;
  }

  engine::MaterialSlot visit(int x, int y, int dir) {
    float* e = error_.data();
    float* carried = &cur_[std::size_t(x) * C_];
    for (int c = 0; c < C_; ++c) e[c] = carried[c], carried[c] = 0;
    if (plane_) {
      float* up = &plane_[(std::size_t(y) * nx_ + x) * C_];
      float* pend = &pendCur_[std::size_t(x) * C_];
      for (int c = 0; c < C_; ++c) e[c] += up[c], up[c] = pend[c], pend[c] = 0;
    }
    const std::size_t v = base_ + std::size_t(y) * nx_ + x;
    const auto materials = mix_.materials(v);
    // A voxel only holds error of its own materials: the rest goes to the
    // debt, and it takes the debt of its own materials.
    std::uint64_t own = 0;
    for (engine::MaterialSlot m : materials) own |= std::uint64_t(1) << channels_.channelOf(m);
    for (int c = 0; c < C_; ++c) {
      if (own >> c & 1) {
        e[c] += debt_[c], debt_[c] = 0;
      } else {
        debt_[c] += e[c], e[c] = 0;
      }
    }
    if (materials.empty()) return 0;  // void
    const auto quantities = mix_.quantities(v);
    int best = -1;
    float bestValue = 0;
    for (std::size_t i = 0; i < materials.size(); ++i) {
      const int c = channels_.channelOf(materials[i]);
      e[c] += quantities[i];
      if (best < 0 || e[c] > bestValue || (e[c] == bestValue && materials[i] < channels_.slotOf(best))) {
        best = c;
        bestValue = e[c];
      }
    }
    e[best] -= 1;
    spread(x, y, dir);
    return channels_.slotOf(best);
  }

  void spread(int x, int y, int dir) {
    float layerWeight = 0;
    for (const Tap& t : kLayerTaps)
      if (solid(x + t.dx * dir, y + t.dy)) layerWeight += t.weight;
    const float layerShare = plane_ ? (layerWeight > 0 ? kInLayerShare : 0.f) : 1.f;
    if (layerWeight == 0 && !plane_) addTo(debt_, 1);
    if (layerWeight > 0)
      for (const Tap& t : kLayerTaps) {
        const int tx = x + t.dx * dir;
        if (!solid(tx, y + t.dy)) continue;
        add(t.dy == 0 ? cur_ : next_, std::size_t(tx) * C_, layerShare * t.weight / layerWeight);
      }
    if (!plane_) return;
    float upWeight = 0;
    for (const Tap& t : kVolumeTaps)
      if (x + t.dx >= 0 && x + t.dx < nx_ && y + t.dy >= 0 && y + t.dy < ny_) upWeight += t.weight;
    for (const Tap& t : kVolumeTaps) {
      const int tx = x + t.dx, ty = y + t.dy;
      if (tx < 0 || tx >= nx_ || ty < 0 || ty >= ny_) continue;
      const float w = (1 - layerShare) * t.weight / upWeight;
      const bool read = ty < y || (ty == y && (tx - x) * dir <= 0);  // plane cell already consumed
      if (read)
        addTo(&plane_[(std::size_t(ty) * nx_ + tx) * C_], w);
      else
        add(ty == y ? pendCur_ : pendNext_, std::size_t(tx) * C_, w);
    }
  }

  void add(std::vector<float>& row, std::size_t at, float w) { addTo(&row[at], w); }
  void addTo(float* dst, float w) {
    for (int c = 0; c < C_; ++c) dst[c] += w * error_[c];
  }

  const engine::MixtureGrid& mix_;
  const MaterialChannels& channels_;
  int nx_, ny_, C_;
  std::size_t base_ = 0;
  float* plane_ = nullptr;
  float* debt_ = nullptr;
  std::vector<float> cur_, next_, pendCur_, pendNext_, error_;
};

}  // namespace

ErrorDiffusionDitherer::ErrorDiffusionDitherer(DiffusionMode mode, int expectedMaterials)
    : mode_(mode), expectedMaterials_(std::max(1, expectedMaterials)) {}

std::string ErrorDiffusionDitherer::name() const {
  return mode_ == DiffusionMode::Layer ? "floyd-steinberg" : "error-diffusion-3d";
}

std::size_t ErrorDiffusionDitherer::bytesFor(const SlabShape& shape) const {
  const std::size_t C = std::max(channels_.count(), expectedMaterials_);
  const std::size_t row = std::size_t(shape.nx) * C * sizeof(float);
  if (mode_ == DiffusionMode::Layer) return 2 * row * std::size_t(std::max(1, shape.nz));
  return std::size_t(shape.ny) * row + 4 * row;
}

void ErrorDiffusionDitherer::preparePlane(const SlabShape& shape) {
  const int C = channels_.count();
  const std::size_t cells = std::size_t(shape.nx) * shape.ny;
  if (shape.nx != planeNx_ || shape.ny != planeNy_ || shape.firstLayer != nextLayer_) {
    // A new print, or layers skipped: errors from elsewhere do not apply.
    plane_.assign(cells * C, 0.f);
    plane_.shrink_to_fit();
    debt_.assign(C, 0.f);
  } else if (C != planeChannels_) {
    // A material appeared: widen every cell, keeping the carried errors.
    std::vector<float> wider(cells * C, 0.f);
    for (std::size_t i = 0; i < cells; ++i)
      std::copy_n(&plane_[i * planeChannels_], planeChannels_, &wider[i * C]);
    plane_ = std::move(wider);
    debt_.resize(C, 0.f);
  }
  planeNx_ = shape.nx;
  planeNy_ = shape.ny;
  planeChannels_ = C;
}

void ErrorDiffusionDitherer::ditherSlab(const engine::MixtureGrid& mixtures, const SlabShape& shape,
                                        std::span<std::uint8_t> slots) {
  const std::size_t layer = std::size_t(shape.nx) * shape.ny;
  if (mixtures.voxelCount() != layer * shape.nz || slots.size() != layer * shape.nz)
    throw std::invalid_argument("ditherSlab: grid, shape and output sizes differ");
  channels_.addFrom(mixtures);
  if (channels_.count() == 0) {  // all void
    std::fill(slots.begin(), slots.end(), 0);
    nextLayer_ = -1;
    return;
  }
  if (mode_ == DiffusionMode::Layer) {
    tbb::parallel_for(tbb::blocked_range<int>(0, shape.nz, 1), [&](const tbb::blocked_range<int>& r) {
      LayerDiffuser diffuser(mixtures, channels_, shape.nx, shape.ny);
      std::vector<float> debt(channels_.count());
      for (int z = r.begin(); z != r.end(); ++z) {
        std::fill(debt.begin(), debt.end(), 0.f);  // layers are independent
        diffuser.run(z * layer, shape.firstLayer + z, nullptr, debt.data(), slots.subspan(z * layer, layer));
      }
    });
    return;
  }
  preparePlane(shape);
  LayerDiffuser diffuser(mixtures, channels_, shape.nx, shape.ny);
  for (int z = 0; z < shape.nz; ++z)
    diffuser.run(z * layer, shape.firstLayer + z, plane_.data(), debt_.data(), slots.subspan(z * layer, layer));
  nextLayer_ = shape.firstLayer + shape.nz;
}

}  // namespace openfab::dither
