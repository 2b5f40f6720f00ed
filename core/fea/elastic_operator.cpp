#include "core/fea/elastic_operator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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
  const int nx = grid_.nx, ny = grid_.ny;
  tbb::parallel_for(tbb::blocked_range<int>(0, grid_.nz + 1), [&](const tbb::blocked_range<int>& r) {
    for (int k = r.begin(); k != r.end(); ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
          double acc[3] = {0, 0, 0};
          forElementsAround(i, j, k, [&](int ei, int ej, int ek, int l, double E) {
            for (int m = 0; m < 8; ++m) {
              const std::size_t nm = grid_.node(ei + (m & 1), ej + ((m >> 1) & 1), ek + (m >> 2));
              const double* um = &u[3 * nm];
              for (int r3 = 0; r3 < 3; ++r3) {
                const double* row = &unitK_[(3 * l + r3) * 24 + 3 * m];
                acc[r3] += E * (row[0] * um[0] + row[1] * um[1] + row[2] * um[2]);
              }
            }
          });
          double* out = &y[3 * grid_.node(i, j, k)];
          out[0] = acc[0];
          out[1] = acc[1];
          out[2] = acc[2];
        }
  });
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
