// Monaghan-type artificial viscosity (paper Eq. 7).
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace undex {

/// Per-material coefficients, indexed by material; a pair uses the means (DESIGN §2).
struct ViscosityTable {
  std::vector<double> alpha, beta, eta;
};

/// The pair means of a ViscosityTable for every pair of materials, resolved once per pass
/// so the inner loop reads one entry instead of six.
class ViscosityPairs {
 public:
  struct Coefficients {
    double alpha = 0.0, beta = 0.0, eta = 0.0;
  };
  explicit ViscosityPairs(const ViscosityTable& t) : n_(t.alpha.size()), pairs_(n_ * n_) {
    for (std::size_t a = 0; a < n_; ++a)
      for (std::size_t b = 0; b < n_; ++b)
        pairs_[a * n_ + b] = {0.5 * (t.alpha[a] + t.alpha[b]), 0.5 * (t.beta[a] + t.beta[b]),
                              0.5 * (t.eta[a] + t.eta[b])};
  }
  const Coefficients& operator()(int a, int b) const {
    return pairs_[static_cast<std::size_t>(a) * n_ + static_cast<std::size_t>(b)];
  }

 private:
  std::size_t n_;
  std::vector<Coefficients> pairs_;
};

/// μ_ij = h̄ v_ij·x_ij / (|x_ij|² + η h̄²) for approaching pairs (v_ij·x_ij < 0), else 0.
/// v_ij·x_ij may be formed as (v_j − v_i)·(x_j − x_i): the sign is the same.
inline double viscosityMu(double vDotX, double r2, double hBar, double eta) {
  return vDotX < 0.0 ? hBar * vDotX / (r2 + eta * hBar * hBar) : 0.0;
}

/// Π_ij = ρ̄ μ (α c̄ + β |μ|), a (negative) pressure-like term: it enters the paper's Eq. 6
/// as −(p_i + p_j) + Π_ij.
inline double viscosityPi(double mu, double rhoBar, double cBar, double alpha, double beta) {
  return rhoBar * mu * (alpha * cBar + beta * std::fabs(mu));
}

}  // namespace undex
