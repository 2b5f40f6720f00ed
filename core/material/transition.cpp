#include "core/material/transition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace openfab::material {

Transition Transition::exponential(double sharpness) {
  if (!(sharpness > 0)) throw std::invalid_argument("exponential transition: sharpness must be > 0");
  Transition t(Kind::Exponential);
  t.sharpness_ = sharpness;
  return t;
}

Transition Transition::curve(std::vector<std::pair<double, double>> points) {
  if (points.size() < 2 || points.front().first != 0 || points.back().first != 1)
    throw std::invalid_argument("curve transition: needs points from t = 0 to t = 1");
  for (std::size_t i = 1; i < points.size(); ++i)
    if (!(points[i].first > points[i - 1].first))
      throw std::invalid_argument("curve transition: t must increase strictly");
  Transition t(Kind::Curve);
  t.points_ = std::move(points);
  return t;
}

double Transition::operator()(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  switch (kind_) {
    case Kind::Linear:
      return 1 - t;
    case Kind::Smoothstep:
      return 1 - t * t * (3 - 2 * t);
    case Kind::Exponential: {
      const double floor = std::exp(-sharpness_);
      return (std::exp(-sharpness_ * t) - floor) / (1 - floor);
    }
    case Kind::Curve: {
      const auto upper = std::upper_bound(points_.begin(), points_.end(), t,
                                          [](double v, const auto& p) { return v < p.first; });
      if (upper == points_.end()) return std::clamp(points_.back().second, 0.0, 1.0);
      const auto lower = upper - 1;
      const double s = (t - lower->first) / (upper->first - lower->first);
      return std::clamp(lower->second + s * (upper->second - lower->second), 0.0, 1.0);
    }
  }
  return 0;
}

}  // namespace openfab::material
