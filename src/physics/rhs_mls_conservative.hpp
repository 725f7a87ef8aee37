// The MLS right-hand side made conservative: the paper's pair terms (Eq. 6) on an
// antisymmetrised MLS gradient, so that momentum and total energy are conserved pair by
// pair, as in standard SPH, while the density rate keeps the paper's linear-exact MLS
// divergence.
#pragma once

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <omp.h>

#include "core/parallel.hpp"
#include "core/parallel_errors.hpp"
#include "core/scratch_vectors.hpp"
#include "core/particles.hpp"
#include "kernel/cubic_spline.hpp"
#include "mls/moment_matrix.hpp"
#include "neighbors/cell_list.hpp"
#include "physics/mls_pair_sums.hpp"
#include "physics/rhs_mls.hpp"
#include "physics/rhs_options.hpp"
#include "physics/viscosity.hpp"

namespace undex {

/// The conservative MLS form. With V_i = m_i/ρ_i and g_i(j) = ∇φ_j(x_i) the MLS shape
/// gradient of particle i (DESIGN §2; the kernel gradient when M_i is ill-conditioned),
/// the pair vector
///   A_ij = ½ (V_i g_i(j) − V_j g_j(i))            (A_ji = −A_ij)
/// replaces V_i g_i(j) of the paper's Eq. 6, f_ij = −(p_i + p_j) + Π_ij:
///   m_i v̇_i = Σ_j f_ij A_ij + H_i ê_r
///   m_i ė_i = ½ Σ_j f_ij (v_j − v_i)·A_ij − v_r,i H_i
///   ρ̇_i = −ρ_i Σ_j (v_j − v_i)·g_i(j) − α ρ_i v_r,i / r_i       (the paper's, unchanged)
/// Where the volumes are equal and the MLS gradients antisymmetric (a uniform lattice)
/// this is the paper's form; elsewhere A_ij is the nearest antisymmetric operator, so
/// the pair forces obey Newton's third law and their work is exactly what the internal
/// energies gain: Σ m (e + v²/2) is conserved by the semi-discrete equations, and so the
/// jump conditions across a shock or a detonation front are the right ones (a
/// non-conservative form converges to wrong shock speeds: Hou & LeFloch 1994, Math.
/// Comp. 62:497). The transposed half −V_j g_j(i) is only zeroth-order consistent: in
/// curvilinear geometry, with V = A g(r) (A the in-plane area, g = 2πr or 4πr²) and
/// Σ_j V_j g_j(i) ≈ −A_i ∇g, the pair forces sum to −V_i ∇p − p_i A_i ∇g: the hoop
/// term H_i = α p_i V_i / r_i (= p_i A_i ∂g/∂r) removes the second part, and the energy
/// equation takes its work, −v_r H = −α p_i V_i v_r / r_i, the continuum hoop work, so the
/// total stays conserved exactly. Within kAxisZone h of the axis that estimate fails (the
/// mirrors' volumes follow 2π|r|, which has a kink on the axis, and the net force would
/// push particles off it), so there H_i = 2 p_i Σ_j A_ij·ê_r, the exact discrete
/// counterpart: uniform pressure exerts no radial force at all. It is not used
/// everywhere because at a free surface it would also cancel the genuine surface force
/// and turn its work into heat (seen at the open edge of the Noh cylinder).
///
/// Two passes: the moment matrix of every particle (mirrors too, since j's gradient
/// rows enter A_ij), then the pair sums over every j with |x_ij| < 2 max(h_i, h_j).
template <int D>
class ConservativeMlsRhs {
 public:
  static constexpr int kRow = D * (D + 1);
  /// Below r = kAxisZone · h the hoop force is the exact discrete one (see above): the
  /// axis mirrors reach 2 h, and their own supports another 2 h.
  static constexpr double kAxisZone = 4.0;
  /// The sampling quality of the smoothing-length floor is measured at h/kSamplingScale,
  /// and a compressing h shrinks at the full rate from floor + kSamplingBand up.
  static constexpr double kSamplingScale = 1.6, kSamplingBand = 0.1;

  /// The largest h within 2 h_max of each binned particle, as the last compute() found it
  /// (for the particles it updated: with only some active, the others' entries are stale).
  const std::vector<double>& nearbyH() const { return hNear_; }

