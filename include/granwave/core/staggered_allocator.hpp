#pragma once
// An allocator for columns that are read at the same index in one loop (the force
// pass's per-item results). Large blocks come from mmap at the same offset within a page,
// so the elements at one index of a dozen columns all fall into the same L1 set (and L2
// set) and evict each other. This allocator starts each block a different number of
// cache lines into its allocation, cycling over 63 offsets, which spreads them over the
// sets. Only speed depends on it; the values stored are untouched.
#include <atomic>
#include <cstddef>
#include <new>
#include <vector>

namespace granwave {

namespace detail {
inline std::size_t next_stagger() {
  static std::atomic<std::size_t> count{0};
  constexpr std::size_t kLine = 64, kOffsets = 63;
  return kLine * (1 + count.fetch_add(1, std::memory_order_relaxed) % kOffsets);
}
}  // namespace detail

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t offset = detail::next_stagger();
    auto* base = static_cast<std::byte*>(
        ::operator new (n * sizeof(T) + offset, std::align_val_t{kAlignment}));
    // The offset is kept just before the block, for deallocate().
    std::byte* block = base + offset;
    *reinterpret_cast<std::size_t*>(block - sizeof(std::size_t)) = offset;
    return reinterpret_cast<T*>(block);
  }
  void deallocate(T* p, std::size_t) {
    auto* block = reinterpret_cast<std::byte*>(p);
    const std::size_t offset = *reinterpret_cast<std::size_t*>(block - sizeof(std::size_t));
    ::operator delete (block - offset, std::align_val_t{kAlignment});
  }
  template <class U>
  bool operator==(const StaggeredAllocator<U>&) const {
    return true;
  }

 private:
  static constexpr std::size_t kAlignment = 64;
};

template <class T>
using StaggeredColumn = std::vector<T, StaggeredAllocator<T>>;

}  // namespace granwave
