#pragma once
// Stiffness matrix of one trilinear 8-node brick of unit Young's modulus.
// Linear elasticity makes the element matrix proportional to E, so the
// solver computes this 24x24 matrix once and scales it per element.
#include <array>

namespace openfab::fea {

// Local node l = a + 2b + 4c for the corner at (a, b, c) in {0,1}^3;
// dof 3l + d is the displacement of node l along axis d.
using HexMatrix = std::array<double, 24 * 24>;

// Integrated with 2x2x2 Gauss points, exact for the rectangular brick.
HexMatrix unitHexStiffness(double hx, double hy, double hz, double poisson);

}  // namespace openfab::fea
