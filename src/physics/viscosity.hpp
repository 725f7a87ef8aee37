// Monaghan-type artificial viscosity (paper Eq. 7).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace undex {

/// Per-material coefficients, indexed by material; a pair uses the means (DESIGN §2).
struct ViscosityTable {
  std::vector<double> alpha, beta, eta;
};

/// The pair means of a ViscosityTable for every pair of materials, resolved once at set-up
/// (RhsOptions::setViscosity) so the inner loop reads one entry instead of six, and no
/// pass builds a table of its own.
class ViscosityPairs {
 public:
  struct Coefficients {
    double alpha = 0.0, beta = 0.0, eta = 0.0;
  };
  ViscosityPairs() = default;
  explicit ViscosityPairs(const ViscosityTable& t) : n_(t.alpha.size()), pairs_(n_ * n_) {
    for (std::size_t a = 0; a < n_; ++a)
      for (std::size_t b = 0; b < n_; ++b)
        pairs_[a * n_ + b] = {0.5 * (t.alpha[a] + t.alpha[b]), 0.5 * (t.beta[a] + t.beta[b]),
                              0.5 * (t.eta[a] + t.eta[b])};
  }
  const Coefficients& operator()(int a, int b) const {
    return pairs_[static_cast<std::size_t>(a) * n_ + static_cast<std::size_t>(b)];
  }
  std::size_t materials() const { return n_; }

 private:
  std::size_t n_ = 0;
  std::vector<Coefficients> pairs_;
};

/// μ_ij = h̄ min(v_ij·x_ij, 0) / (|x_ij|² + η h̄²): 0 for receding pairs (paper Eq. 7;
/// Monaghan 1992, ARA&A 30, Eq. 4.2). Branch-free, so the flat neighbour loops that call it
/// vectorise. v_ij·x_ij may be formed as (v_j − v_i)·(x_j − x_i): the sign is the same.
[[gnu::always_inline]] inline double viscosityMu(double vDotX, double r2, double hBar, double eta) {
  return hBar * std::min(vDotX, 0.0) / (r2 + eta * hBar * hBar);
}

/// Π_ij = ρ̄ μ (α c̄ + β |μ|), a (negative) pressure-like term: it enters the paper's Eq. 6
/// as −(p_i + p_j) + Π_ij (paper Eq. 7).
[[gnu::always_inline]] inline double viscosityPi(double mu, double rhoBar, double cBar, double alpha, double beta) {
  return rhoBar * mu * (alpha * cBar + beta * std::fabs(mu));
}

/// What the pair stress needs of one particle of the pair.
struct PairSide {
  double p, rho, c, h;
};

/// The pair stress of the paper's Eq. 6, f_ij = −(p_i + p_j) + Π_ij, with Π_ij of Eq. 7 at
/// the pair means h̄, ρ̄, c̄; writes μ_ij (0 for receding pairs). vDotX as for viscosityMu.
/// The one form both MLS formulations' cached (vectorised) and general loops call.
[[gnu::always_inline]] inline double pairStress(const PairSide& a, const PairSide& b, double vDotX, double r2,
                                                double alpha, double beta, double eta, double& mu) {
  const double hBar = 0.5 * (a.h + b.h);
  mu = viscosityMu(vDotX, r2, hBar, eta);
  return -(a.p + b.p) + viscosityPi(mu, 0.5 * (a.rho + b.rho), 0.5 * (a.c + b.c), alpha, beta);
}

}  // namespace undex
