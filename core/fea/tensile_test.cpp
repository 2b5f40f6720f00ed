#include "core/fea/tensile_test.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/error.h"

namespace openfab::fea {
namespace {

// Node (or element) index along each axis from a flat node index.
struct NodeCoord {
  int c[3];
};

NodeCoord nodeCoord(const ElasticGrid& g, std::size_t n) {
  const std::size_t sx = g.nx + 1, sy = g.ny + 1;
  return {{int(n % sx), int((n / sx) % sy), int(n / (sx * sy))}};
}

}  // namespace

TensileResult runTensileTest(const ElasticGrid& grid, const TensileSetup& setup) {
  const int a = setup.axis, b = (a + 1) % 3, c = (a + 2) % 3;
  const int last = grid.elementsAlong(a);
  ElasticOperator op(grid);
  const auto& active = op.activeNodes();
  const std::size_t nodes = grid.nodeCount();

  std::vector<char> fixed(3 * nodes, 0);
  std::vector<std::size_t> fixedFace, loadedFace;
  for (std::size_t n = 0; n < nodes; ++n) {
    if (!active[n]) {
      fixed[3 * n] = fixed[3 * n + 1] = fixed[3 * n + 2] = 1;
      continue;
    }
    const NodeCoord p = nodeCoord(grid, n);
    if (p.c[a] == 0) fixedFace.push_back(n);
    if (p.c[a] == last) loadedFace.push_back(n);
  }
  const std::string axisName(1, char('x' + a));
  if (fixedFace.empty())
    throw InputError("tensile test", "no material on the fixed face (" + axisName + " = 0)");
  if (loadedFace.empty())
    throw InputError("tensile test", "no material on the loaded face (" + axisName + " = max)");

  for (std::size_t n : fixedFace) {
    fixed[3 * n + a] = 1;
    if (setup.support == Support::Clamped) fixed[3 * n + b] = fixed[3 * n + c] = 1;
  }
  if (setup.support == Support::Roller) {
    // Pin the first face node laterally and stop the rotation about the
    // pull axis at the face node farthest from it.
    const std::size_t pin = fixedFace.front();
    fixed[3 * pin + b] = fixed[3 * pin + c] = 1;
    const NodeCoord p0 = nodeCoord(grid, pin);
    std::size_t far = pin;
    int farDistance = 0, farAxis = c;
    for (std::size_t n : fixedFace) {
      const NodeCoord p = nodeCoord(grid, n);
      for (int ax : {b, c}) {
        const int d = std::abs(p.c[ax] - p0.c[ax]);
        if (d > farDistance) {
          farDistance = d;
          far = n;
          farAxis = ax;
        }
      }
    }
    // Moving away from the pin along farAxis, rotation shows up as motion
    // along the remaining lateral axis.
    if (far != pin) fixed[3 * far + (farAxis == b ? c : b)] = 1;
  }

  // Uniform traction: each loaded element face hands a quarter of its share
  // of the force to each of its four nodes (consistent bilinear load).
  const double faceArea = grid.h[b] * grid.h[c];
  std::vector<double> f(3 * nodes, 0.0);
  std::size_t loadedFaces = 0;
  const int nb = grid.elementsAlong(b), nc = grid.elementsAlong(c);
  auto elementAt = [&](int ia, int ib, int ic) {
    int e[3];
    e[a] = ia, e[b] = ib, e[c] = ic;
    return grid.element(e[0], e[1], e[2]);
  };
  auto nodeAt = [&](int ia, int ib, int ic) {
    int e[3];
    e[a] = ia, e[b] = ib, e[c] = ic;
    return grid.node(e[0], e[1], e[2]);
  };
  for (int ic = 0; ic < nc; ++ic)
    for (int ib = 0; ib < nb; ++ib)
      if (grid.modulus[elementAt(last - 1, ib, ic)] > 0) ++loadedFaces;
  TensileResult result;
  result.loadedArea = double(loadedFaces) * faceArea;
  result.length = last * grid.h[a];
  const double perCorner = setup.force / double(loadedFaces) / 4;
  for (int ic = 0; ic < nc; ++ic)
    for (int ib = 0; ib < nb; ++ib) {
      if (grid.modulus[elementAt(last - 1, ib, ic)] <= 0) continue;
      for (int corner = 0; corner < 4; ++corner)
        f[3 * nodeAt(last, ib + (corner & 1), ic + (corner >> 1)) + a] += perCorner;
    }

  std::vector<double> u(3 * nodes, 0.0);
  result.solve = solveElastic(op, fixed, f, u, setup.solver);
  if (!result.solve.converged)
    throw std::runtime_error("tensile test: CG did not converge in " +
                             std::to_string(result.solve.iterations) + " iterations (residual " +
                             std::to_string(result.solve.relativeResidual) + ")");
  double sum = 0;
  for (std::size_t n : loadedFace) sum += u[3 * n + a];
  result.elongation = sum / double(loadedFace.size());
  result.effectiveModulus = (setup.force / result.loadedArea) / (result.elongation / result.length);
  return result;
}

}  // namespace openfab::fea
