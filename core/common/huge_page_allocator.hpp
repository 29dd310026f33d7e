#pragma once
/// \file
/// An allocator for large arrays that are read at random (the packing's front, its grid):
/// blocks of 2 MiB and more are aligned to 2 MiB and the kernel is asked to back them
/// with huge pages. Each such page replaces 512 small ones, so the first touch costs one
/// page fault instead of 512 and a random read far less often misses the TLB. On a
/// system without transparent huge pages the advice is ignored and the memory is plain.
/// Smaller blocks come from the standard allocator.

#include <cstddef>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace soilfabric {

/// A std::allocator that gives blocks of at least kHugePageBytes huge pages where it can.
template <typename T>
class HugePageAllocator {
 public:
  using value_type = T;
  static constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: rebinding

  T* allocate(std::size_t n) {
    if (!isLarge(n)) return std::allocator<T>{}.allocate(n);
    // No object may exceed PTRDIFF_MAX bytes, rounding included.
    constexpr auto kLargestBytes =
        static_cast<std::size_t>(std::numeric_limits<std::ptrdiff_t>::max());
    if (n > (kLargestBytes - kHugePageBytes) / sizeof(T)) throw std::bad_array_new_length();
    void* block = std::aligned_alloc(kHugePageBytes, roundedBytes(n));
    if (block == nullptr) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    // Advice only: where the kernel cannot, or will not, the block stays in small pages.
    madvise(block, roundedBytes(n), MADV_HUGEPAGE);
#endif
    return static_cast<T*>(block);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    if (!isLarge(n)) {
      std::allocator<T>{}.deallocate(p, n);
    } else {
      std::free(p);
    }
  }

  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }

 private:
  static bool isLarge(std::size_t n) { return n >= kHugePageBytes / sizeof(T); }
  // aligned_alloc wants a multiple of the alignment.
  static std::size_t roundedBytes(std::size_t n) {
    return (n * sizeof(T) + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
  }
};

}  // namespace soilfabric
