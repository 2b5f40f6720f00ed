#include "core/dither/layer_diffuser.h"

#include <algorithm>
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
                             ErrorPlane* plane)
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
  // Up-taps: a voxel's error times upScale_ is what each of its 3x3
  // cells above gets per unit of binomial weight (the rows' gather,
  // ErrorCells::setBinomial, applies the weights).
  for (int anySolid = 0; anySolid < 2; ++anySolid) {
    const float layerShare = anySolid ? kInLayerShare : 0.f;
    for (int xs = 0; xs < 4; ++xs)
      for (int ys = 0; ys < 4; ++ys) {
        float total = 0;
        for (const Tap& t : kVolumeTaps)
          if (inside(t.dx, xs) && inside(t.dy, ys)) total += t.weight;
        upScale_[anySolid][xs][ys] = (1 - layerShare) / total;
      }
  }
  const int C = channels.count();
  cur_.reset(nx, C);
  next_.reset(nx, C);
  if (plane) {
    for (ErrorCells& row : up_) row.reset(nx + 2, C);
    for (ErrorCells& row : across_) row.reset(nx, C);
    zero_.reset(nx, C);
  }
}

void LayerDiffuser::begin(std::size_t base, int globalLayer, float* debt, std::uint8_t* out) {
  base_ = base;
  layer_ = globalLayer;
  debt_ = debt;
  out_ = out;
}

void LayerDiffuser::rows(int y0, int y1) {
  switch (channels_.count()) {
    case 1: return scanChannels<1>(y0, y1);
    case 2: return scanChannels<2>(y0, y1);
    case 3: return scanChannels<3>(y0, y1);
    case 4: return scanChannels<4>(y0, y1);
    default: return scanChannels<0>(y0, y1);
  }
}

template <int kDense>
void LayerDiffuser::scanChannels(int y0, int y1) {
  static_assert(kDense <= ErrorCells::kMaxDenseChannels);
  if (plane_)
    scan<true, kDense>(y0, y1);
  else
    scan<false, kDense>(y0, y1);
}

template <bool kVolume, int kDense>
void LayerDiffuser::scan(int y0, int y1) {
  // A dense print's debt lives in locals for the scan, which the compiler
  // keeps in registers: through debt_ it would reload it after every store
  // into a cell, which might alias it.
  float local[kDense > 0 ? kDense : 1];
  float* debt = debt_;
  if constexpr (kDense > 0) {
    std::copy_n(debt_, kDense, local);
    debt = local;
  }
  for (int y = y0; y < y1; ++y) {
    if (kVolume) upSent_[y % 3] = false;
    std::uint8_t* row = out_ + std::size_t(y) * nx_;
    if ((y + layer_) & 1)
      scanRow<kVolume, -1, kDense>(y, debt, row);
    else
      scanRow<kVolume, 1, kDense>(y, debt, row);
    // Every cell of the row was visited, hence cleared: the buffers of
    // this row serve the row after next.
    std::swap(cur_, next_);
    if (kVolume) sendUp(y);
  }
  if constexpr (kDense > 0) std::copy_n(local, kDense, debt_);
}

template <bool kVolume, int kDir, int kDense>
void LayerDiffuser::scanRow(int y, float* debt, std::uint8_t* __restrict row) {
  const std::size_t first = base_ + std::size_t(y) * nx_;
  const int end = kDir > 0 ? nx_ : -1;
  for (int x = kDir > 0 ? 0 : nx_ - 1; x != end;) {
    if (kDense == 0 || mix_.size(first + x) > 0) {
      row[x] = visit<kVolume, kDir, kDense>(x, y, debt);
      x += kDir;
      continue;
    }
    // A run of void (a dense print: whole rows and spans outside objects).
    int stop = x;
    if constexpr (kDir > 0)
      stop = int(mix_.nextSolid(first + x, first + nx_) - first);
    else
      while (stop != end && mix_.size(first + stop) == 0) --stop;
    const int lo = kDir > 0 ? x : stop + 1, hi = kDir > 0 ? stop : x + 1;
    std::fill(row + lo, row + hi, std::uint8_t(0));
    skipVoid<kVolume, kDir, kDense>(y, lo, hi, debt);
    x = stop;
  }
}

