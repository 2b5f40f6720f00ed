#pragma once
// The paper's test case 1 (§7): a 6 x 50 x 2 mm tensile bar of 0.5 mm
// elements (12 x 100 x 4), its modulus graded along the 50 mm from soft at
// the fixed end to hard at the loaded end, linearly or exponentially. The
// continuous target and each dithering method's two-material bar are
// pulled by the FEA; the report compares their elongations per load.
#include <string>
#include <vector>

#include "core/tiles/tile_library.h"

namespace openfab::tiles {

enum class Gradient { Linear, Exponential };

struct EvaluationOptions {
  double soft = 7.79e5, hard = 2.31e8, poisson = 0.45;
  std::vector<double> loads = {0.1, 0.5, 1.0, 1.5, 2.0};  // N, "increased 4 times"
};

struct MethodResult {
  std::string method;              // "continuous", "1x1 threshold", "2x2 FS", ...
  double hardFraction = 0;         // of the dithered bar (continuous: mean hard share)
  std::vector<double> elongation;  // m, one per load
  double relativeError = 0;        // |dl - dl_target| / dl_target (load-independent)
};

struct GradientResult {
  Gradient gradient;
  std::vector<MethodResult> methods;  // continuous target first
};

std::string gradientName(Gradient g);
GradientResult evaluateTensileBar(Gradient gradient, const EvaluationOptions& options);

}  // namespace openfab::tiles
