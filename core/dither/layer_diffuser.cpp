#include "core/dither/layer_diffuser.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <tbb/task_arena.h>
#include <tbb/task_group.h>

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
    // Zero for a void tap: a dense voxel sends to all four without a
    // branch (what it sends a void cell is zero, and never read).
    for (int t = 0; t < 4; ++t)
      layerWeight_[solid][t] = (solid >> t & 1) ? share * kLayerTaps[t].weight / total : 0.f;
  }
  // Up-taps: a voxel's error times upScale_ is what each of its 3x3
  // cells above gets per unit of binomial weight (sendUp's gather,
  // ErrorCells::setRowSums and setColumnSums, applies the weights).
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
  cur_.reset(nx + 2, C);
  next_.reset(nx + 2, C);
  if (ErrorCells::isDense(C)) {
    shares_.resize(std::size_t(kInputRows) * nx * C);
    own_.resize(std::size_t(kInputRows) * nx);
    taps_.resize(std::size_t(kInputRows) * nx);
  }
  if (plane) {
    for (ErrorCells& row : up_) row.reset(nx + 2, C);
    for (ErrorCells& row : across_) row.reset(nx, C);
    zero_.reset(nx, C);
  }
}

std::size_t LayerDiffuser::inputBytes(int nx, int channels) {
  if (!ErrorCells::isDense(channels)) return 0;
  return std::size_t(kInputRows) * nx * (channels * sizeof(float) + 2);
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
  auto scanRows = [&](int a, int b) {
    for (int y = a; y < b; ++y) {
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
  };
  if constexpr (kDense == 0) {
    scanRows(y0, y1);
  } else if constexpr (kVolume) {
    // The 3D wavefront keeps the cores busy with two layers in flight:
    // each row is gathered just before its scan, while it is in cache.
    for (int y = y0; y < y1; ++y) {
      gatherRows<kDense>(y, y + 1);
      scanRows(y, y + 1);
    }
  } else {
    // The scan is serial (the debt follows it through the layer), its
    // inputs are not: on a free core the next band is gathered meanwhile,
    // which matters when a slab has fewer layers than cores, as the first
    // slice's has. Isolated, so that waiting for it never starts another
    // layer's work, and its diffuser, on this thread.
    tbb::this_task_arena::isolate([&] {
      tbb::task_group ahead;
      gatherRows<kDense>(y0, std::min(y0 + kGatherBand, y1));
      for (int band = y0; band < y1; band += kGatherBand) {
        const int next = std::min(band + kGatherBand, y1);
        if (next < y1) ahead.run([this, next, y1] { gatherRows<kDense>(next, std::min(next + kGatherBand, y1)); });
        scanRows(band, next);
        ahead.wait();
      }
    });
  }
  if constexpr (kDense > 0) std::copy_n(local, kDense, debt_);
}

template <bool kVolume, int kDir, int kDense>
void LayerDiffuser::scanRow(int y, float* debt, std::uint8_t* __restrict row) {
  const int start = kDir > 0 ? 0 : nx_ - 1, end = kDir > 0 ? nx_ : -1;
  if constexpr (kDense == 0) {
    for (int x = start; x != end; x += kDir) row[x] = visit<kVolume, kDir>(x, y, debt);
  } else {
    if (voidRow_[y % kInputRows]) {
      // A row with no solid voxel (most rows of a layer through a few
      // small parts) was not gathered: one void run.
      std::fill(row, row + nx_, std::uint8_t(0));
      skipVoid<kVolume, kDir, kDense>(y, 0, nx_, debt);
      return;
    }
    // Runs of solid voxels, and of void (spans outside objects), which
    // only skipVoid sees.
    const std::uint8_t* own = own_.data() + std::size_t(y % kInputRows) * nx_;
    for (int x = start; x != end;) {
      const bool solid = own[x] != 0;
      int stop = x;
      if (!solid) stop = voidRunEnd<kDir>(own, x, end);
      while (stop != end && (own[stop] != 0) == solid) stop += kDir;
      const int lo = kDir > 0 ? x : stop + 1, hi = kDir > 0 ? stop : x + 1;
      if (solid) {
        scanSolid<kVolume, kDir, kDense>(y, lo, hi, debt, row);
      } else {
        std::fill(row + lo, row + hi, std::uint8_t(0));
        skipVoid<kVolume, kDir, kDense>(y, lo, hi, debt);
      }
      x = stop;
    }
  }
}

template <int kDir>
int LayerDiffuser::voidRunEnd(const std::uint8_t* own, int x, int end) {
  // Eight void voxels at a time (long runs of void lie between the parts
  // of a layer); the byte loop in scanRow finds the run's exact end.
  if constexpr (kDir > 0) {
    for (std::uint64_t w; x + 8 <= end && (std::memcpy(&w, own + x, 8), w == 0);) x += 8;
  } else {
    for (std::uint64_t w; x - 7 > end && (std::memcpy(&w, own + x - 7, 8), w == 0);) x -= 8;
  }
  return x;
}

template <int C>
void LayerDiffuser::gatherRows(int y0, int y1) {
  for (int y = y0; y < y1; ++y)
    if ((y + layer_) & 1)
      gatherRow<-1, C>(y);
    else
      gatherRow<1, C>(y);
}

template <int kDir, int C>
void LayerDiffuser::gatherRow(int y) {
  const std::size_t first = base_ + std::size_t(y) * nx_, last = first + nx_;
  // A void row needs no inputs: its voxels read none (scanRow).
  const std::size_t firstSolid = mix_.nextSolid(first, last);
  voidRow_[y % kInputRows] = firstSolid == last;
  if (firstSolid == last) return;
  const std::size_t slot = std::size_t(y % kInputRows) * nx_;
  // Restrict: byte stores may alias anything, the grid's members included.
  float* __restrict shares = shares_.data() + slot * C;
  std::uint8_t* __restrict own = own_.data() + slot;
  std::uint8_t* __restrict taps = taps_.data() + slot;
  // The taps inside the row eight voxels at a time (a byte per voxel of
  // each solid neighbour's bit), the row's ends by tapsOf.
  const std::uint8_t* size = mix_.sizes() + first;
  const std::uint8_t* below = y + 1 < ny_ ? size + nx_ : nullptr;
  auto solid8 = [](const std::uint8_t* sizes) {
    std::uint64_t w;
    std::memcpy(&w, sizes, sizeof w);
    // Bit 7 of each byte: its low bits are nonzero, or its bit 7 is.
    constexpr std::uint64_t kLow = 0x7f7f7f7f7f7f7f7full;
    return ((((w & kLow) + kLow) | w) >> 7) & 0x0101010101010101ull;
  };
  int x = 1;
  for (; x + 8 < nx_; x += 8) {
    std::uint64_t t = solid8(size + x + kDir);
    if (below) t |= solid8(below + x - kDir) << 1 | solid8(below + x) << 2 | solid8(below + x + kDir) << 3;
    std::memcpy(taps + x, &t, sizeof t);
  }
  for (; x + 1 < nx_; ++x) taps[x] = static_cast<std::uint8_t>(tapsOf<kDir>(x, y));
  taps[0] = static_cast<std::uint8_t>(tapsOf<kDir>(0, y));
  taps[nx_ - 1] = static_cast<std::uint8_t>(tapsOf<kDir>(nx_ - 1, y));
  std::fill_n(own, nx_, std::uint8_t(0));
  for (std::size_t v = firstSolid; v < last; v = mix_.nextSolid(v + 1, last)) {
    const int x = int(v - first);
    const int n = size[x];  // at most C: each of its materials has a channel
    const engine::MaterialSlot* materials = mix_.materials(v).data();
    const engine::Shares quantities = mix_.quantities(v);
    float* q = shares + std::size_t(x) * C;
    unsigned mask = 0;
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) q[c] = 0.f;
#pragma GCC unroll 4
    for (int i = 0; i < C; ++i)
      if (i < n) {
        const int c = channels_.channelOf(materials[i]);
        mask |= 1u << c;
        q[c] = quantities[i];
      }
    own[x] = static_cast<std::uint8_t>(mask);
  }
}

