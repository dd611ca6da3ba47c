// SPDX-License-Identifier: BSD-3-Clause
// Replaces the global operator new/delete of a test executable with counting versions.
// Include this header from exactly one source file of the executable (it defines the
// replacement functions), then count with allocation_count() or AllocationCounter.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

namespace glidetrack::test {

inline std::atomic<long> g_allocations{0};

/// Allocations made by this process so far.
inline long allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

/// Counts the allocations made while it is alive.
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocation_count()) {}
  long count() const { return allocation_count() - start_; }

 private:
  long start_;
};

inline void* counted_alloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

inline void* counted_aligned_alloc(std::size_t n, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = nullptr;
  const std::size_t a = std::max(static_cast<std::size_t>(al), sizeof(void*));
  if (posix_memalign(&p, a, n == 0 ? 1 : n) != 0) throw std::bad_alloc();
  return p;
}

}  // namespace glidetrack::test

// The replaced operators allocate with malloc and free with free. Where one is inlined into
// the other (-O1 and above), GCC takes the pair for new against free and warns.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) { return glidetrack::test::counted_alloc(n); }
void* operator new[](std::size_t n) { return glidetrack::test::counted_alloc(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  glidetrack::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  glidetrack::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* operator new(std::size_t n, std::align_val_t al) { return glidetrack::test::counted_aligned_alloc(n, al); }
void* operator new[](std::size_t n, std::align_val_t al) { return glidetrack::test::counted_aligned_alloc(n, al); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
