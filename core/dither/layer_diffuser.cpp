#include "core/dither/layer_diffuser.h"

#include <bit>

namespace openfab::dither {
namespace {

struct Tap {
  int dx, dy;
  float weight;
};
// Floyd-Steinberg, dx along the scan direction: 7 ahead, 3/5/1 on the next row.
constexpr Tap kLayerTaps[] = {{1, 0, 7}, {-1, 1, 3}, {0, 1, 5}, {1, 1, 1}};
// Next layer: binomial 3x3 centred under the voxel, dx along +x.
constexpr Tap kVolumeTaps[] = {{-1, -1, 1}, {0, -1, 2}, {1, -1, 1}, {-1, 0, 2}, {0, 0, 4},
                               {1, 0, 2},   {-1, 1, 1}, {0, 1, 2},  {1, 1, 1}};
// Volume mode: the rest goes up a layer. With half or more going up, the
// first layers of a region under-produce (their own error cannot reach the
// threshold) and the next ones over-produce, an oscillation between layers
// that decays slowly; a quarter up keeps layers within a few percent.
constexpr float kInLayerShare = 0.75f;

// Whether a tap offset stays inside the layer, given which sides of the
// cell have a neighbour (bit 0: the lower side, bit 1: the upper side).
bool inside(int d, int sides) { return d == 0 || (d < 0 ? sides & 1 : sides & 2); }

}  // namespace

LayerDiffuser::LayerDiffuser(const engine::MixtureGrid& mixtures, const MaterialChannels& channels, int nx, int ny,
                             ErrorCells* plane)
    : mix_(mixtures), channels_(channels), nx_(nx), ny_(ny), plane_(plane), e_(channels.count(), 0.f) {
  // The weights are the ones a voxel would compute from its neighbours,
  // in the same float operations, so tables and direct sums agree exactly.
  const float share = plane ? kInLayerShare : 1.f;
  for (int solid = 0; solid < 16; ++solid) {
    float total = 0;
    for (int t = 0; t < 4; ++t)
      if (solid >> t & 1) total += kLayerTaps[t].weight;
    for (int t = 0; t < 4; ++t) layerWeight_[solid][t] = total > 0 ? share * kLayerTaps[t].weight / total : 0.f;
  }
  for (int anySolid = 0; anySolid < 2; ++anySolid) {
    const float layerShare = anySolid ? kInLayerShare : 0.f;
    for (int xs = 0; xs < 4; ++xs)
      for (int ys = 0; ys < 4; ++ys) {
        float total = 0;
        for (const Tap& t : kVolumeTaps)
          if (inside(t.dx, xs) && inside(t.dy, ys)) total += t.weight;
        for (int t = 0; t < 9; ++t) upWeight_[anySolid][xs][ys][t] = (1 - layerShare) * kVolumeTaps[t].weight / total;
      }
  }
  const int C = channels.count();
  cur_.reset(nx, C);
  next_.reset(nx, C);
  if (plane) {
    pendCur_.reset(nx, C);
    pendNext_.reset(nx, C);
  }
}

void LayerDiffuser::begin(std::size_t base, int globalLayer, float* debt, std::uint8_t* out) {
  base_ = base;
  layer_ = globalLayer;
  debt_ = debt;
  out_ = out;
}

void LayerDiffuser::rows(int y0, int y1) {
  if (plane_)
    scan<true>(y0, y1);
  else
    scan<false>(y0, y1);
}

template <bool kVolume>
void LayerDiffuser::scan(int y0, int y1) {
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* row = out_ + std::size_t(y) * nx_;
    if ((y + layer_) & 1)
      for (int x = nx_ - 1; x >= 0; --x) row[x] = visit<kVolume, -1>(x, y);
    else
      for (int x = 0; x < nx_; ++x) row[x] = visit<kVolume, 1>(x, y);
    // Every cell of the row was visited, hence cleared: the buffers of
    // this row serve the row after next.
    std::swap(cur_, next_);
    if (kVolume) std::swap(pendCur_, pendNext_);
  }
}