template <bool kVolume, int kDir, int C>
void LayerDiffuser::scanSolid(int y, int lo, int hi, float* runDebt, std::uint8_t* __restrict row) {
  // Everything the loop reads besides the cells, in locals: through the
  // members, each store into a cell would make the compiler reload them.
  float* __restrict cur = cur_.data() + C;  // cell x at x * C: one cell of padding either side
  float* __restrict next = next_.data() + C;
  const std::size_t slot = std::size_t(y % kInputRows) * nx_;
  const float* __restrict shares = shares_.data() + slot * C;
  const std::uint8_t* __restrict own = own_.data() + slot;
  const std::uint8_t* __restrict taps = taps_.data() + slot;
  const float* __restrict plane = kVolume ? plane_->cells.data() + std::size_t(y) * nx_ * C : nullptr;
  float* __restrict up = kVolume ? up_[y % 3].data() + C : nullptr;  // padded like cur
  engine::MaterialSlot slotOf[C];
  for (int c = 0; c < C; ++c) slotOf[c] = channels_.slotOf(c);
  const int ys = (y > 0) | (y + 1 < ny_) << 1;
  // What the voxel behind sends ahead, in registers rather than added
  // into cur and read back by the next voxel. The voxel before a run (void
  // or outside the row) sends nothing.
  float ahead[C] = {};
  // The debt too: through the pointer it stays in memory.
  float debt[C];
  std::copy_n(runDebt, C, debt);
  for (int x = kDir > 0 ? lo : hi - 1; x != (kDir > 0 ? hi : lo - 1); x += kDir) {
    // Every index into the locals is a constant, so they stay in
    // registers (a store by a computed index and a wider load after it
    // stall on store forwarding).
    float e[C];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
      e[c] = cur[x * C + c] + ahead[c];
      cur[x * C + c] = 0;
    }
    if constexpr (kVolume) {  // rewritten once this layer's rows around it are done
#pragma GCC unroll 4
      for (int c = 0; c < C; ++c) e[c] += plane[x * C + c];
    }
    // A voxel only holds error of its own materials: the rest goes to the
    // debt, and it takes the debt of its own materials. It takes, among
    // its own materials, the one with the largest corrected quantity; ties
    // go to the lower slot, whatever order the volume stage listed the
    // materials in. The choice is as good as random (it is the dither), so
    // it is made with selects rather than branches.
    const unsigned mask = own[x];
    const float* q = shares + std::size_t(x) * C;
    float bestValue = 0;
    int best = -1;
    engine::MaterialSlot bestSlot = 0;
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
      const bool mine = mask >> c & 1;
      debt[c] += mine ? 0.f : e[c];
      e[c] = mine ? (e[c] + debt[c]) + q[c] : 0.f;
      debt[c] = mine ? 0.f : debt[c];
      // Bitwise: with || the compiler branched on each term.
      const bool better = mine & ((best < 0) | (e[c] > bestValue) | ((e[c] == bestValue) & (slotOf[c] < bestSlot)));
      best = better ? c : best;
      bestValue = better ? e[c] : bestValue;
      bestSlot = better ? slotOf[c] : bestSlot;
    }
    row[x] = bestSlot;
    float sent[C];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) sent[c] = c == best ? e[c] - 1 : e[c];
    // Floyd-Steinberg taps, in the order a voxel-by-voxel send adds them to
    // each cell: ahead, then behind, below and ahead on the next row.
    const int t = taps[x];
    const float* w = layerWeight_[t];
