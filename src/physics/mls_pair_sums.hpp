// The flat inner loops of the MLS right-hand side: a particle's neighbours cached on the
// stack, their moment matrix, and the pair sums of the paper's Eq. 6.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/viscosity.hpp"

namespace undex::detail {

/// The neighbours of one particle (index, x_j − x_i, r², w_ij), kept on the stack between
/// the sweeps; a particle whose candidates do not fit takes the general path, which sweeps
/// its cells again (no allocation in the step).
template <int D>
struct NeighbourCache {
  static constexpr int kCapacity = D == 1 ? 64 : (D == 2 ? 256 : 768);
  int count = 0;
  bool overflow = false;
  std::uint32_t j[kCapacity];
  double dx[D][kCapacity];
  double r2[kCapacity];
  double w[kCapacity];

  /// Keep the candidates of one run within the support (r² < supp2), in run order. The run
  /// is given as pointers into the cell list's order(); positions are read from its
  /// cell-ordered copy. When the kept ones might not fit, `overflow` is set and the caching
  /// stops (the caller takes the general path).
  /// Most of a particle's candidates are outside its support (about 3 per neighbour in 3D),
  /// so this filter, not the pair sums, was the larger part of a pass: with AVX-512 it takes
  /// 8 candidates at a time and packs the kept ones with a compress; otherwise every
  /// candidate is written to the next slot, which advances only if it is inside (no
  /// unpredictable branch). Both keep the same neighbours with the same r² (x_j − x_i squared
  /// and summed in the same order, fused where the compiler fuses).
  template <int Dim = D>
  void keepWithin(const CellList<Dim>& cells, const Vec<D>& xi, double supp2, const std::uint32_t* first,
                  const std::uint32_t* last) {
    const auto begin = first - cells.order().data();
    const double* xs[D];
    for (int k = 0; k < D; ++k) xs[k] = cells.sortedPosition(k) + begin;
    keepWithin(xs, first, static_cast<int>(last - first), xi, supp2);
  }

  /// The same for `len` candidates given as their indices and their coordinates xs[k][s].
  void keepWithin(const double* const (&xs)[D], const std::uint32_t* first, int len, const Vec<D>& xi,
                  double supp2) {
    if (overflow) return;
    int c = count;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    // Compressed into a register and stored whole, 8 slots from c on (so c + 8 must fit): a
    // compress straight to memory is slow on some cores (AMD Zen 4).
    __m512d centre[D];
    for (int k = 0; k < D; ++k) centre[k] = _mm512_set1_pd(xi[k]);
    const __m512d limit = _mm512_set1_pd(supp2);
    for (int s = 0; s < len; s += 8) {
      if (c + 8 > kCapacity) {
        overflow = true;
        return;
      }
      const __mmask8 live = len - s >= 8 ? __mmask8{0xFF} : static_cast<__mmask8>((1u << (len - s)) - 1u);
      __m512d d[D];
      for (int k = 0; k < D; ++k) d[k] = _mm512_sub_pd(_mm512_maskz_loadu_pd(live, xs[k] + s), centre[k]);
      __m512d sum = _mm512_mul_pd(d[0], d[0]);
      for (int k = 1; k < D; ++k) sum = _mm512_fmadd_pd(d[k], d[k], sum);
      const __mmask8 in = _mm512_mask_cmp_pd_mask(live, sum, limit, _CMP_LT_OQ);
      if (in == 0) continue;
      for (int k = 0; k < D; ++k) _mm512_storeu_pd(&dx[k][c], _mm512_maskz_compress_pd(in, d[k]));
      _mm512_storeu_pd(&r2[c], _mm512_maskz_compress_pd(in, sum));
      const __m256i idx = _mm256_maskz_loadu_epi32(live, first + s);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(&j[c]), _mm256_maskz_compress_epi32(in, idx));
      c += std::popcount(static_cast<unsigned>(in));
    }
#else
    for (int s = 0; s < len; ++s) {
      if (c == kCapacity) {
        overflow = true;
        return;
      }
      double d[D];
      for (int k = 0; k < D; ++k) d[k] = xs[k][s] - xi[k];
      double sum = d[0] * d[0];
      for (int k = 1; k < D; ++k) sum += d[k] * d[k];
      for (int k = 0; k < D; ++k) dx[k][c] = d[k];
      j[c] = first[s];
      r2[c] = sum;
      c += sum < supp2 ? 1 : 0;
    }
#endif
    count = c;
  }