template <bool kVolume, int kDir>
engine::MaterialSlot LayerDiffuser::visit(int x, int y) {
  const std::size_t cell = std::size_t(y) * nx_ + x;
  const std::size_t v = base_ + cell;
  const int n = mix_.size(v);
  const engine::MaterialSlot* materials = mix_.materials(v).data();
  ChannelMask own = 0;
  for (int i = 0; i < n; ++i) own |= ChannelMask(1) << channels_.channelOf(materials[i]);
  float* e = e_.data();
  ChannelMask arrived = cur_.drainInto(x, e);
  if (kVolume) {
    arrived |= plane_->drainInto(cell, e);
    plane_->moveFrom(cell, pendCur_, x);  // error this layer already sent up to this cell
  }
  // A voxel only holds error of its own materials: the rest goes to the
  // debt, and it takes the debt of its own materials.
  for (ChannelMask b = arrived & ~own; b; b &= b - 1) {
    const int c = std::countr_zero(b);
    debt_[c] += e[c];
    e[c] = 0;
  }
  if (n == 0) return 0;  // void
  int list[engine::kMaxMaterialsPerVoxel];
  int k = 0;
  for (ChannelMask b = own; b; b &= b - 1) {
    const int c = std::countr_zero(b);
    e[c] += debt_[c];
    debt_[c] = 0;
    list[k++] = c;
  }
  const engine::Shares quantities = mix_.quantities(v);
  int best = channels_.channelOf(materials[0]);
  e[best] += quantities[0];
  float bestValue = e[best];
  engine::MaterialSlot bestSlot = materials[0];
  for (int i = 1; i < n; ++i) {
    const int c = channels_.channelOf(materials[i]);
    e[c] += quantities[i];
    // Ties go to the lower slot, whatever order the volume stage listed
    // the materials in. The choice is as good as random (it is the
    // dither), so it is made with selects rather than a branch.
    const bool better = e[c] > bestValue || (e[c] == bestValue && materials[i] < bestSlot);
    best = better ? c : best;
    bestValue = better ? e[c] : bestValue;
    bestSlot = better ? materials[i] : bestSlot;
  }
  e[best] -= 1;
  // The error to send, copied out of e_ so that the compiler need not
  // reload it after every store into a cell.
  float sent[engine::kMaxMaterialsPerVoxel];
  for (int i = 0; i < k; ++i) sent[i] = e[list[i]], e[list[i]] = 0;
  spread<kVolume, kDir>(x, y, own, list, sent, k);
  return bestSlot;
}

template <bool kVolume, int kDir>
void LayerDiffuser::spread(int x, int y, ChannelMask own, const int* list, const float* e, int n) {
  const std::size_t cell = std::size_t(y) * nx_ + x;
  const int ahead = x + kDir, behind = x - kDir;
  const bool aheadIn = ahead >= 0 && ahead < nx_, behindIn = behind >= 0 && behind < nx_, below = y + 1 < ny_;
  const int solid = (aheadIn && this->solid(cell + kDir)) | (below && behindIn && this->solid(cell + nx_ - kDir)) << 1 |
                    (below && this->solid(cell + nx_)) << 2 | (below && aheadIn && this->solid(cell + nx_ + kDir)) << 3;
  if (solid) {
    const float* w = layerWeight_[solid];
    if (solid & 1) cur_.add(ahead, own, list, e, n, w[0]);
    if (solid & 2) next_.add(behind, own, list, e, n, w[1]);
    if (solid & 4) next_.add(x, own, list, e, n, w[2]);
    if (solid & 8) next_.add(ahead, own, list, e, n, w[3]);
  } else if (!kVolume) {
    for (int i = 0; i < n; ++i) debt_[list[i]] += e[i];  // no neighbour can take it
  }
  if (!kVolume) return;
  const int xs = (x > 0) | (x + 1 < nx_) << 1, ys = (y > 0) | (y + 1 < ny_) << 1;
  const float* w = upWeight_[solid != 0][xs][ys];
  // Cells of the plane this layer has read take the error directly; the
  // others keep it pending until they are read. Away from the layer's
  // edges (nearly every voxel) all nine taps exist.
  auto up = [&](int t) {
    const Tap& tap = kVolumeTaps[t];
    if (tap.dy < 0 || (tap.dy == 0 && tap.dx * kDir <= 0))
      plane_->add(cell + std::ptrdiff_t(tap.dy) * nx_ + tap.dx, own, list, e, n, w[t]);
    else
      (tap.dy == 0 ? pendCur_ : pendNext_).add(x + tap.dx, own, list, e, n, w[t]);
  };
  if (xs == 3 && ys == 3) {
    for (int t = 0; t < 9; ++t) up(t);
    return;
  }
  for (int t = 0; t < 9; ++t)
    if (inside(kVolumeTaps[t].dx, xs) && inside(kVolumeTaps[t].dy, ys)) up(t);
}

}  // namespace openfab::dither