#pragma GCC unroll 4
    for (int c = 0; c < C; ++c) {
      ahead[c] = w[0] * sent[c];
      next[(x - kDir) * C + c] += w[1] * sent[c];
      next[x * C + c] += w[2] * sent[c];
      next[(x + kDir) * C + c] += w[3] * sent[c];
    }
    if constexpr (kVolume) {
      // Up: the voxel's share for the next layer waits in its row's
      // buffer until sendUp() gathers the rows into the plane.
      const int xs = (x > 0) | (x + 1 < nx_) << 1;
      const float scale = upScale_[t != 0][xs][ys];
  #pragma GCC unroll 4
      for (int c = 0; c < C; ++c) up[x * C + c] = scale * sent[c];
    } else if (t == 0) {
  #pragma GCC unroll 4
      for (int c = 0; c < C; ++c) debt[c] += sent[c];  // no neighbour can take it
    }
  }
  std::copy_n(debt, C, runDebt);
  if (kVolume) upSent_[y % 3] = true, upZero_[y % 3] = false;
}

template <bool kVolume, int kDir, int C>
void LayerDiffuser::skipVoid(int y, int lo, int hi, float* debt) {
  // What a voxel does at a void cell: in-layer error never reaches it
  // (what its neighbours send it is zero), the error from below goes to
  // the debt in scan order, and nothing is sent up.
  if (!kVolume) return;
  // Under void the up row is zero; a row buffer known to be zero (no
  // voxel sent into it since it was last cleared whole) is left alone.
  if (!upZero_[y % 3]) up_[y % 3].clear(std::size_t(lo) + 1, std::size_t(hi) + 1);
  if (lo == 0 && hi == nx_) upZero_[y % 3] = true;
  if (plane_->zeroRows[y]) return;
  const float* plane = plane_->cells.data() + std::size_t(y) * nx_ * C;
  for (int x = kDir > 0 ? lo : hi - 1; x != (kDir > 0 ? hi : lo - 1); x += kDir)
    for (int c = 0; c < C; ++c) debt[c] += plane[x * C + c];
}

