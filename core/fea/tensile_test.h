#pragma once
// Virtual tensile test (paper §4 "Concept validation"): one face of the
// grid is supported, a total force pulls the opposite face along `axis`,
// and the elongation is the mean displacement of the loaded face's nodes
// (eq. 8). The effective Young's modulus follows from eq. 6-7.
#include "core/fea/conjugate_gradient.h"
#include "core/fea/elastic_grid.h"

namespace openfab::fea {

enum class Support {
  // Only the axial displacement of the fixed face is held (plus the three
  // dofs that remove rigid motion): the face may contract laterally, so a
  // homogeneous bar is in uniform stress and FL/(EA) is exact.
  Roller,
  // The fixed face is glued to the grip (all dofs zero), as in a physical
  // test and in the paper's Vega set-up.
  Clamped,
};

struct TensileSetup {
  int axis = 0;               // pull direction: 0 = x, 1 = y, 2 = z
  double force = 1.0;         // total load in newtons on the far face
  Support support = Support::Roller;
  SolveOptions solver;
};

struct TensileResult {
  double elongation = 0;        // mean axial displacement of the loaded face, m
  double loadedArea = 0;        // A in eq. 7, m^2 (non-void faces only)
  double length = 0;            // l in eq. 8, m
  double effectiveModulus = 0;  // E_FEA = (F/A) / (elongation/l), Pa
  SolveResult solve;
};

// Throws InputError naming the face when the fixed or loaded face holds no
// material, and std::runtime_error when CG does not converge.
TensileResult runTensileTest(const ElasticGrid& grid, const TensileSetup& setup);

}  // namespace openfab::fea
