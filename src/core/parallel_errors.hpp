// Exceptions out of OpenMP parallel loops: one may not leave a parallel region (the program
// would std::terminate), so each iteration that can throw runs through a ParallelErrors,
// which keeps the first exception, and the caller rethrows it after the loop.
#pragma once

#include <exception>
#include <utility>

namespace undex {

/// The first exception thrown by the iterations of one parallel loop:
///
///     ParallelErrors errors;
///     #pragma omp parallel for
///     for (long i = 0; i < n; ++i) errors.run([&] { ...; });
///     errors.rethrow();
///
/// On the path without an exception an iteration costs nothing more (the try block is
/// table-driven): no atomic, no lock. The omp critical section is taken only by an
/// iteration that threw. The loop runs to its end after an exception (an OpenMP loop
/// cannot be left early); the iterations after it see the state it left, which the
/// rethrown exception makes the caller discard.
class ParallelErrors {
 public:
  template <class F>
  void run(F&& iteration) noexcept {
    try {
      std::forward<F>(iteration)();
    } catch (...) {
      keep(std::current_exception());
    }
  }

  /// Rethrows the first exception kept, if any (then none is kept).
  void rethrow() {
    if (first_) std::rethrow_exception(std::exchange(first_, nullptr));
  }

 private:
  void keep(std::exception_ptr e) noexcept {
#pragma omp critical(undex_parallel_errors)
    if (!first_) first_ = std::move(e);
  }

  std::exception_ptr first_;
};

}  // namespace undex
