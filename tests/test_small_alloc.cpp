// The symdyn command's allocator (generator/small_alloc.cpp), linked into this test as into the
// command: blocks are aligned, distinct, reused, freed from any thread, and sizes above the small
// classes go to malloc.

#include <catch2/catch.hpp>
#include <cln/malloc.h>

#include <cstdint>
#include <cstring>
#include <map>
#include <new>
#include <random>
#include <thread>
#include <vector>

extern "C" std::size_t symdyn_small_block_size(const void* p);

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kOurs = false;  // sanitizer builds keep the sanitizer's allocator
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kOurs = false;
#else
constexpr bool kOurs = true;
#endif
#else
constexpr bool kOurs = true;
#endif

bool aligned16(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % 16 == 0; }

}  // namespace

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST_CASE("small blocks come from their size class, larger ones from malloc") {
  if (!kOurs) return;
  for (std::size_t n : {0, 1, 8, 15, 16, 17, 31, 32, 33, 100, 255, 256}) {
    void* p = ::operator new(n);
    INFO("n = " << n);
    CHECK(aligned16(p));
    const std::size_t expected = n == 0 ? 16 : (n + 15) / 16 * 16;
    CHECK(symdyn_small_block_size(p) == expected);
    ::operator delete(p);
  }
  for (std::size_t n : {257, 1000, 1 << 20}) {
    void* p = ::operator new(n);
    INFO("n = " << n);
    CHECK(aligned16(p));
    CHECK(symdyn_small_block_size(p) == 0);
    std::memset(p, 0xab, n);
    ::operator delete(p);
  }
  int on_stack = 0;
  CHECK(symdyn_small_block_size(&on_stack) == 0);
  CHECK(symdyn_small_block_size(nullptr) == 0);
}

TEST_CASE("CLN's numbers are allocated here too") {
  if (!kOurs) return;
  void* p = cln::malloc_hook(24);
  CHECK(symdyn_small_block_size(p) == 32);
  cln::free_hook(p);
  CHECK(cln::malloc_hook(24) == p);  // freed into its class, and reused
  cln::free_hook(p);
}

TEST_CASE("a freed small block is the next one of its class") {
  if (!kOurs) return;
  void* a = ::operator new(40);
  void* b = ::operator new(40);
  CHECK(a != b);
  ::operator delete(a);
  CHECK(::operator new(33) == a);  // 33 and 40 bytes: both the 48-byte class
  void* c = ::operator new(64);    // another class: not a's block
  CHECK(c != b);
  ::operator delete(b);
  ::operator delete(a);
  ::operator delete(c);
}

namespace {
int handler_calls = 0;
}  // namespace

TEST_CASE("nothrow new tries the new-handler, as new does, before it gives nullptr") {
  if (!kOurs) return;
  handler_calls = 0;
  std::set_new_handler([] {
    ++handler_calls;
    std::set_new_handler(nullptr);  // the next failure then ends the loop
  });
  volatile std::size_t huge = std::size_t{1} << 62;  // more than malloc can give
  CHECK(::operator new(huge, std::nothrow) == nullptr);
  CHECK(handler_calls == 1);
  std::set_new_handler([] {
    ++handler_calls;
    std::set_new_handler(nullptr);
  });
  CHECK_THROWS_AS(::operator new(huge), std::bad_alloc);
  CHECK(handler_calls == 2);
  CHECK(std::get_new_handler() == nullptr);
}
#endif

TEST_CASE("blocks of every size stay distinct and keep their contents") {
  // Many live blocks at once (more than a chunk of the small classes), each filled with its own
  // byte, checked after all were made, then freed in a shuffled order and made again.
  std::mt19937 rng(42);
  std::vector<std::pair<unsigned char*, std::size_t>> live;
  auto fill = [](unsigned char* p, std::size_t n, std::size_t k) {
    std::memset(p, static_cast<int>(k * 131 % 251), n);
  };
  auto intact = [](const unsigned char* p, std::size_t n, std::size_t k) {
    for (std::size_t i = 0; i < n; ++i)
      if (p[i] != static_cast<unsigned char>(k * 131 % 251)) return false;
    return true;
  };
  for (int round = 0; round < 2; ++round) {
    for (std::size_t k = 0; k < 60000; ++k) {
      const std::size_t n = k % 7 == 6 ? rng() % 2000 : rng() % 300;
      auto* p = static_cast<unsigned char*>(::operator new(n));
      REQUIRE(aligned16(p));
      fill(p, n, k);
      live.emplace_back(p, n);
    }
    bool all = true;
    for (std::size_t k = 0; k < live.size(); ++k) all = all && intact(live[k].first, live[k].second, k);
    CHECK(all);
    std::shuffle(live.begin(), live.end(), rng);
    for (auto& [p, n] : live) ::operator delete(p);
    live.clear();
  }
}

TEST_CASE("new[], nothrow and sized delete; a block freed by another thread") {
  int* a = new int[10];
  for (int i = 0; i < 10; ++i) a[i] = i;
  CHECK(a[9] == 9);
  delete[] a;
  void* p = ::operator new(24, std::nothrow);
  REQUIRE(p != nullptr);
  ::operator delete(p, std::nothrow);
  std::vector<void*> from_thread;
  std::thread t([&] {
    for (int i = 0; i < 1000; ++i) from_thread.push_back(::operator new(64));
  });
  t.join();
  std::map<int, int> m;  // the main thread's blocks mixed with the other thread's
  for (int i = 0; i < 1000; ++i) m[i] = i;
  for (void* q : from_thread) ::operator delete(q, 64);
  std::vector<void*> again;
  for (int i = 0; i < 1000; ++i) again.push_back(::operator new(64));
  for (int i = 0; i < 1000; ++i) CHECK(m[i] == i);
  for (void* q : again) ::operator delete(q);
}
