// A prescribed wall velocity as a function of time.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace undex {

/// Piecewise-linear u(t) through (times[k], velocities[k]), held constant before the
/// first and after the last point; a constant velocity is a single point.
struct VelocityProgram {
  std::vector<double> times{0.0};
  std::vector<double> velocities{0.0};

  bool isZero() const {
    return std::all_of(velocities.begin(), velocities.end(), [](double u) { return u == 0.0; });
  }

  /// u(t).
  double at(double t) const {
    const std::size_t n = times.size();
    if (t <= times.front()) return velocities.front();
    if (t >= times.back()) return velocities.back();
    const auto k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    const double f = (t - times[k - 1]) / (times[k] - times[k - 1]);
    (void)n;
    return velocities[k - 1] + f * (velocities[k] - velocities[k - 1]);
  }

  /// ∫_{t0}^{t1} u dt, exact for the piecewise-linear u (trapezoids between breakpoints).
  double displacement(double t0, double t1) const {
    if (t1 < t0) return -displacement(t1, t0);
    std::vector<double> pts{t0};
    for (const double tk : times)
      if (tk > t0 && tk < t1) pts.push_back(tk);
    pts.push_back(t1);
    double s = 0.0;
    for (std::size_t k = 1; k < pts.size(); ++k) s += 0.5 * (at(pts[k - 1]) + at(pts[k])) * (pts[k] - pts[k - 1]);
    return s;
  }
};

}  // namespace undex
