// Eigen's heap guard for the allocation tests. In the EIGEN_RUNTIME_NO_MALLOC build
// (-DANTISWAY_EIGEN_NO_MALLOC=ON) a ForbidEigenMalloc in scope makes any heap allocation Eigen
// attempts abort the test; in the normal build it does nothing and kGuardActive is false, so a
// test that needs the guard can skip itself (the operator-new counter of alloc_counter.hpp covers
// that build).
#pragma once

#include <Eigen/Core>

namespace antisway::test {

#ifdef EIGEN_RUNTIME_NO_MALLOC
struct ForbidEigenMalloc {
  ForbidEigenMalloc() { Eigen::internal::set_is_malloc_allowed(false); }
  ~ForbidEigenMalloc() { Eigen::internal::set_is_malloc_allowed(true); }
  ForbidEigenMalloc(const ForbidEigenMalloc&) = delete;
  ForbidEigenMalloc& operator=(const ForbidEigenMalloc&) = delete;
};
constexpr bool kGuardActive = true;
#else
struct ForbidEigenMalloc {};
constexpr bool kGuardActive = false;
#endif

}  // namespace antisway::test