template <bool kVolume, int kDir, int kDense>
void LayerDiffuser::skipVoid(int y, int lo, int hi, float* debt) {
  // What visit() does for each void voxel: in-layer error never reaches a
  // void cell (neighbours send only to solid ones), the error from below
  // goes to the debt in scan order, and nothing is sent up.
  if (!kVolume) return;
  up_[y % 3].clear(std::size_t(lo) + 1, std::size_t(hi) + 1);
  if (plane_->zeroRows[y]) return;
  const std::size_t row = std::size_t(y) * nx_;
  for (int x = kDir > 0 ? lo : hi - 1; x != (kDir > 0 ? hi : lo - 1); x += kDir) {
    float e[kDense > 0 ? kDense : 1] = {};
    plane_->cells.readDense<kDense>(row + x, e);
    for (int c = 0; c < kDense; ++c) debt[c] += e[c];
  }
}

template <bool kVolume, int kDir, int kDense>
[[gnu::always_inline]] inline engine::MaterialSlot LayerDiffuser::visit(int x, int y, float* debt) {
  const std::size_t cell = std::size_t(y) * nx_ + x;
  const std::size_t v = base_ + cell;
  const int n = mix_.size(v);
  const engine::MaterialSlot* materials = mix_.materials(v).data();
  const engine::Shares quantities = mix_.quantities(v);
  ChannelMask own = 0;
  for (int i = 0; i < n; ++i) own |= ChannelMask(1) << channels_.channelOf(materials[i]);
  // A voxel only holds error of its own materials: the rest goes to the
  // debt, and it takes the debt of its own materials. It takes, among its
  // own materials, the one with the largest corrected quantity; ties go to
  // the lower slot, whatever order the volume stage listed the materials
  // in. The choice is as good as random (it is the dither), so it is made
  // with selects rather than branches.
  //
  // `sent` is the error to send: dense, every channel (those not the
  // voxel's are zero); sparse, the voxel's channels in list order.
  float sent[engine::kMaxMaterialsPerVoxel];
  int list[engine::kMaxMaterialsPerVoxel];
  int k = 0;
  engine::MaterialSlot bestSlot = 0;
  if constexpr (kDense > 0) {
    // Every index into the locals is a constant, so they stay in
    // registers (a store by a computed index and a wider load after it
    // stall on store forwarding).
    // Void voxels never get here: scanRow hands them to skipVoid.
    float e[kDense] = {};
    cur_.drainDense<kDense>(x, e);
    if (kVolume) plane_->cells.readDense<kDense>(cell, e);  // rewritten once this layer's rows around it are done
    float q[kDense] = {};
    for (int i = 0; i < n; ++i) {
      const int ch = channels_.channelOf(materials[i]);
      for (int c = 0; c < kDense; ++c) q[c] = ch == c ? quantities[i] : q[c];
    }
    float bestValue = 0;
    int best = -1;
    for (int c = 0; c < kDense; ++c) {
      const bool mine = own >> c & 1;
      debt[c] += mine ? 0.f : e[c];
      e[c] = mine ? (e[c] + debt[c]) + q[c] : 0.f;
      debt[c] = mine ? 0.f : debt[c];
      const engine::MaterialSlot slot = channels_.slotOf(c);
      const bool better = mine && (best < 0 || e[c] > bestValue || (e[c] == bestValue && slot < bestSlot));
      best = better ? c : best;
      bestValue = better ? e[c] : bestValue;
      bestSlot = better ? slot : bestSlot;
    }
    for (int c = 0; c < kDense; ++c) sent[c] = c == best ? e[c] - 1 : e[c];
  } else {
    float* e = e_.data();
    ChannelMask arrived = cur_.drainInto(x, e);
    if (kVolume) arrived |= plane_->cells.drainInto(cell, e);
    for (ChannelMask b = arrived & ~own; b; b &= b - 1) {
      const int c = std::countr_zero(b);
      debt[c] += e[c];
      e[c] = 0;
    }
    if (n == 0) {
      if (kVolume) up_[y % 3].clear(x + 1);
      return 0;
    }
    for (ChannelMask b = own; b; b &= b - 1) {
      const int c = std::countr_zero(b);
      e[c] += debt[c];
      debt[c] = 0;
      list[k++] = c;
    }
    int best = channels_.channelOf(materials[0]);
    e[best] += quantities[0];
    float bestValue = e[best];
    bestSlot = materials[0];
    for (int i = 1; i < n; ++i) {
      const int c = channels_.channelOf(materials[i]);
      e[c] += quantities[i];
      const bool better = e[c] > bestValue || (e[c] == bestValue && materials[i] < bestSlot);
      best = better ? c : best;
      bestValue = better ? e[c] : bestValue;
      bestSlot = better ? materials[i] : bestSlot;
    }
    e[best] -= 1;
    // Copied out of e_ so that the compiler need not reload it after every
    // store into a cell; e_ is left zero for the next voxel.
    for (int i = 0; i < k; ++i) sent[i] = e[list[i]], e[list[i]] = 0;
  }
  spread<kVolume, kDir, kDense>(x, y, own, list, sent, k, debt);
  return bestSlot;
}

