#include "sim/memory_budget.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "kernel/cubic_spline.hpp"
#include "sim/initial_conditions.hpp"

namespace undex {

double bytesPerParticle(int dimension) {
  // Measured (bench/memory_slope.sh): peak resident set ("Maximum resident set size" of
  // /usr/bin/time -v) of `undex run` on a box [0, 1]^D of ideal gas (two states, walls on
  // every face, 5 steps, no snapshots, the final checkpoint written), two threads, at two
  // particle counts per dimension; the figure is the slope between them against the lattice
  // sites and mirror particles estimateSize counts (the base, ~11 MB, is the program itself).
  // Per mode, in bytes per particle:
  //              particles (sites + mirrors)   mls global   mls individual   mls_conservative global / individual
  //   D = 1      1.0e5 → 1.0e6                 446          501              526 / 651
  //   D = 2      1.15e5 → 1.01e6               533          585              634 / 902
  //   D = 3      6.36e5 → 1.60e6               589          635              767 / 1318
  // The figure is the worst mode's (mls_conservative with individual steps), rounded up.
  // Most of it is the particle store, the neighbour caches of the right-hand side, with
  // individual steps the neighbours the limiter reads, and at the end the checkpoint's HDF5
  // image, built in memory.
  switch (dimension) {
    case 1: return 700.0;
    case 2: return 950.0;
    default: return 1350.0;
  }
}

SizeEstimate estimateSize(const CaseSpec& c, double stopAbove) {
  SizeEstimate e;
  e.lattice = latticeSiteCount(c, stopAbove);
  e.partial = c.particles.lattice == LatticeKind::Polar && e.lattice > stopAbove;  // a Cartesian count is whole
  const std::vector<double> counts = latticeAxisCounts(c);
  const double reach = CubicSpline<1>::kSupport * c.particles.hFactor * c.particles.dx;
  double padded = 1.0;  // the lattice with its mirror layers, over the lattice
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const double spacing = (c.geometry.max[k] - c.geometry.min[k]) / counts[k];
    // Sites (j + ½) spacing from a face are mirrored while within the support 2 h0.
    const double layers = std::min(counts[k], std::ceil(reach / spacing - 0.5));
    int faces = 0;
    for (const BoundarySpec& b : c.boundaries[k]) faces += b.kind != BoundaryKind::Open ? 1 : 0;
    padded *= 1.0 + faces * layers / counts[k];
  }
  e.ghosts = std::round(e.lattice * (padded - 1.0));  // a whole number of particles, not a product's round-off
  e.bytes = (e.lattice + e.ghosts) * bytesPerParticle(dimension(c.geometry.type));
  return e;
}

namespace {

/// The number in the first line of `file`, or 0 when it is missing, "max" or not a number.
double readLimitFile(const char* file) {
  std::ifstream in(file);
  in.exceptions(std::ios::badbit);  // a failed allocation throws, not reads as no limit
  std::string text;
  if (!(in >> text)) return 0.0;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size() && v > 0.0 ? v : 0.0;
}

}  // namespace

MemoryLimit machineMemory() {
  MemoryLimit m{static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE)),
                "physical memory"};
  // cgroup v2, then v1 (whose "no limit" is a number near 2^63, above any physical memory).
  for (const char* file : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    const double limit = readLimitFile(file);
    if (limit > 0.0 && limit < m.bytes) m = {limit, "cgroup memory limit"};
  }
  return m;
}

MemoryLimit memoryLimit(double maxMemory, const std::string& maxMemoryText) {
  MemoryLimit m = machineMemory();
  if (maxMemory > 0.0 && maxMemory < m.bytes) m = {maxMemory, "--max-memory=" + maxMemoryText};
  return m;
}

double parseMemorySize(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return std::invalid_argument(fmt::format("expected a size such as 8G, 500M or 1.5G (units of 1024 bytes: K, M, G, "
                                             "T), got '{}': {}",
                                             text, why));
  };
  double v = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [rest, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || rest == begin) throw bad("it does not start with a number");
  std::string unit(rest, end);
  std::transform(unit.begin(), unit.end(), unit.begin(), [](unsigned char ch) { return std::toupper(ch); });
  if (unit.size() > 1 && unit.back() == 'B') unit.pop_back();  // 8GB, 8GIB
  if (unit.size() > 1 && unit.back() == 'I') unit.pop_back();  // 8GI
  double scale = 0.0;
  if (unit.empty() || unit == "B") scale = 1.0;
  else if (unit == "K") scale = 1024.0;
  else if (unit == "M") scale = 1024.0 * 1024.0;
  else if (unit == "G") scale = 1024.0 * 1024.0 * 1024.0;
  else if (unit == "T") scale = 1024.0 * 1024.0 * 1024.0 * 1024.0;
  else throw bad(fmt::format("unknown unit '{}'", std::string(rest, end)));
  const double bytes = v * scale;
  if (!(bytes >= 1.0) || !std::isfinite(bytes)) throw bad("it must be at least 1 byte and finite");
  return bytes;
}

std::string formatBytes(double bytes) {
  const double mib = bytes / (1024.0 * 1024.0);
  return mib < 1024.0 ? fmt::format("{:.3g} MiB", mib) : fmt::format("{:.3g} GiB", mib / 1024.0);
}

void checkMemory(const CaseSpec& c, const MemoryLimit& limit) {
  const int dim = dimension(c.geometry.type);
  const double perParticle = bytesPerParticle(dim);
  const SizeEstimate e = estimateSize(c, limit.bytes / perParticle);
  if (!e.partial && e.bytes <= limit.bytes) return;
  std::string domain;
  for (int k = 0; k < dim; ++k)
    domain += fmt::format("{}[{:g}, {:g}]", k > 0 ? " × " : "", c.geometry.min[k], c.geometry.max[k]);
  const bool fromOption = limit.source.starts_with("--max-memory");
  throw CaseError(
      c.source, 0, "particles.dx",
      fmt::format("dx = {:g} m over the domain {} m lays {}{:.3g} particles and ~{:.3g} mirror particles: {}{} at {:.0f} "
                  "bytes per particle, more than the memory limit {} ({})",
                  c.particles.dx, domain, e.partial ? "more than " : "~", e.lattice, e.ghosts, e.partial ? "over " : "~",
                  formatBytes(e.bytes), perParticle, formatBytes(limit.bytes), limit.source),
      fromOption ? "use a larger particles.dx, a smaller domain (geometry.min, geometry.max) or a larger --max-memory"
                 : "use a larger particles.dx or a smaller domain (geometry.min, geometry.max)");
}

}  // namespace undex
