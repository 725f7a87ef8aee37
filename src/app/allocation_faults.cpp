// UNDEX_FAIL_ALLOC: the replaced global operator new and delete of the `undex` executable.
//
// Every replaceable form is replaced, so that all of them count and each pairs with its
// delete: new and new[], plain, aligned (std::align_val_t) and nothrow, on malloc and
// posix_memalign; every delete frees. Unarmed (the program before main, or without the
// variable) they behave as the library's own: the new-handler loop, then std::bad_alloc.
// Armed, each call counts one allocation, and the n-th throws InjectedBadAlloc (the nothrow
// forms return nullptr instead, as they do when memory runs out).
//
// Not under UNDEX_SANITIZE: AddressSanitizer brings its own operator new, whose
// new/delete mismatch checks and leak reports need it to stay.
#include "allocation_faults.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace undex::app {

AllocationFaultSpec AllocationFaultSpec::parse(const char* spec) {
  AllocationFaultSpec s;
  if (spec == nullptr || *spec == '\0') return s;
  const std::string text(spec);
  if (text == "count") {
    s.count = true;
    return s;
  }
  const bool digits = text.size() < 19 && text.find_first_not_of("0123456789") == std::string::npos;
  if (digits) s.failAt = std::stoull(text);
  if (!digits || s.failAt == 0)
    throw std::invalid_argument("UNDEX_FAIL_ALLOC=" + text + ": expected n >= 1 (the n-th heap allocation from the "
                                "start of main throws std::bad_alloc) or count (report the allocations at exit)");
  return s;
}

namespace {

// The hook's state, the only global state it needs: operator new is called with no object
// to keep it in. Set once by armAllocationFaults, before any thread starts; then only the
// count changes. The count is atomic because the OpenMP threads allocate too (the rare
// growth of a per-thread list); an allocation pays one relaxed increment.
std::atomic<bool> armed{false};
std::atomic<std::uint64_t> allocations{0};
std::uint64_t failAt = 0;  // 0: none fails

/// Counts one allocation; whether it is the one to fail.
bool injectedFailure() noexcept {
  if (!armed.load(std::memory_order_relaxed)) return false;
  return allocations.fetch_add(1, std::memory_order_relaxed) + 1 == failAt;
}

/// The standard operator new: the new-handler loop, then std::bad_alloc. `align` 0: malloc's.
void* allocate(std::size_t size, std::size_t align) {
  if (injectedFailure()) throw InjectedBadAlloc();
  if (size == 0) size = 1;  // a distinct pointer for each zero-size allocation
  for (;;) {
    void* p = nullptr;
    if (align == 0) p = std::malloc(size);
    else if (posix_memalign(&p, std::max(align, sizeof(void*)), size) != 0) p = nullptr;
    if (p != nullptr) return p;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}

void* allocateOrNull(std::size_t size, std::size_t align) noexcept {
  try {
    return allocate(size, align);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

}  // namespace

#ifdef UNDEX_SANITIZE
bool allocationFaultsAvailable() { return false; }
#else
bool allocationFaultsAvailable() { return true; }
#endif

void armAllocationFaults(const AllocationFaultSpec& spec) {
  if (spec.failAt == 0 && !spec.count) return;
  failAt = spec.failAt;
  allocations.store(0, std::memory_order_relaxed);
  armed.store(true, std::memory_order_relaxed);
}

std::uint64_t allocationCount() { return allocations.load(std::memory_order_relaxed); }

}  // namespace undex::app

#ifndef UNDEX_SANITIZE

namespace {
std::size_t alignOf(std::align_val_t a) { return static_cast<std::size_t>(a); }
}  // namespace

void* operator new(std::size_t n) { return undex::app::allocate(n, 0); }
void* operator new[](std::size_t n) { return undex::app::allocate(n, 0); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return undex::app::allocateOrNull(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return undex::app::allocateOrNull(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return undex::app::allocate(n, alignOf(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return undex::app::allocate(n, alignOf(a)); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return undex::app::allocateOrNull(n, alignOf(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return undex::app::allocateOrNull(n, alignOf(a));
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

#endif  // UNDEX_SANITIZE
