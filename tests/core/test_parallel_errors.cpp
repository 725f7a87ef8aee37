// ParallelErrors (src/core/parallel_errors.hpp): an exception thrown in an OpenMP loop comes
// out of it, after the loop, instead of ending the program.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/parallel_errors.hpp"

namespace undex {
namespace {

TEST(ParallelErrors, AnExceptionInOneIterationIsRethrownAfterTheLoop) {
  constexpr long n = 10000;
  std::vector<int> ran(n, 0);
  ParallelErrors errors;
#pragma omp parallel for num_threads(2) schedule(static)
  for (long i = 0; i < n; ++i)
    errors.run([&] {
      if (i == 7001) throw std::bad_alloc();
      ran[static_cast<std::size_t>(i)] = 1;
    });
  EXPECT_THROW(errors.rethrow(), std::bad_alloc);
  long count = 0;
  for (const int r : ran) count += r;
  EXPECT_EQ(count, n - 1) << "the other iterations run to the end of the loop";
  EXPECT_NO_THROW(errors.rethrow()) << "rethrown once";
}

TEST(ParallelErrors, OfManyExceptionsOneComesOutAndNoneWithout) {
  ParallelErrors errors;
#pragma omp parallel for num_threads(2) schedule(static)
  for (long i = 0; i < 1000; ++i)
    errors.run([&] {
      if (i % 100 == 3) throw std::runtime_error("iteration " + std::to_string(i));
    });
  try {
    errors.rethrow();
    ADD_FAILURE() << "no exception came out";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("iteration ", 0), 0u) << e.what();
  }
  ParallelErrors none;
#pragma omp parallel for num_threads(2) schedule(static)
  for (long i = 0; i < 1000; ++i) none.run([] {});
  EXPECT_NO_THROW(none.rethrow());
}

}  // namespace
}  // namespace undex
