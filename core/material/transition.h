#pragma once
// Transition functions of a control feature's boundary area (paper §3.2,
// Fig. 4): how the hard-material share falls from 1 at the edge of the core
// area to 0 at the outer edge of the boundary area.
#include <utility>
#include <vector>

namespace openfab::material {

class Transition {
 public:
  enum class Kind { Linear, Smoothstep, Exponential, Curve };

  static Transition linear() { return Transition(Kind::Linear); }
  static Transition smoothstep() { return Transition(Kind::Smoothstep); }
  // 1 -> 0 as exp(-sharpness t), rescaled so it reaches exactly 0 at t = 1
  // (otherwise the field would jump at the boundary's outer edge).
  static Transition exponential(double sharpness);
  // User curve: piecewise-linear through (t, share) points, t strictly
  // increasing from 0 to 1; shares are clamped to [0, 1].
  static Transition curve(std::vector<std::pair<double, double>> points);

  Kind kind() const { return kind_; }
  // Share of the hard material at normalised boundary depth t in [0, 1]
  // (0 = core edge, 1 = outer edge).
  double operator()(double t) const;

 private:
  explicit Transition(Kind kind) : kind_(kind) {}
  Kind kind_;
  double sharpness_ = 0;
  std::vector<std::pair<double, double>> points_;
};

}  // namespace openfab::material