  /// Take the general (one pair at a time) path for every particle: for the tests.
  void useGeneralPathOnly(bool on) { generalOnly_ = on; }

  /// Keep each active particle's real neighbours
  /// j ≠ i with |x_ij| < 2 max(h_i, h_j) as its second pass finds them (the time-step
  /// limiter's neighbours: Simulation::limitSteps reads them instead of searching again).
  void recordNeighbours(bool on) { record_ = on; }
  /// The last compute() kept the neighbours, of this many active particles.
  bool neighboursRecorded() const { return recorded_; }
  std::size_t recordedCount() const { return recorded_ ? kept_.size() : 0; }
  /// The neighbours kept for the a-th active particle of the last compute(), in the order
  /// its pass met them.
  std::span<const std::uint32_t> neighbours(std::size_t a) const {
    const Kept& k = kept_[a];
    return {lists_[k.thread].data() + k.offset, k.count};
  }

  /// The right-hand side of the real particles in `active` (all by default). Pass 1 then
  /// covers only the particles (mirrors too) within 2 h_near of an active one: those whose
  /// rows the active particles' pairs read.
  RhsStats compute(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                   ActiveSpan active = ActiveSpan::everyone()) {
    const std::size_t n = P.size();
    rows_.resize(n * kRow);
    ill_.resize(n);
    volume_.resize(n);
    planeVolume_.resize(n);
    std::size_t fallbacks = 0, pairs = 0;
    // The largest h each particle can meet within 2 h_max: its pairs reach no further than
    // 2 max(h_i, that), which keeps the water's sweeps small beside the expanded products.
    if (active.all)
      cells.maxNearby(P.h, cells.defaultRadius(), hNear_, cellMax_, nearMax_);
    else  // only the active particles' reach is read
      cells.maxNearbyOf(active.list, P.h, cells.defaultRadius(), hNear_, cellMax_, nearMax_, activeCells_);
    if (active.all) {
      const auto ln = static_cast<long>(n);
#pragma omp parallel for schedule(dynamic, 256) if (ln > kParallelThreshold)
      for (long k = 0; k < ln; ++k) gradientRowsOf(P, cells, opt, static_cast<std::size_t>(k));
      anyIll_ = std::find(ill_.begin(), ill_.end(), std::uint8_t{1}) != ill_.end();
    } else {
      // Active i reads the rows of its pairs, all within 2 hNear_i of it.
      cells.particlesNear(active.list, hNear_, CubicSpline<D>::kSupport, rowsOf_, seedRadius_, activeCells_,
                          nearCells_);
      const auto ln = static_cast<long>(rowsOf_.size());
      std::uint8_t any = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : any) if (ln > kParallelThreshold)
      for (long s = 0; s < ln; ++s) {
        const std::size_t k = rowsOf_[static_cast<std::size_t>(s)];
        gradientRowsOf(P, cells, opt, k);
        any = std::max(any, ill_[k]);
      }
      anyIll_ = any != 0;
    }
    const ViscosityPairs& visc = opt.viscosityPairs;
    assert(visc.materials() == opt.viscosity.alpha.size() && "RhsOptions::setViscosity not called");
    const auto nActive = static_cast<long>(active.size(P.nReal));
    recorded_ = record_;
    if (recorded_) {
      lists_.resize(static_cast<std::size_t>(omp_get_max_threads()));
      for (auto& l : lists_) l.clear();
      resizeGrowing(kept_, static_cast<std::size_t>(nActive));
    }
    ParallelErrors errors;  // the kept lists grow (allocate) in the loop
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : pairs, fallbacks) if (nActive > kParallelThreshold)
    for (long a = 0; a < nActive; ++a) {
      errors.run([&] {
        const std::size_t i = active(static_cast<std::size_t>(a));
        const auto thread = static_cast<std::size_t>(omp_get_thread_num());
        std::vector<std::uint32_t>* keep = recorded_ ? &lists_[thread] : nullptr;
        const std::size_t offset = keep ? keep->size() : 0;
        pairs += pairSums(P, cells, opt, visc, i, keep);
        if (keep) kept_[static_cast<std::size_t>(a)] = {thread, offset, keep->size() - offset};
        fallbacks += P.fallback[i];
      });
    }
    errors.rethrow();
    return RhsStats{pairs, fallbacks};
  }

 private:
  /// Pass 1: M_k over the neighbours within 2 h_k, inverted; its gradient rows G_k
  /// (∇φ_j(x_k) = w_kj G_k q_j) or, when ill-conditioned, the flag for the kernel gradient.
  void gradientRowsOf(const Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt, std::size_t k) {
    using Kernel = CubicSpline<D>;
    const Vec<D> xk = P.position(k);
    const double invH = 1.0 / P.h[k];
    MomentMatrix<D> mm;
    detail::NeighbourCache<D> nb;
    detail::gatherMoments(P, cells, xk, invH, Kernel::kSupport * P.h[k], nb, mm);
    const double cond = mm.invert();
    ill_[k] = cond <= opt.conditionLimit ? 0 : 1;
    const auto G = mm.gradientRows(invH);
    for (int a = 0; a < D; ++a)
      for (int b = 0; b <= D; ++b) rows_[k * kRow + a * (D + 1) + b] = G[a][b];
    volume_[k] = P.m[k] / P.rho[k];
    planeVolume_[k] = detail::planeVolume(P, k, opt.alpha);
  }

  /// κ of the cached neighbours weighed with the kernel at the smoothing length 1/invH
  /// (MomentMatrix::samplingQuality): the cache holds every neighbour within 2 hNear ≥ 2/invH.
  static double samplingQualityAt(const detail::NeighbourCache<D>& nb, double invH) {
    MomentMatrix<D> mm;
    for (int c = 0; c < nb.count; ++c) {
      const double q = std::sqrt(nb.r2[c]) * invH;
      if (!(q < 2.0)) continue;
      Vec<D> s;
      for (int a = 0; a < D; ++a) s[a] = nb.dx[a][c] * invH;
      mm.add(s, CubicSpline<D>::shape(q));
    }
    return mm.samplingQuality();
  }

  /// The same from a fresh gather (the general path keeps no cache).
  static double samplingQualityAt(const Particles<D>& P, const CellList<D>& cells, std::size_t i, double invH) {
    MomentMatrix<D> mm;
    detail::NeighbourCache<D> nb;
    detail::gatherMoments(P, cells, P.position(i), invH, CubicSpline<D>::kSupport / invH, nb, mm);
    return mm.samplingQuality();
  }

  /// g_k(j) = ∇φ_j(x_k) for the pair at s = x_j − x_k, r = |s| (zero outside 2 h_k).
  Vec<D> shapeGradient(const Particles<D>& P, std::size_t k, std::size_t j, const Vec<D>& s, double r) const {
    using Kernel = CubicSpline<D>;
    Vec<D> g{};
    const double h = P.h[k];
    if (r >= Kernel::kSupport * h) return g;
    if (ill_[k] != 0) return (-planeVolume_[j] * Kernel::gradFactor(r, h)) * s;
    const double invH = 1.0 / h;
    const double w = Kernel::shape(r * invH);
    const double* G = &rows_[k * kRow];
    for (int a = 0; a < D; ++a) {
      double v = G[a * (D + 1)];
      for (int b = 0; b < D; ++b) v += G[a * (D + 1) + b + 1] * (s[b] * invH);
      g[a] = v * w;
    }
    return g;
  }

  /// Pass 2 for real particle i: the candidates within 2 hNear_i cached on the stack and
  /// summed by one flat loop; a particle with too many candidates, or a neighbour on the
  /// kernel-gradient fallback, takes the general path.
  /// `keep`, if given, gets i's neighbours (recordNeighbours).
  std::size_t pairSums(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt, const ViscosityPairs& visc,
                       std::size_t i, std::vector<std::uint32_t>* keep) const {
    using Kernel = CubicSpline<D>;
    const Vec<D> xi = P.position(i);
    const double reach = Kernel::kSupport * hNear_[i];
    detail::NeighbourCache<D> nb;
    cells.forEachCandidateRun(xi, reach, [&](const std::uint32_t* first, const std::uint32_t* last) {
      nb.keepWithin(cells, xi, reach * reach, first, last);
    });
    bool simple = !generalOnly_ && !nb.overflow && ill_[i] == 0;
    for (int c = 0; simple && anyIll_ && c < nb.count; ++c) simple = ill_[nb.j[c]] == 0;
    if (!simple) return pairSumsGeneral(P, cells, opt, visc, i, keep);
    if (keep) {
      const double hi = P.h[i];
      for (int c = 0; c < nb.count; ++c) {
        const std::uint32_t j = nb.j[c];
        if (j >= P.nReal || j == i) continue;
        const double pairReach = Kernel::kSupport * std::max(hi, P.h[j]);
        if (nb.r2[c] < pairReach * pairReach) keep->push_back(j);
      }
    }
    return pairSumsCached(P, opt, visc, i, nb);
  }

  /// The pair sums over the cached candidates of i (which include i itself, whose
  /// A_ii = 0 adds nothing): gather the neighbours' fields and gradient rows, then one
  /// branch-free loop. Same formulas as pairSumsGeneral (pairTerms).
  std::size_t pairSumsCached(Particles<D>& P, const RhsOptions& opt, const ViscosityPairs& visc, std::size_t i,
                             const detail::NeighbourCache<D>& nb) const {
    using Kernel = CubicSpline<D>;
    constexpr int kCap = detail::NeighbourCache<D>::kCapacity;
    constexpr double kSupp = Kernel::kSupport;
    const int n = nb.count;
    alignas(64) double vj[D][kCap], gr[kRow][kCap], pj[kCap], rhoj[kCap], cj[kCap], hj[kCap], volj[kCap];
    alignas(64) double alpha[kCap], beta[kCap], eta[kCap], mirror[kCap];
    const std::size_t nReal = P.nReal;
    const int mi = P.mat[i];
    for (int c = 0; c < n; ++c) {
      const std::uint32_t j = nb.j[c];
      for (int k = 0; k < D; ++k) vj[k][c] = P.v[k][j];
      for (int r = 0; r < kRow; ++r) gr[r][c] = rows_[j * kRow + r];
      pj[c] = P.p[j];
      rhoj[c] = P.rho[j];
      cj[c] = P.c[j];
      hj[c] = P.h[j];
      volj[c] = volume_[j];
      mirror[c] = j >= nReal ? 1.0 : 0.0;
    }
    detail::fillViscosity(P, visc, mi, nb, alpha, beta, eta);
    const double* Gi = &rows_[i * kRow];
    double vi[D];
    for (int k = 0; k < D; ++k) vi[k] = P.v[k][i];
    const PairSide self{P.p[i], P.rho[i], P.c[i], P.h[i]};
    const double invHi = 1.0 / self.h, Vi = volume_[i];
    double f0 = 0, f1 = 0, f2 = 0, a0 = 0, a1 = 0, a2 = 0;  // Σ f A, Σ A (scalar sums for the vectoriser)
    double sWork = 0, sDiv = 0, sDvr = 0, sBnd = 0, sMu = 0, sPairs = 0;
#pragma omp simd reduction(+ : f0, f1, f2, a0, a1, a2, sWork, sDiv, sDvr, sBnd, sPairs) reduction(max : sMu)
    for (int c = 0; c < n; ++c) {
      const double r2 = nb.r2[c];
      const double r = std::sqrt(r2);
      const double invHj = 1.0 / hj[c];
      const double qi = r * invHi, qj = r * invHj;
      const double wi = Kernel::shape(qi), wj = Kernel::shape(qj);  // 0 beyond q = 2
      double s[D], dv[D], gi[D], A[D];
      for (int k = 0; k < D; ++k) {
        s[k] = nb.dx[k][c];
        dv[k] = vj[k][c] - vi[k];
      }
      // g_i(j) = w_i G_i [1, s/h_i], g_j(i) = w_j G_j [1, −s/h_j]; A = ½ (V_i g_i − V_j g_j).
      for (int k = 0; k < D; ++k) {
        double gik = Gi[k * (D + 1)], gjk = gr[k * (D + 1)][c];
        for (int b = 0; b < D; ++b) {
          gik += Gi[k * (D + 1) + b + 1] * (s[b] * invHi);
          gjk -= gr[k * (D + 1) + b + 1][c] * (s[b] * invHj);
        }
        gi[k] = gik * wi;
        A[k] = 0.5 * (Vi * gi[k] - volj[c] * gjk * wj);
      }
      double vDotX = 0.0, dvA = 0.0, dvg = 0.0, viA = 0.0;
      for (int k = 0; k < D; ++k) {
        vDotX += dv[k] * s[k];
        dvA += dv[k] * A[k];
        dvg += dv[k] * gi[k];
        viA += vi[k] * A[k];
      }
      const detail::PairTerms t =
          detail::pairTerms(vDotX, dvA, viA, self, {pj[c], rhoj[c], cj[c], hj[c]}, r2, alpha[c], beta[c], eta[c]);
      const double f = t.f, absMu = std::fabs(t.mu);
      // Pairs beyond both supports have A = 0; they still count nothing below.
      const double inside = (qi < kSupp || qj < kSupp) && r2 > 0.0 ? 1.0 : 0.0;
      f0 += f * A[0];
      a0 += A[0];
      if constexpr (D > 1) {
        f1 += f * A[D > 1 ? 1 : 0];
        a1 += A[D > 1 ? 1 : 0];
      }
      if constexpr (D > 2) {
        f2 += f * A[D > 2 ? 2 : 0];
        a2 += A[D > 2 ? 2 : 0];
      }
      sWork += t.work;
      sDiv += dvg;
      sDvr += dv[0] * gi[0];
      sBnd += mirror[c] * t.boundary;
      sMu = std::max(sMu, inside * absMu);
      sPairs += inside;
    }
    const double force[3] = {f0, f1, f2}, sumA[3] = {a0, a1, a2};
    return finish(P, opt, i, force, sumA, sWork, sDiv, sDvr, sBnd, sMu, static_cast<std::size_t>(sPairs),
                  [&] { return samplingQualityAt(nb, kSamplingScale * invHi); });
  }

  /// ρ̇, v̇, ė, ḣ of i from its sums (the hoop terms added here).
  /// `kappa()` gives i's sampling quality, asked for only where h is compressing.
  template <class V, class Kappa>
  std::size_t finish(Particles<D>& P, const RhsOptions& opt, std::size_t i, const V& force, const V& sumA, double work,
                     double divV, double dvrdr, double boundary, double maxMu, std::size_t pairs,
                     const Kappa& kappa) const {
    const double hi = P.h[i], pi = P.p[i], rhoi = P.rho[i], vr = P.v[0][i];
    double hoop = 0.0, hoopForce = 0.0;
    if (opt.alpha > 0) {
      const double rr = P.x[0][i];
      hoop = rr > opt.axisEpsilon * hi ? vr / rr : dvrdr;
      hoopForce = rr < kAxisZone * hi ? 2.0 * pi * sumA[0] : opt.alpha * pi * P.m[i] / (rhoi * rr);
    }
    const double mi = P.m[i];
    P.drho[i] = -rhoi * (divV + opt.alpha * hoop);
    for (int k = 0; k < D; ++k) P.a[k][i] = force[k] / mi;
    P.a[0][i] += hoopForce / mi;
    P.de[i] = (work - vr * hoopForce) / mi;
    P.dh[i] = smoothingRate(opt, hi / D * divV, kappa);
    P.maxMu[i] = maxMu;
    P.boundaryPower[i] = boundary;
    P.fallback[i] = ill_[i];
    return pairs;
  }

  /// ḣ_i: the paper's (h/d) ∇·v (DESIGN §2), except that a compressing h shrinks slower
  /// where the support samples some direction poorly, and not at all where it is worse than
  /// the floor κ_f:  ḣ = (h/d) ∇·v · clamp((κ_i − κ_f)/0.1, 0, 1)  when ∇·v < 0.
  /// Why: under a uniaxial compression the isotropic rule shrinks h with the area, below the
  /// unchanged spacing across the compression, and the antisymmetrised pair force is then
  /// unstable across the rows (a Noh cylinder run as an (r, z) slab loses its z-symmetry,
  /// docs/theory.md). κ_i is measured with the kernel at h_i/1.6 (1.6 the usual h/dx), so
  /// the floor κ_f = 0.8 holds h ≳ 1.3 times the largest local spacing; an isotropic
  /// compression of a well-sampled set (κ ≈ 1) is not affected. Not in 1D, where the
  /// compression has no across and h ∝ 1/ρ follows the spacing exactly.
  template <class Kappa>
  static double smoothingRate(const RhsOptions& opt, double rate, const Kappa& kappa) {
    if (D == 1 || !(rate < 0.0) || opt.hSamplingFloor <= 0.0) return rate;
    return rate * std::clamp((kappa() - opt.hSamplingFloor) / kSamplingBand, 0.0, 1.0);
  }

  /// Pass 2, the general path: every candidate swept again, shape gradients one by one.
  std::size_t pairSumsGeneral(Particles<D>& P, const CellList<D>& cells, const RhsOptions& opt,
                              const ViscosityPairs& visc, std::size_t i, std::vector<std::uint32_t>* keep = nullptr) const {
    using Kernel = CubicSpline<D>;
    const Vec<D> xi = P.position(i);
    const Vec<D> vi = P.velocity(i);
    const double hi = P.h[i];
    const double Vi = volume_[i];
    const std::size_t nReal = P.nReal;
    const double kSupp = Kernel::kSupport;
    Vec<D> force{};        // Σ f_ij A_ij
    Vec<D> sumA{};         // Σ A_ij
    double work = 0.0;     // ½ Σ f_ij (v_j − v_i)·A_ij
    double divV = 0.0;     // Σ (v_j − v_i)·g_i(j)
    double dvrdr = 0.0;    // Σ (v_j − v_i)_r ∂φ_j/∂r
    double boundary = 0.0; // Σ_{mirror j} ½ f_ij (v_i + v_j)·A_ij
    double maxMu = 0.0;
    std::size_t pairs = 0;
    // Every j within 2 max(h_i, h_j) ≤ 2 hNear_i.
    cells.forEachCandidate(xi, kSupp * hNear_[i], [&](std::uint32_t j) {
      if (j == i) return;
      Vec<D> s, dv;
      detail::pairDeltas(P, j, xi, vi, s, dv);
      const double r2 = norm2(s);
      const double reach = kSupp * std::max(hi, P.h[j]);
      if (r2 >= reach * reach) return;
      if (keep && j < nReal) keep->push_back(j);
      const double r = std::sqrt(r2);
      ++pairs;
      const Vec<D> gi = shapeGradient(P, i, j, s, r);
      const Vec<D> gj = shapeGradient(P, j, i, -1.0 * s, r);
      const Vec<D> A = 0.5 * (Vi * gi - volume_[j] * gj);
      const double dvA = dot(dv, A);
      const detail::PairTerms t = detail::pairTermsOf(P, visc, i, j, dot(dv, s), dvA, dot(vi, A), r2);
      maxMu = std::max(maxMu, std::fabs(t.mu));
      force += t.f * A;
      sumA += A;
      work += t.work;
      divV += dot(dv, gi);
      dvrdr += dv[0] * gi[0];
      if (j >= nReal) boundary += t.boundary;
    });
    return finish(P, opt, i, force, sumA, work, divV, dvrdr, boundary, maxMu, pairs,
                  [&] { return samplingQualityAt(P, cells, i, kSamplingScale / hi); });
  }

  std::vector<double> rows_;           ///< G_k, D × (D + 1) per particle
  std::vector<std::uint8_t> ill_;      ///< 1: particle k uses the kernel gradient
  std::vector<double> volume_;         ///< V_k = m_k/ρ_k
  std::vector<double> planeVolume_;    ///< the fallback's in-plane volume
  std::vector<double> hNear_;          ///< the largest h within 2 h_max of each particle
  std::vector<double> cellMax_, nearMax_;  ///< scratch of CellList::maxNearby
  std::vector<std::uint32_t> rowsOf_;      ///< pass 1's particles when only some are active
  std::vector<std::uint8_t> nearCells_;    ///< scratch of CellList::particlesNear
  std::vector<double> seedRadius_;         ///< scratch of CellList::particlesNear
  std::vector<std::uint32_t> activeCells_;  ///< scratch of CellList::maxNearbyOf and particlesNear
  bool anyIll_ = false;  ///< some particle is on the fallback (else no neighbour needs checking)
  bool record_ = false, recorded_ = false;  ///< recordNeighbours; the last compute() did
  struct Kept {
    std::size_t thread, offset, count;
  };
  std::vector<std::vector<std::uint32_t>> lists_;  ///< the kept neighbours, one list per thread
  std::vector<Kept> kept_;                         ///< where each active particle's are
  bool generalOnly_ = false;
};

}  // namespace undex