template <bool kVolume, int kDir, int kDense>
[[gnu::always_inline]] inline void LayerDiffuser::spread(int x, int y, ChannelMask own, const int* list,
                                                          const float* e, int n, float* debt) {
  const std::size_t cell = std::size_t(y) * nx_ + x;
  auto send = [&](ErrorCells& to, std::size_t at, float w) {
    if constexpr (kDense > 0)
      to.addDense<kDense>(at, e, w);
    else
      to.add(at, own, list, e, n, w);
  };
  const int ahead = x + kDir, behind = x - kDir;
  const bool aheadIn = ahead >= 0 && ahead < nx_, behindIn = behind >= 0 && behind < nx_, below = y + 1 < ny_;
  const int solid = (aheadIn && this->solid(cell + kDir)) | (below && behindIn && this->solid(cell + nx_ - kDir)) << 1 |
                    (below && this->solid(cell + nx_)) << 2 | (below && aheadIn && this->solid(cell + nx_ + kDir)) << 3;
  if (solid) {
    const float* w = layerWeight_[solid];
    if (solid & 1) send(cur_, ahead, w[0]);
    if (solid & 2) send(next_, behind, w[1]);
    if (solid & 4) send(next_, x, w[2]);
    if (solid & 8) send(next_, ahead, w[3]);
  } else if (!kVolume) {
    // No neighbour can take it.
    if constexpr (kDense > 0)
      for (int c = 0; c < kDense; ++c) debt[c] += e[c];
    else
      for (int i = 0; i < n; ++i) debt[list[i]] += e[i];
  }
  if (!kVolume) return;
  // Up: the voxel's share for the next layer waits in its row's buffer
  // until sendUp() gathers the rows into the plane.
  const int xs = (x > 0) | (x + 1 < nx_) << 1, ys = (y > 0) | (y + 1 < ny_) << 1;
  const float scale = upScale_[solid != 0][xs][ys];
  if constexpr (kDense > 0)
    up_[y % 3].assignDense<kDense>(x + 1, e, scale);
  else
    up_[y % 3].assign(x + 1, own, list, e, n, scale);
  upSent_[y % 3] = true;
}

void LayerDiffuser::sendUp(int y) {
  // Rows y-2..y are in the buffers; rows outside the layer send nothing.
  auto anySent = [&](int row) { return row >= 0 && row < ny_ && upSent_[row % 3]; };
  // Row y is done: its sums along x serve plane rows y-1..y+1. A row that
  // sent nothing holds zeros, and zero_ stands for it.
  if (upSent_[y % 3]) across_[y % 3].setRowSums(up_[y % 3]);
  auto sums = [&](int row) -> const ErrorCells& { return anySent(row) ? across_[row % 3] : zero_; };
  const std::size_t nx = nx_;
  // This layer has read plane row y-1 (and, after its last row, row y):
  // it now takes what this layer sends up.
  auto write = [&](int row) {
    const bool zero = !anySent(row - 1) && !anySent(row) && !anySent(row + 1);
    if (zero)
      plane_->cells.clear(row * nx, (row + 1) * nx);
    else
      plane_->cells.setColumnSums(row * nx, nx, sums(row - 1), sums(row), sums(row + 1));
    plane_->zeroRows[row] = zero;
  };
  if (y >= 1) write(y - 1);
  if (y == ny_ - 1) write(y);
}

}  // namespace openfab::dither
