// The symdyn command's operator new and delete: a size-class allocator for small blocks.
//
// Generation allocates and frees millions of small objects (GiNaC's expressions, the optimizer's
// maps and vectors); glibc's malloc and free were a fifth of the instructions of a PUMA 560
// generation (callgrind), most of it in free's bin handling. Here a block of at most kMaxSmall
// bytes comes from a size class (multiples of 16 bytes): a per-thread free list, or else the
// thread's current run of fresh memory. That memory comes in aligned chunks of one class each,
// whose class a table keeps by address, so that delete finds a block's class from its address
// and needs no header. Larger blocks, and every block once the system refuses more memory, go
// to malloc and free.
//
// Freed small blocks stay in their class for reuse and are not returned to the system, as
// glibc's mostly are not either; a thread's free lists are left behind when it exits (the
// command has one thread). Only the symdyn executable has this: the library, the tests that
// link it and the users' programs keep their own allocator. Sanitizer builds keep theirs too
// (ASan and its leak checker replace new and delete themselves).

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define SYMDYN_SYSTEM_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SYMDYN_SYSTEM_ALLOCATOR 1
#endif

#ifndef SYMDYN_SYSTEM_ALLOCATOR

#include <sys/mman.h>

#include <cln/malloc.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <new>

namespace {

constexpr std::size_t kGranule = 16;  // __STDCPP_DEFAULT_NEW_ALIGNMENT__ on x86-64 and arm64
constexpr std::size_t kMaxSmall = 256;
constexpr std::size_t kClasses = kMaxSmall / kGranule;
constexpr unsigned kChunkBits = 18;  // 256 KiB chunks, each of one size class
constexpr std::size_t kChunk = std::size_t{1} << kChunkBits;
constexpr std::size_t kSlab = std::size_t{64} << kChunkBits;  // chunks are cut from 16 MiB maps
// Each chunk's class plus one (0: not ours), by address: a two-level table over 48-bit
// addresses, its leaves mapped as chunks appear in their range.
constexpr unsigned kAddressBits = 48;
constexpr unsigned kLeafBits = 15;
constexpr std::size_t kTop = std::size_t{1} << (kAddressBits - kChunkBits - kLeafBits);
constexpr std::size_t kLeaf = std::size_t{1} << kLeafBits;

struct FreeBlock {
  FreeBlock* next;
};

// Per thread, zero-initialized (no constructor, no destructor, no guard).
struct Cache {
  FreeBlock* free[kClasses];
  char* bump[kClasses];
  char* end[kClasses];
};
thread_local Cache cache;

std::atomic<unsigned char*> table[kTop];
std::mutex slab_mutex;  // taken once per chunk
char* slab_next = nullptr;
char* slab_end = nullptr;

void* map(std::size_t n) {
  void* p = mmap(nullptr, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  return p == MAP_FAILED ? nullptr : p;
}

// A fresh chunk for class c, recorded in the table; nullptr if the system has no memory left
// (the caller then tries malloc).
char* new_chunk(std::size_t c) {
  std::lock_guard<std::mutex> lock(slab_mutex);
  if (slab_next == slab_end) {
    char* p = static_cast<char*>(map(kSlab + kChunk));
    if (!p) return nullptr;
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t aligned = (a + kChunk - 1) & ~(kChunk - 1);
    if (aligned > a) munmap(p, aligned - a);
    if (aligned + kSlab < a + kSlab + kChunk)
      munmap(reinterpret_cast<char*>(aligned + kSlab), a + kChunk - aligned);
    if ((aligned + kSlab - 1) >> kAddressBits) {  // beyond the table's range: not used
      munmap(reinterpret_cast<char*>(aligned), kSlab);
      return nullptr;
    }
    slab_next = reinterpret_cast<char*>(aligned);
    slab_end = slab_next + kSlab;
  }
  char* chunk = slab_next;
  const std::uintptr_t i = reinterpret_cast<std::uintptr_t>(chunk) >> kChunkBits;
  unsigned char* leaf = table[i >> kLeafBits].load(std::memory_order_acquire);
  if (!leaf) {
    leaf = static_cast<unsigned char*>(map(kLeaf));
    if (!leaf) return nullptr;
    table[i >> kLeafBits].store(leaf, std::memory_order_release);
  }
  leaf[i & (kLeaf - 1)] = static_cast<unsigned char>(c + 1);
  slab_next += kChunk;
  return chunk;
}

// A block of class c (size (c + 1) * kGranule) from a fresh chunk, which becomes the thread's
// run for that class.
void* refill(std::size_t c) {
  char* start = new_chunk(c);
  if (!start) return nullptr;
  const std::size_t size = (c + 1) * kGranule;
  cache.bump[c] = start + size;
  cache.end[c] = start + kChunk - kChunk % size;
  return start;
}

inline void* allocate(std::size_t n) noexcept {
  if (n <= kMaxSmall) {
    const std::size_t c = n == 0 ? 0 : (n - 1) / kGranule;
    if (FreeBlock* b = cache.free[c]) {
      cache.free[c] = b->next;
      return b;
    }
    if (cache.bump[c] != cache.end[c]) {
      void* p = cache.bump[c];
      cache.bump[c] += (c + 1) * kGranule;
      return p;
    }
    if (void* p = refill(c)) return p;
  }
  return std::malloc(n == 0 ? 1 : n);
}

inline void release(void* p) noexcept {
  const std::uintptr_t i = reinterpret_cast<std::uintptr_t>(p) >> kChunkBits;
  if (i >> kLeafBits < kTop) {
    const unsigned char* leaf = table[i >> kLeafBits].load(std::memory_order_relaxed);
    if (leaf && leaf[i & (kLeaf - 1)]) {
      const std::size_t c = leaf[i & (kLeaf - 1)] - 1u;
      auto* b = static_cast<FreeBlock*>(p);
      b->next = cache.free[c];
      cache.free[c] = b;
      return;
    }
  }
  std::free(p);  // also nullptr
}

void* allocate_or_throw(std::size_t n) {
  for (;;) {
    if (void* p = allocate(n)) return p;
    std::new_handler h = std::get_new_handler();
    if (!h) throw std::bad_alloc();
    h();
  }
}

}  // namespace

// CLN, under GiNaC's numbers, allocates through hooks that default to malloc and free: its small
// numbers come from here too. (What it allocated before main goes back to free: release() tells.)
static void* cln_allocate(std::size_t n) { return allocate_or_throw(n); }
static void cln_release(void* p) { release(p); }
[[maybe_unused]] static const bool cln_hooked = [] {
  cln::malloc_hook = cln_allocate;
  cln::free_hook = cln_release;
  return true;
}();

// For the allocator's test: the size class (block size) of a block that came from here, or 0.
extern "C" std::size_t symdyn_small_block_size(const void* p) {
  const std::uintptr_t i = reinterpret_cast<std::uintptr_t>(p) >> kChunkBits;
  if (i >> kLeafBits >= kTop) return 0;
  const unsigned char* leaf = table[i >> kLeafBits].load(std::memory_order_relaxed);
  return leaf && leaf[i & (kLeaf - 1)] ? leaf[i & (kLeaf - 1)] * kGranule : 0;
}

void* operator new(std::size_t n) { return allocate_or_throw(n); }
void* operator new[](std::size_t n) { return allocate_or_throw(n); }
// The nothrow forms behave as the others (the new-handler included), with nullptr for bad_alloc.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate_or_throw(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }

#else

#include <cstddef>

extern "C" std::size_t symdyn_small_block_size(const void*) { return 0; }

#endif  // SYMDYN_SYSTEM_ALLOCATOR
