#pragma once
// Block-Jacobi preconditioned conjugate gradients for K u = f with some
// dofs held at zero. Reductions use tbb::parallel_deterministic_reduce with
// a fixed grain, so every run gives bit-identical results on any number of
// threads.
#include <span>
#include <vector>

#include "core/fea/elastic_operator.h"

namespace openfab::fea {

struct SolveOptions {
  double tolerance = 1e-9;     // on ||f - K u|| / ||f||
  int maxIterations = 50000;
};

struct SolveResult {
  int iterations = 0;
  double relativeResidual = 0;
  bool converged = false;
};

// `fixed[d]` != 0 holds dof d at zero; `u` is the initial guess on entry
// (its fixed dofs are zeroed) and the solution on return.
SolveResult solveElastic(const ElasticOperator& op, std::span<const char> fixed,
                         std::span<const double> f, std::span<double> u,
                         const SolveOptions& options = {});

}  // namespace openfab::fea
