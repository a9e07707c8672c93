#pragma once
// An allocator for the nodes of the optimizer's sums (Poly, a std::map of monomials): nodes of
// one size come from a free list, refilled a chunk at a time, instead of one malloc and free
// each (the allocator was a fifth of the generator's instructions). Memory freed goes back to
// the list and is reused, not returned to the system. One pool per thread and node size.
// Internal to the generator library.

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace symdyn::opt {

template <std::size_t Size, std::size_t Align>
class NodePool {
 public:
  static NodePool& get() {
    thread_local NodePool pool;
    return pool;
  }
  void* take() {
    if (!free_) refill();
    Free* f = free_;
    free_ = f->next;
    return f;
  }
  void give(void* p) {
    Free* f = static_cast<Free*>(p);
    f->next = free_;
    free_ = f;
  }

 private:
  struct Free {
    Free* next;
  };
  static constexpr std::size_t kSlot = (Size < sizeof(Free) ? sizeof(Free) : Size);
  static constexpr std::size_t kStride = (kSlot + Align - 1) / Align * Align;
  static constexpr std::size_t kPerChunk = 256;
  void refill() {
    chunks_.emplace_back(new (std::align_val_t(Align)) unsigned char[kStride * kPerChunk]);
    unsigned char* base = chunks_.back().get();
    for (std::size_t i = kPerChunk; i-- > 0;) give(base + i * kStride);
  }
  struct AlignedDelete {
    void operator()(unsigned char* p) const { ::operator delete[](p, std::align_val_t(Align)); }
  };
  Free* free_ = nullptr;
  std::vector<std::unique_ptr<unsigned char[], AlignedDelete>> chunks_;  // reachable: no leak
};

template <class T>
struct PoolAllocator {
  using value_type = T;
  PoolAllocator() noexcept = default;
  template <class U>
  PoolAllocator(const PoolAllocator<U>&) noexcept {}  // NOLINT: rebinding, as std::allocator
  T* allocate(std::size_t n) {
    if (n != 1) return std::allocator<T>().allocate(n);
    return static_cast<T*>(NodePool<sizeof(T), alignof(T)>::get().take());
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n != 1) return std::allocator<T>().deallocate(p, n);
    NodePool<sizeof(T), alignof(T)>::get().give(p);
  }
  template <class U>
  bool operator==(const PoolAllocator<U>&) const noexcept {
    return true;
  }
  template <class U>
  bool operator!=(const PoolAllocator<U>&) const noexcept {
    return false;
  }
};

}  // namespace symdyn::opt