  /// w_ij = f(r/h_i) for every kept neighbour, and M_i = Σ w q qᵀ (q = [1, (x_j − x_i)/h_i])
  /// as one vectorisable loop with scalar sums.
  void weighAndSumMoments(double invH, MomentMatrix<D>& mm) {
    constexpr int N = D + 1;
    double m00 = 0, m01 = 0, m02 = 0, m03 = 0, m11 = 0, m12 = 0, m13 = 0, m22 = 0, m23 = 0, m33 = 0;
#pragma omp simd reduction(+ : m00, m01, m02, m03, m11, m12, m13, m22, m23, m33)
    for (int c = 0; c < count; ++c) {
      const double wc = CubicSpline<D>::shape(std::sqrt(r2[c]) * invH);
      w[c] = wc;
      const double s0 = dx[0][c] * invH;
      m00 += wc;
      m01 += wc * s0;
      m11 += wc * s0 * s0;
      if constexpr (D > 1) {
        const double s1 = dx[D > 1 ? 1 : 0][c] * invH;
        m02 += wc * s1;
        m12 += wc * s0 * s1;
        m22 += wc * s1 * s1;
        if constexpr (D > 2) {
          const double s2 = dx[D > 2 ? 2 : 0][c] * invH;
          m03 += wc * s2;
          m13 += wc * s0 * s2;
          m23 += wc * s1 * s2;
          m33 += wc * s2 * s2;
        }
      }
    }
    const double sums[4][4] = {{m00, m01, m02, m03}, {m01, m11, m12, m13}, {m02, m12, m22, m23}, {m03, m13, m23, m33}};
    for (int a = 0; a < N; ++a)
      for (int b = 0; b < N; ++b) mm.m[a * N + b] = sums[a][b];
  }
};

/// The candidates of every particle of one cell (CellList::forEachCellCandidateRun),
/// copied once into contiguous arrays, so that each of the cell's particles filters them
/// with NeighbourCache::keepWithin as one long run (full vector lanes, read from L1) instead
/// of walking the cell rows itself. A block that does not fit sets `overflow`: the caller
/// then takes the particles one by one.
template <int D>
struct CandidateBlock {
  static constexpr int kCapacity = D == 1 ? 256 : (D == 2 ? 1024 : 2048);
  int count = 0;
  bool overflow = false;
  std::uint32_t j[kCapacity];
  double x[D][kCapacity];

  void gather(const CellList<D>& cells, std::size_t cell, double radius) {
    count = 0;
    overflow = false;
    const std::uint32_t* order = cells.order().data();
    cells.forEachCellCandidateRun(cell, radius, [&](const std::uint32_t* first, const std::uint32_t* last) {
      const auto len = static_cast<int>(last - first);
      if (overflow || count + len > kCapacity) {
        overflow = true;
        return;
      }
      const double* xs[D];
      for (int k = 0; k < D; ++k) xs[k] = cells.sortedPosition(k) + (first - order);
#if defined(__AVX512F__) && defined(__AVX512VL__)
      // Masked vector copies: the runs are short (a row of a few cells), and a call to
      // memmove for each (what std::copy becomes) cost more than the copy, 10 % of the 3D
      // box's time.
      for (int s = 0; s < len; s += 8) {
        const __mmask8 live = len - s >= 8 ? __mmask8{0xFF} : static_cast<__mmask8>((1u << (len - s)) - 1u);
        for (int k = 0; k < D; ++k)
          _mm512_mask_storeu_pd(x[k] + count + s, live, _mm512_maskz_loadu_pd(live, xs[k] + s));
        _mm256_mask_storeu_epi32(j + count + s, live, _mm256_maskz_loadu_epi32(live, first + s));
      }
#else
      std::copy(first, last, j + count);
      for (int k = 0; k < D; ++k) std::copy(xs[k], xs[k] + len, x[k] + count);
#endif
      count += len;
    });
  }