template <bool kVolume, int kDir>
[[gnu::always_inline]] inline engine::MaterialSlot LayerDiffuser::visit(int x, int y, float* debt) {
  // A sparse print: the voxel's channels, one or two of many, by their
  // bits; the rule is scanSolid's.
  const std::size_t cell = std::size_t(y) * nx_ + x;
  const std::size_t v = base_ + cell;
  const int n = mix_.size(v);
  const engine::MaterialSlot* materials = mix_.materials(v).data();
  const engine::Shares quantities = mix_.quantities(v);
  ChannelMask own = 0;
  for (int i = 0; i < n; ++i) own |= ChannelMask(1) << channels_.channelOf(materials[i]);
  float* e = e_.data();
  ChannelMask arrived = cur_.drainInto(x + 1, e);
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
  // `sent`: the error to send, the voxel's channels in list order.
  float sent[engine::kMaxMaterialsPerVoxel];
  int list[engine::kMaxMaterialsPerVoxel];
  int k = 0;
  for (ChannelMask b = own; b; b &= b - 1) {
    const int c = std::countr_zero(b);
    e[c] += debt[c];
    debt[c] = 0;
    list[k++] = c;
  }
  int best = channels_.channelOf(materials[0]);
  e[best] += quantities[0];
  float bestValue = e[best];
  engine::MaterialSlot bestSlot = materials[0];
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
  spread<kVolume, kDir>(x, y, own, list, sent, k, debt);
  return bestSlot;
}

template <bool kVolume, int kDir>
[[gnu::always_inline]] inline void LayerDiffuser::spread(int x, int y, ChannelMask own, const int* list,
                                                          const float* e, int n, float* debt) {
  auto send = [&](ErrorCells& to, int at, float w) { to.add(at + 1, own, list, e, n, w); };
  const int taps = tapsOf<kDir>(x, y);
  if (taps) {
    const float* w = layerWeight_[taps];
    if (taps & 1) send(cur_, x + kDir, w[0]);
    if (taps & 2) send(next_, x - kDir, w[1]);
    if (taps & 4) send(next_, x, w[2]);
    if (taps & 8) send(next_, x + kDir, w[3]);
  } else if (!kVolume) {
    for (int i = 0; i < n; ++i) debt[list[i]] += e[i];  // no neighbour can take it
  }
  if (!kVolume) return;
  const int xs = (x > 0) | (x + 1 < nx_) << 1, ys = (y > 0) | (y + 1 < ny_) << 1;
  up_[y % 3].assign(x + 1, own, list, e, n, upScale_[taps != 0][xs][ys]);
  upSent_[y % 3] = true;
}

template <int kDir>
[[gnu::always_inline]] inline int LayerDiffuser::tapsOf(int x, int y) const {
  const std::size_t cell = std::size_t(y) * nx_ + x;
  const int ahead = x + kDir, behind = x - kDir;
  const bool aheadIn = ahead >= 0 && ahead < nx_, behindIn = behind >= 0 && behind < nx_, below = y + 1 < ny_;
  return (aheadIn && solid(cell + kDir)) | (below && behindIn && solid(cell + nx_ - kDir)) << 1 |
         (below && solid(cell + nx_)) << 2 | (below && aheadIn && solid(cell + nx_ + kDir)) << 3;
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
    // A row marked zero holds zeros (ErrorPlane::reset, or an earlier
    // clear): under runs of single-material voxels, which send nothing up
    // layer after layer, clearing it again was 2-4 % of the marble table.
    if (!zero)
      plane_->cells.setColumnSums(row * nx, nx, sums(row - 1), sums(row), sums(row + 1));
    else if (!plane_->zeroRows[row])
      plane_->cells.clear(row * nx, (row + 1) * nx);
    plane_->zeroRows[row] = zero;
  };
  if (y >= 1) write(y - 1);
  if (y == ny_ - 1) write(y);
}

}  // namespace openfab::dither
