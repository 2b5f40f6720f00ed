#include "core/fea/hex_stiffness.h"

#include <cmath>

namespace openfab::fea {

HexMatrix unitHexStiffness(double hx, double hy, double hz, double nu) {
  // Isotropic constitutive matrix for E = 1 in Voigt order xx,yy,zz,yz,xz,xy.
  const double lambda = nu / ((1 + nu) * (1 - 2 * nu));
  const double mu = 1 / (2 * (1 + nu));
  double D[6][6] = {};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) D[a][b] = lambda;
    D[a][a] = lambda + 2 * mu;
    D[a + 3][a + 3] = mu;
  }
  const double size[3] = {hx, hy, hz};
  const double g = 1 / std::sqrt(3.0);
  const double weight = hx * hy * hz / 8;  // Jacobian determinant times unit Gauss weights
  HexMatrix K{};
  for (int gp = 0; gp < 8; ++gp) {
    const double xi[3] = {(gp & 1) ? g : -g, (gp & 2) ? g : -g, (gp & 4) ? g : -g};
    // Shape-function gradients in physical coordinates.
    double grad[8][3];
    for (int l = 0; l < 8; ++l) {
      const double s[3] = {(l & 1) ? 1.0 : -1.0, (l & 2) ? 1.0 : -1.0, (l & 4) ? 1.0 : -1.0};
      for (int d = 0; d < 3; ++d) {
        double v = s[d] / 8;
        for (int o = 0; o < 3; ++o)
          if (o != d) v *= 1 + s[o] * xi[o];
        grad[l][d] = v * 2 / size[d];
      }
    }
    // Strain-displacement matrix B (6 x 24).
    double B[6][24] = {};
    for (int l = 0; l < 8; ++l) {
      const double* dn = grad[l];
      B[0][3 * l] = dn[0];
      B[1][3 * l + 1] = dn[1];
      B[2][3 * l + 2] = dn[2];
      B[3][3 * l + 1] = dn[2];
      B[3][3 * l + 2] = dn[1];
      B[4][3 * l] = dn[2];
      B[4][3 * l + 2] = dn[0];
      B[5][3 * l] = dn[1];
      B[5][3 * l + 1] = dn[0];
    }
    double DB[6][24] = {};
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 24; ++c)
        for (int m = 0; m < 6; ++m) DB[r][c] += D[r][m] * B[m][c];
    for (int r = 0; r < 24; ++r)
      for (int c = 0; c < 24; ++c) {
        double v = 0;
        for (int m = 0; m < 6; ++m) v += B[m][r] * DB[m][c];
        K[r * 24 + c] += v * weight;
      }
  }
  return K;
}

}  // namespace openfab::fea
