// Heap-allocation counter for the test executable.
//
// tests/cpp/alloc_counter.cpp replaces the global operator new / operator delete (every variant:
// plain, array, nothrow, aligned, sized) and, on glibc without a sanitizer, also interposes
// malloc / calloc / realloc / aligned_alloc / memalign / posix_memalign (Eigen's dynamic
// matrices allocate through std::malloc, not operator new). The replacements apply to the whole
// test executable it is linked into, so any test file may include this header and use the counter:
//
//   antisway::test_support::AllocationCounter count;   // starts counting here
//   ... code under test ...
//   EXPECT_EQ(count.count(), 0u);
//
// The counters are process-wide atomics (relaxed): an allocation by another thread during the
// measurement is counted too, which can only make a test stricter, never hide an allocation.
#pragma once

#include <cstdint>

namespace antisway::test_support {

// Calls of any replaced operator new since program start.
std::uint64_t operator_new_calls() noexcept;
// Calls of malloc, calloc, realloc, aligned_alloc, memalign or posix_memalign made outside the
// replaced operator new, since program start. Always 0 when malloc_counting_enabled() is false.
std::uint64_t malloc_calls() noexcept;
// True when the C allocation functions are interposed (glibc, no address/thread/memory sanitizer).
bool malloc_counting_enabled() noexcept;

// Scoped reader: counts the allocations made between its construction (or restart()) and the
// moment one of the accessors is called.
class AllocationCounter {
 public:
  AllocationCounter() noexcept { restart(); }
  void restart() noexcept {
    new0_ = operator_new_calls();
    malloc0_ = malloc_calls();
  }
  std::uint64_t new_calls() const noexcept { return operator_new_calls() - new0_; }
  std::uint64_t c_calls() const noexcept { return malloc_calls() - malloc0_; }
  // Every heap allocation seen: operator new plus the C functions called directly.
  std::uint64_t count() const noexcept { return new_calls() + c_calls(); }

 private:
  std::uint64_t new0_ = 0;
  std::uint64_t malloc0_ = 0;
};

}  // namespace antisway::test_support
