// The test hook that makes one heap allocation of the `undex` process fail: UNDEX_FAIL_ALLOC.
// It lives in the executable only (a replaced global operator new would otherwise replace
// the tests' and every other program's that links the library).
#pragma once

#include <cstdint>
#include <new>

namespace undex::app {

/// What UNDEX_FAIL_ALLOC asks for: nothing (unset or empty), `n` (the n-th heap allocation
/// from arming throws std::bad_alloc, n >= 1) or `count` (none fails; the count is reported
/// at exit). Throws std::invalid_argument on any other value.
struct AllocationFaultSpec {
  std::uint64_t failAt = 0;  ///< 0: none fails
  bool count = false;
  static AllocationFaultSpec parse(const char* spec);
};

/// The std::bad_alloc the hook throws: its what() says so.
class InjectedBadAlloc : public std::bad_alloc {
 public:
  const char* what() const noexcept override { return "std::bad_alloc (injected by UNDEX_FAIL_ALLOC)"; }
};

/// Whether this build replaces operator new. Not under UNDEX_SANITIZE: AddressSanitizer
/// replaces it itself, and its new/delete mismatch and leak checks need its own.
bool allocationFaultsAvailable();

/// Starts counting heap allocations from here (main's first statement) as `spec` asks. An
/// allocation before it (static initialisation of the libraries) is not counted: an
/// exception there could not be caught. Call once, before any thread is started.
void armAllocationFaults(const AllocationFaultSpec& spec);

/// The heap allocations counted since armAllocationFaults (every operator new and new[],
/// sized, aligned and nothrow alike).
std::uint64_t allocationCount();

}  // namespace undex::app
