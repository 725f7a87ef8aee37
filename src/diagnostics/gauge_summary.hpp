// What a gauge's pressure history says about the blast: the ambient pressure, the peak and
// when it came, the arrival time and the impulse (docs/outputs.md, gauge_summary.csv).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

namespace undex {

struct GaugeSummary {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double ambient = kNaN;      ///< p_a: the first finite sample [Pa]
  double peak = kNaN;         ///< p_max: the largest sample [Pa]
  double peakTime = kNaN;     ///< the time of the first sample equal to p_max [s]
  double arrivalTime = kNaN;  ///< when p first exceeds p_a + f (p_max − p_a) [s]; NaN if p never rises
                              ///< above p_a
  double impulse = kNaN;      ///< ∫ (p − p_a) dt over the history [Pa s]
};

/// The summary of the history p(t) (samples in time order; NaN samples, where no fluid
/// covered the gauge, are skipped). The arrival threshold is p_a + f (p_max − p_a), f =
/// `arrivalFraction`; the arrival time is interpolated linearly between the last finite
/// sample at or below it (the first finite sample, p_a, is) and the first above. The
/// impulse is the trapezoid rule, ½ Σ (p_k + p_{k+1} − 2 p_a)(t_{k+1} − t_k), over the
/// pairs of consecutive samples that are both finite.
inline GaugeSummary summarizeGauge(std::span<const double> t, std::span<const double> p,
                                   double arrivalFraction = 0.1) {
  GaugeSummary s;
  const std::size_t n = std::min(t.size(), p.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(p[k])) continue;
    if (!std::isfinite(s.ambient)) s.ambient = p[k];
    if (!(p[k] <= s.peak)) s.peak = p[k], s.peakTime = t[k];  // also the first: peak is NaN
  }
  if (!std::isfinite(s.ambient)) return s;
  s.impulse = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (std::isfinite(p[k]) && std::isfinite(p[k + 1]))
      s.impulse += 0.5 * (p[k] + p[k + 1] - 2.0 * s.ambient) * (t[k + 1] - t[k]);
  if (!(s.peak > s.ambient)) return s;
  const double threshold = s.ambient + arrivalFraction * (s.peak - s.ambient);
  std::size_t last = n;  // the last finite sample at or below the threshold
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(p[k])) continue;
    if (p[k] <= threshold) {
      last = k;
      continue;
    }
    s.arrivalTime = last == n ? t[k] : t[last] + (threshold - p[last]) / (p[k] - p[last]) * (t[k] - t[last]);
    break;
  }
  return s;
}

}  // namespace undex
