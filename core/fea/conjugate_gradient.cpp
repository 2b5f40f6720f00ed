#include "core/fea/conjugate_gradient.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cmath>

namespace openfab::fea {
namespace {

constexpr std::size_t kGrain = 8192;  // fixed: it decides the summation tree

double dot(std::span<const double> a, std::span<const double> b) {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, a.size(), kGrain), 0.0,
      [&](const tbb::blocked_range<std::size_t>& r, double acc) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) acc += a[i] * b[i];
        return acc;
      },
      [](double x, double y) { return x + y; });
}

template <typename F>
void forEach(std::size_t n, F&& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
                    });
}

// z = M^-1 r node by node with the 3x3 inverse diagonal blocks.
void precondition(const std::vector<double>& inv, std::span<const char> fixed,
                  std::span<const double> r, std::span<double> z) {
  forEach(r.size() / 3, [&](std::size_t n) {
    const double* m = &inv[9 * n];
    for (int a = 0; a < 3; ++a) {
      const std::size_t d = 3 * n + a;
      z[d] = fixed[d] ? 0.0 : m[3 * a] * r[3 * n] + m[3 * a + 1] * r[3 * n + 1] + m[3 * a + 2] * r[3 * n + 2];
    }
  });
}

}  // namespace

SolveResult solveElastic(const ElasticOperator& op, std::span<const char> fixed,
                         std::span<const double> f, std::span<double> u,
                         const SolveOptions& options) {
  const std::size_t n = op.dofCount();
  const std::vector<double> inv = op.inverseBlockDiagonal();
  std::vector<double> r(n), z(n), p(n), q(n);
  forEach(n, [&](std::size_t d) { if (fixed[d]) u[d] = 0; });
  op.apply(u, r);
  forEach(n, [&](std::size_t d) { r[d] = fixed[d] ? 0.0 : f[d] - r[d]; });
  const double normF = std::sqrt(dot(f, f));
  SolveResult result;
  if (normF == 0) {
    forEach(n, [&](std::size_t d) { u[d] = 0; });
    result.converged = true;
    return result;
  }
  precondition(inv, fixed, r, z);
  p = z;
  double rz = dot(r, z);
  for (; result.iterations < options.maxIterations; ++result.iterations) {
    result.relativeResidual = std::sqrt(dot(r, r)) / normF;
    if (result.relativeResidual <= options.tolerance) {
      result.converged = true;
      break;
    }
    op.apply(p, q);
    forEach(n, [&](std::size_t d) { if (fixed[d]) q[d] = 0; });
    const double alpha = rz / dot(p, q);
    forEach(n, [&](std::size_t d) {
      u[d] += alpha * p[d];
      r[d] -= alpha * q[d];
    });
    precondition(inv, fixed, r, z);
    const double rzNext = dot(r, z);
    const double beta = rzNext / rz;
    rz = rzNext;
    forEach(n, [&](std::size_t d) { p[d] = z[d] + beta * p[d]; });
  }
  return result;
}

}  // namespace openfab::fea
