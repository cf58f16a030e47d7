// The heap-allocation counter of tests/cpp/alloc_counter.hpp: this file replaces the global
// operator new / delete (all variants) and, on glibc without a sanitizer, interposes the C
// allocation functions (Eigen's dynamic matrices allocate through std::malloc), for every test
// executable it is linked into (tests/cpp/CMakeLists.txt), whichever test files that build holds.
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "alloc_counter.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define ANTISWAY_TEST_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#ifndef ANTISWAY_TEST_SANITIZED
#define ANTISWAY_TEST_SANITIZED 1
#endif
#endif

// Sanitizers intercept malloc themselves: only operator new is counted there.
#if defined(__GLIBC__) && !defined(ANTISWAY_TEST_SANITIZED)
#define ANTISWAY_TEST_INTERPOSE_MALLOC 1
#else
#define ANTISWAY_TEST_INTERPOSE_MALLOC 0
#endif

namespace {
// Constant-initialised (constexpr constructor): usable before any dynamic initialisation.
std::atomic<std::uint64_t> g_new_calls{0};
std::atomic<std::uint64_t> g_malloc_calls{0};

}  // namespace

#if ANTISWAY_TEST_INTERPOSE_MALLOC
// glibc's own allocator under its exported internal names: the interposed functions forward to
// it, so every block still belongs to one allocator whichever function frees it.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);

void* malloc(std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(ptr, size);
}
void free(void* ptr) noexcept { __libc_free(ptr); }
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace {

void* raw_malloc(std::size_t n) noexcept {
#if ANTISWAY_TEST_INTERPOSE_MALLOC
  return __libc_malloc(n);  // not through the counted malloc: counted once, as operator new
#else
  return std::malloc(n);
#endif
}

void* raw_aligned(std::size_t alignment, std::size_t n) noexcept {
  if (alignment < sizeof(void*)) alignment = sizeof(void*);
#if ANTISWAY_TEST_INTERPOSE_MALLOC
  return __libc_memalign(alignment, n);
#else
  void* p = nullptr;
  return posix_memalign(&p, alignment, n) == 0 ? p : nullptr;
#endif
}

void raw_free(void* p) noexcept {
#if ANTISWAY_TEST_INTERPOSE_MALLOC
  __libc_free(p);
#else
  std::free(p);
#endif
}

void* counted_new(std::size_t n, std::size_t alignment, bool nothrow) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (n == 0) n = 1;
  for (;;) {
    void* p = alignment == 0 ? raw_malloc(n) : raw_aligned(alignment, n);
    if (p) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) {
      if (nothrow) return nullptr;
      throw std::bad_alloc();
    }
    if (nothrow) {
      try {
        handler();
      } catch (...) {
        return nullptr;
      }
    } else {
      handler();
    }
  }
}

}  // namespace

void* operator new(std::size_t n) { return counted_new(n, 0, false); }
void* operator new[](std::size_t n) { return counted_new(n, 0, false); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_new(n, 0, true); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_new(n, 0, true); }
void* operator new(std::size_t n, std::align_val_t a) { return counted_new(n, static_cast<std::size_t>(a), false); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted_new(n, static_cast<std::size_t>(a), false); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_new(n, static_cast<std::size_t>(a), true);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return counted_new(n, static_cast<std::size_t>(a), true);
}
void operator delete(void* p) noexcept { raw_free(p); }
void operator delete[](void* p) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t) noexcept { raw_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { raw_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { raw_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { raw_free(p); }

namespace antisway::test_support {

std::uint64_t operator_new_calls() noexcept { return g_new_calls.load(std::memory_order_relaxed); }
std::uint64_t malloc_calls() noexcept { return g_malloc_calls.load(std::memory_order_relaxed); }
bool malloc_counting_enabled() noexcept { return ANTISWAY_TEST_INTERPOSE_MALLOC != 0; }

}  // namespace antisway::test_support
