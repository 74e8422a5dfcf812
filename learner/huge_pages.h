#pragma once
// An allocator that backs large arrays with transparent huge pages.
//
// Why: a training run touches its Q-table's memory for the first time as the table grows, and
// on virtual machines every first touch of a 4 KiB page is an expensive fault. Measured on the
// paper field (N = 3, delta = 2), first-touch faults took ~40% of a whole training run; with
// 2 MiB pages there are a handful instead of a thousand. Small allocations use operator new.
#include <sys/mman.h>

#include <cstddef>
#include <new>

namespace fieldcov::learner {

/// Bytes from which an allocation is served by whole 2 MiB huge pages.
inline constexpr std::size_t kHugeThreshold = std::size_t{256} << 10;
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// Rounds `bytes` up to whole huge pages.
constexpr std::size_t huge_round(std::size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

/// Allocates `bytes` zeroed bytes: huge-page aligned mmap at or above kHugeThreshold.
inline void* huge_alloc(std::size_t bytes) {
  if (bytes < kHugeThreshold) return ::operator new(bytes);
  const std::size_t size = huge_round(bytes);
  // Over-map by one page, then trim to a 2 MiB-aligned range so the kernel can use huge pages.
  void* raw =
      mmap(nullptr, size + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (base + kHugePage - 1) & ~(kHugePage - 1);
  if (aligned > base) munmap(raw, aligned - base);
  const std::uintptr_t end = base + size + kHugePage;
  if (end > aligned + size) munmap(reinterpret_cast<void*>(aligned + size), end - (aligned + size));
  madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(aligned);
}

/// Frees what huge_alloc(bytes) returned.
inline void huge_free(void* p, std::size_t bytes) {
  if (bytes < kHugeThreshold) {
    ::operator delete(p);
  } else {
    munmap(p, huge_round(bytes));
  }
}

/// A standard allocator over huge_alloc, for containers with large, randomly accessed arrays.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT: rebinding converts implicitly
  T* allocate(std::size_t n) { return static_cast<T*>(huge_alloc(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) { huge_free(p, n * sizeof(T)); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const {
    return true;
  }
};

}  // namespace fieldcov::learner
