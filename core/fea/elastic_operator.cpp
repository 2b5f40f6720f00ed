#include "core/fea/elastic_operator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace openfab::fea {

ElasticOperator::ElasticOperator(const ElasticGrid& grid)
    : grid_(grid), unitK_(unitHexStiffness(grid.h[0], grid.h[1], grid.h[2], grid.poisson)),
      active_(grid.nodeCount(), 0) {
  for (int k = 0; k <= grid.nz; ++k)
    for (int j = 0; j <= grid.ny; ++j)
      for (int i = 0; i <= grid.nx; ++i)
        forElementsAround(i, j, k, [&](int, int, int, int, double) {
          active_[grid.node(i, j, k)] = 1;
        });
}

// Calls visit(ei, ej, ek, local corner of node (i,j,k) in that element, modulus)
// for each non-void element around the node, in a fixed order.
template <typename Visit>
void ElasticOperator::forElementsAround(int i, int j, int k, Visit&& visit) const {
  for (int ek = k - 1; ek <= k; ++ek) {
    if (ek < 0 || ek >= grid_.nz) continue;
    for (int ej = j - 1; ej <= j; ++ej) {
      if (ej < 0 || ej >= grid_.ny) continue;
      for (int ei = i - 1; ei <= i; ++ei) {
        if (ei < 0 || ei >= grid_.nx) continue;
        const double E = grid_.modulus[grid_.element(ei, ej, ek)];
        if (E <= 0) continue;
        visit(ei, ej, ek, (i - ei) + 2 * (j - ej) + 4 * (k - ek), E);
      }
    }
  }
}

void ElasticOperator::apply(std::span<const double> u, std::span<double> y) const {
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, y.size(), 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      std::fill(y.begin() + r.begin(), y.begin() + r.end(), 0.0);
                    });
  // Dof offsets of an element's 8 corners from its first corner's.
  std::size_t corner[8];
  for (int m = 0; m < 8; ++m) corner[m] = 3 * (grid_.node(m & 1, (m >> 1) & 1, m >> 2) - grid_.node(0, 0, 0));
  // Eight passes, one per parity class of (i, j, k): elements of a class
  // share no node, so each pass scatters without races, and every node
  // receives its elements in class order, whatever the thread count.
  for (int parity = 0; parity < 8; ++parity) {
    const int px = parity & 1, py = (parity >> 1) & 1, pz = parity >> 2;
    const int layers = (nz - pz + 1) / 2;
    tbb::parallel_for(0, layers, [&](int layer) {
      const int ek = pz + 2 * layer;
      for (int ej = py; ej < ny; ej += 2)
        for (int ei = px; ei < nx; ei += 2) {
          const double E = grid_.modulus[grid_.element(ei, ej, ek)];
          if (E <= 0) continue;
          const std::size_t base = 3 * grid_.node(ei, ej, ek);
          double ue[24], fe[24] = {};
          for (int m = 0; m < 8; ++m)
            for (int c = 0; c < 3; ++c) ue[3 * m + c] = u[base + corner[m] + c];
          // f = K u column by column (K is symmetric, so its rows are its
          // columns): the inner loop runs over contiguous rows and
          // vectorizes without reordering any sum.
          for (int c = 0; c < 24; ++c) {
            const double* column = &unitK_[c * 24];
            for (int r = 0; r < 24; ++r) fe[r] += column[r] * ue[c];
          }
          for (int m = 0; m < 8; ++m)
            for (int c = 0; c < 3; ++c) y[base + corner[m] + c] += E * fe[3 * m + c];
        }
    });
  }
}

std::vector<double> ElasticOperator::inverseBlockDiagonal() const {
  std::vector<double> inv(9 * grid_.nodeCount(), 0.0);
  for (int k = 0; k <= grid_.nz; ++k)
    for (int j = 0; j <= grid_.ny; ++j)
      for (int i = 0; i <= grid_.nx; ++i) {
        double b[9] = {};
        forElementsAround(i, j, k, [&](int, int, int, int l, double E) {
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) b[3 * r + c] += E * unitK_[(3 * l + r) * 24 + 3 * l + c];
        });
        double* out = &inv[9 * grid_.node(i, j, k)];
        const double det = b[0] * (b[4] * b[8] - b[5] * b[7]) - b[1] * (b[3] * b[8] - b[5] * b[6]) +
                           b[2] * (b[3] * b[7] - b[4] * b[6]);
        if (std::abs(det) == 0) {
          out[0] = out[4] = out[8] = 1;
          continue;
        }
        out[0] = (b[4] * b[8] - b[5] * b[7]) / det;
        out[1] = (b[2] * b[7] - b[1] * b[8]) / det;
        out[2] = (b[1] * b[5] - b[2] * b[4]) / det;
        out[3] = (b[5] * b[6] - b[3] * b[8]) / det;
        out[4] = (b[0] * b[8] - b[2] * b[6]) / det;
        out[5] = (b[2] * b[3] - b[0] * b[5]) / det;
        out[6] = (b[3] * b[7] - b[4] * b[6]) / det;
        out[7] = (b[1] * b[6] - b[0] * b[7]) / det;
        out[8] = (b[0] * b[4] - b[1] * b[3]) / det;
      }
  return inv;
}

}  // namespace openfab::fea
