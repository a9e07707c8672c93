#pragma once
// A monomial of the optimizer's normal form: sorted atom ids, repeated for powers. It behaves as
// the std::vector<int> it replaces (the same order, ==, <, iteration), but keeps up to kInline
// ids in place: nearly every monomial is that short, and a Poly (a map of monomials) then
// allocates one node per term instead of two. Internal to the generator library.

#include <algorithm>
#include <cstdint>
#include <initializer_list>

namespace symdyn::opt {

class Mono {
 public:
  using value_type = int;
  using size_type = size_t;
  using iterator = int*;
  using const_iterator = const int*;
  using reference = int&;
  using const_reference = const int&;

  Mono() noexcept {}
  Mono(std::initializer_list<int> ids) { append(ids.begin(), ids.end()); }
  template <class It>
  Mono(It first, It last) {
    for (; first != last; ++first) push_back(*first);
  }
  Mono(const Mono& o) { append(o.begin(), o.end()); }
  Mono(Mono&& o) noexcept { take(o); }
  Mono& operator=(const Mono& o) {
    if (this != &o) {
      size_ = 0;
      append(o.begin(), o.end());
    }
    return *this;
  }
  Mono& operator=(Mono&& o) noexcept {
    if (this != &o) {
      release();
      take(o);
    }
    return *this;
  }
  ~Mono() { release(); }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  int* data() { return on_heap() ? heap_ : local_; }
  const int* data() const { return on_heap() ? heap_ : local_; }
  int* begin() { return data(); }
  int* end() { return data() + size_; }
  const int* begin() const { return data(); }
  const int* end() const { return data() + size_; }
  int& operator[](size_t i) { return data()[i]; }
  const int& operator[](size_t i) const { return data()[i]; }
  int front() const { return data()[0]; }
  int back() const { return data()[size_ - 1]; }

  void reserve(size_t n) {
    if (n > capacity_) grow(n);
  }
  void clear() { size_ = 0; }
  void push_back(int id) {
    if (size_ == capacity_) grow(2 * capacity_);
    data()[size_++] = id;
  }
  int* insert(const int* pos, int id) {
    const size_t i = static_cast<size_t>(pos - begin());
    push_back(id);
    int* d = data();
    std::rotate(d + i, d + size_ - 1, d + size_);
    return d + i;
  }
  int* erase(const int* pos) { return erase(pos, pos + 1); }
  int* erase(const int* first, const int* last) {
    int* d = data();
    const size_t i = static_cast<size_t>(first - d), j = static_cast<size_t>(last - d);
    std::copy(d + j, d + size_, d + i);
    size_ -= static_cast<uint32_t>(j - i);
    return d + i;
  }

  friend bool operator==(const Mono& a, const Mono& b) {
    return a.size_ == b.size_ && std::equal(a.begin(), a.end(), b.begin());
  }
  friend bool operator!=(const Mono& a, const Mono& b) { return !(a == b); }
  friend bool operator<(const Mono& a, const Mono& b) {
    return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
  }
  friend bool operator>(const Mono& a, const Mono& b) { return b < a; }
  friend bool operator<=(const Mono& a, const Mono& b) { return !(b < a); }
  friend bool operator>=(const Mono& a, const Mono& b) { return !(a < b); }

 private:
  static constexpr uint32_t kInline = 6;
  bool on_heap() const { return capacity_ > kInline; }
  template <class It>
  void append(It first, It last) {
    reserve(size_ + static_cast<size_t>(last - first));
    std::copy(first, last, data() + size_);
    size_ += static_cast<uint32_t>(last - first);
  }
  void grow(size_t n) {
    int* fresh = new int[n];
    std::copy(begin(), end(), fresh);
    release();
    heap_ = fresh;
    capacity_ = static_cast<uint32_t>(n);
  }
  void release() {
    if (on_heap()) delete[] heap_;
    capacity_ = kInline;
  }
  void take(Mono& o) {
    size_ = o.size_;
    capacity_ = o.capacity_;
    if (o.on_heap()) heap_ = o.heap_;
    else std::copy(o.local_, o.local_ + o.size_, local_);
    o.size_ = 0;
    o.capacity_ = kInline;
  }

  uint32_t size_ = 0;
  uint32_t capacity_ = kInline;
  union {
    int local_[kInline];
    int* heap_;
  };
};

}  // namespace symdyn::opt
