#pragma once
// The global stiffness operator K of an ElasticGrid, applied matrix-free:
// y = K u element by element (one dense 24x24 product with the unit
// element matrix, scaled by the element's modulus, scattered to its 8
// corners). Elements are visited in eight parity classes that share no
// node, so threads never write the same node and each node sums its
// elements in a fixed order: the result does not depend on the thread
// count. Memory is the grid plus a few vectors, which is what lets the
// 100k-element parts fit where an assembled matrix would need ~80
// non-zeros per row.
#include <span>
#include <vector>

#include "core/fea/elastic_grid.h"
#include "core/fea/hex_stiffness.h"

namespace openfab::fea {

class ElasticOperator {
 public:
  explicit ElasticOperator(const ElasticGrid& grid);

  std::size_t dofCount() const { return 3 * grid_.nodeCount(); }
  // Nodes that touch at least one non-void element; the others carry no
  // stiffness and are held at zero.
  const std::vector<char>& activeNodes() const { return active_; }
  // y = K u over all dofs (no boundary conditions).
  void apply(std::span<const double> u, std::span<double> y) const;
  // Inverse of each node's 3x3 diagonal block (9 values per node), the
  // block-Jacobi preconditioner; identity for inactive nodes.
  std::vector<double> inverseBlockDiagonal() const;
  const ElasticGrid& grid() const { return grid_; }

 private:
  template <typename Visit>
  void forElementsAround(int i, int j, int k, Visit&& visit) const;

  const ElasticGrid& grid_;
  HexMatrix unitK_;
  std::vector<char> active_;
};

}  // namespace openfab::fea