  /// Keep those within √supp2 of xi in nb (empty on entry), in block order.
  void keepWithin(NeighbourCache<D>& nb, const Vec<D>& xi, double supp2) const {
    const double* xs[D];
    for (int k = 0; k < D; ++k) xs[k] = x[k];
    nb.keepWithin(xs, j, count, xi, supp2);
  }
};

/// The neighbours of x within `radius` = 2 h (invH = 1/h) cached in nb, and M = Σ w q qᵀ
/// summed over them; when they do not fit the cache (nb.overflow) M is summed over a fresh
/// sweep of the cells instead. Returns the pairs summed (x's own particle included).
template <int D>
inline std::size_t gatherMoments(const Particles<D>& P, const CellList<D>& cells, const Vec<D>& x, double invH,
                                 double radius, NeighbourCache<D>& nb, MomentMatrix<D>& mm) {
  const double supp2 = radius * radius;
  cells.forEachCandidateRun(x, radius, [&](const std::uint32_t* first, const std::uint32_t* last) {
    nb.keepWithin(cells, x, supp2, first, last);
  });
  if (!nb.overflow) {
    nb.weighAndSumMoments(invH, mm);
    return static_cast<std::size_t>(nb.count);
  }
  std::size_t pairs = 0;
  cells.forEachCandidate(x, radius, [&](std::uint32_t j) {
    Vec<D> dx;
    for (int k = 0; k < D; ++k) dx[k] = P.x[k][j] - x[k];
    const double r2 = norm2(dx);
    if (r2 >= supp2) return;
    mm.add(invH * dx, CubicSpline<D>::shape(std::sqrt(r2) * invH));
    ++pairs;
  });
  return pairs;
}

/// The viscosity's pair coefficients of i's cached neighbours. Most particles have only
/// their own material about them (every particle, in a case of one material): the coefficients are then filled in as constants
/// (vector stores) instead of looked up neighbour by neighbour.
template <int D>
inline void fillViscosity(const Particles<D>& P, const ViscosityPairs& visc, int mi, const NeighbourCache<D>& nb,
                          double* alpha, double* beta, double* eta) {
  const int n = nb.count;
  bool uniform = visc.materials() == 1;  // one material: no neighbour need be looked at
  if (!uniform) {
    uniform = true;
    for (int c = 0; c < n; ++c) uniform = uniform && P.mat[nb.j[c]] == mi;
  }
  if (uniform) {
    const auto& cf = visc(mi, mi);
    std::fill_n(alpha, n, cf.alpha);
    std::fill_n(beta, n, cf.beta);
    std::fill_n(eta, n, cf.eta);
    return;
  }
  for (int c = 0; c < n; ++c) {
    const auto& cf = visc(mi, P.mat[nb.j[c]]);
    alpha[c] = cf.alpha;
    beta[c] = cf.beta;
    eta[c] = cf.eta;
  }
}

/// One pair's terms of the paper's Eq. 6 for particle i, where g is the pair's gradient
/// operator (∇φ_j in the paper's form, A_ij in the conservative one), from vDotX = dv·dx,
/// dvG = dv·g and viG = v_i·g (dx = x_j − x_i, dv = v_j − v_i): the pair stress
/// f_ij = −(p_i + p_j) + Π_ij (pairStress) and μ_ij, the work ½ f_ij dv·g, and
/// ½ f_ij (2 v_i + dv)·g, what j does to m_i(e_i + v_i²/2) when it is a mirror. The one pair
/// form that both MLS formulations' flat loops and general paths sum. It takes the dot
/// products, not the vectors: arrays passed into the simd loop's callee stop it vectorising.
struct PairTerms {
  double f, mu, work, boundary;
};
[[gnu::always_inline]] inline PairTerms pairTerms(double vDotX, double dvG, double viG, const PairSide& self,
                                                  const PairSide& other, double r2, double alpha, double beta,
                                                  double eta) {
  PairTerms t;
  t.f = pairStress(self, other, vDotX, r2, alpha, beta, eta, t.mu);
  t.work = 0.5 * t.f * dvG;
  t.boundary = 0.5 * t.f * (2.0 * viG + dvG);
  return t;
}

/// The pair sums of the common case (MLS gradients, every neighbour cached), as flat
/// loops: gather the neighbours' fields, then one branch-free loop the compiler can
/// vectorise (pairTerms needs no test: μ = 0 for receding pairs). Same sums as the
/// general path, in the same order per lane.
template <int D, class Rows>
inline void sumMlsPairs(const Particles<D>& P, const ViscosityPairs& visc, std::size_t i,
                        const NeighbourCache<D>& nb, const Rows& G, double invH,
                        Vec<D>& gradP, double& divV, double& work, double& dvrdr, double& boundary, double& maxMu) {
  constexpr int kCap = NeighbourCache<D>::kCapacity;
  const int n = nb.count;
  alignas(64) double dv[D][kCap], pj[kCap], rhoj[kCap], cj[kCap], hj[kCap], mirror[kCap];
  alignas(64) double alpha[kCap], beta[kCap], eta[kCap];
  const std::size_t nReal = P.nReal;
  const int mi = P.mat[i];
  for (int c = 0; c < n; ++c) {
    const std::uint32_t j = nb.j[c];
    for (int k = 0; k < D; ++k) dv[k][c] = P.v[k][j];
    pj[c] = P.p[j];
    rhoj[c] = P.rho[j];
    cj[c] = P.c[j];
    hj[c] = P.h[j];
    mirror[c] = j >= nReal ? 1.0 : 0.0;
  }
  fillViscosity(P, visc, mi, nb, alpha, beta, eta);
  Vec<D> vi;
  for (int k = 0; k < D; ++k) vi[k] = P.v[k][i];
  const PairSide self{P.p[i], P.rho[i], P.c[i], P.h[i]};
  double gp0 = 0.0, gp1 = 0.0, gp2 = 0.0;  // scalar sums: the vectoriser takes no array reduction
  double sDiv = 0.0, sWork = 0.0, sDvr = 0.0, sBnd = 0.0, sMu = 0.0;
#pragma omp simd reduction(+ : gp0, gp1, gp2, sDiv, sWork, sDvr, sBnd) reduction(max : sMu)
  for (int c = 0; c < n; ++c) {
    // ∇φ_j = w_ij G q_j, q_j = [1, (x_j − x_i)/h_i] (rows of G = M⁻¹/h, unrolled by hand:
    // the vectoriser gives up on the nested loop).
    double gradPhi[D], d[D];
    const double s0 = nb.dx[0][c] * invH;
    const double s1 = D > 1 ? nb.dx[D > 1 ? 1 : 0][c] * invH : 0.0;
    const double s2 = D > 2 ? nb.dx[D > 2 ? 2 : 0][c] * invH : 0.0;
    for (int k = 0; k < D; ++k) {
      double g = G[k][0] + G[k][1] * s0;
      if constexpr (D > 1) g += G[k][D > 1 ? 2 : 0] * s1;
      if constexpr (D > 2) g += G[k][D > 2 ? 3 : 0] * s2;
      gradPhi[k] = g * nb.w[c];
    }
    double vDotX = 0.0, dvg = 0.0, vig = 0.0;
    for (int k = 0; k < D; ++k) {
      d[k] = dv[k][c] - vi[k];
      vDotX += d[k] * nb.dx[k][c];
      dvg += d[k] * gradPhi[k];
      vig += vi[k] * gradPhi[k];
    }
    const PairTerms t =
        pairTerms(vDotX, dvg, vig, self, {pj[c], rhoj[c], cj[c], hj[c]}, nb.r2[c], alpha[c], beta[c], eta[c]);
    gp0 += t.f * gradPhi[0];
    if constexpr (D > 1) gp1 += t.f * gradPhi[D > 1 ? 1 : 0];
    if constexpr (D > 2) gp2 += t.f * gradPhi[D > 2 ? 2 : 0];
    sDiv += dvg;
    sWork += t.work;
    sDvr += d[0] * gradPhi[0];
    sBnd += mirror[c] * t.boundary;
    sMu = std::max(sMu, std::fabs(t.mu));
  }
  const double gp[3] = {gp0, gp1, gp2};
  for (int k = 0; k < D; ++k) gradP[k] = gp[k];
  divV = sDiv;
  work = sWork;
  dvrdr = sDvr;
  boundary = sBnd;
  maxMu = sMu;
}

}  // namespace undex::detail
