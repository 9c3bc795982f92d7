#pragma once
// The host's execution space for the kernel stepper (engine/kernel_step.hpp): buffers in host
// memory, for_each as an OpenMP loop over the same functors the GPU launches, and the standard
// algorithms for the collective operations. Every operation whose result could depend on the
// order of equal keys is either given unique keys by the step (found pairs, contact order keys)
// or followed by a step that makes the order irrelevant (cell members, adjacency rows), so the
// host gives the device's bits with std::sort where the device uses Thrust's radix sorts.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace dustagg {

struct HostSpace {
  template <class T>
  class Buffer {
   public:
    T* get() const { return const_cast<T*>(data_.data()); }
    std::size_t capacity() const { return data_.size(); }
    // At least n elements; keep: with the first capacity() of them kept (always, on the host).
    void reserve(std::size_t n, bool /*keep*/) {
      if (n > data_.size()) data_.resize(std::max(n, data_.size() + data_.size() / 2));
    }
    template <class V>
    void upload(const V& v) {
      reserve(v.size(), false);
      std::copy(v.begin(), v.end(), data_.begin());
    }
    template <class V>
    void download(V& v, std::size_t n) const {
      v.resize(n);
      std::copy(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(n), v.begin());
    }
    void swap(Buffer& o) { data_.swap(o.data_); }

   private:
    std::vector<T> data_;
  };

  // Loops this short run on the calling thread (a team costs more than they do); tests set 0 to
  // run every loop on the team.
  int parallel_min = 256;

  template <class F>
  void for_each(const char* /*what*/, int n, const F& f) const {
#pragma omp parallel for schedule(static) if (n > parallel_min)
    for (int i = 0; i < n; ++i) f(i);
  }
  template <class F>
  void serial(const char* /*what*/, const F& f) const {
    f();
  }
  template <class T>
  void fill(T* p, std::size_t n, const T& value) const {
    std::fill(p, p + n, value);
  }
  template <class T>
  T read(const T* p) const {
    return *p;
  }
  template <class T>
  void write(T* p, const T& value) const {
    *p = value;
  }
  int max(const int* p, int n) const { return n > 0 ? *std::max_element(p, p + n) : 0; }
  // The indices k < n with flags[k] set, ascending, into out: how many.
  int flagged_indices(const uint8_t* flags, int n, uint32_t* out) const {
    int m = 0;
    for (int k = 0; k < n; ++k)
      if (flags[k]) out[m++] = static_cast<uint32_t>(k);
    return m;
  }
  // keys ascending, values permuted with them (the order among equal keys is not specified).
  void sort_by_key(uint32_t* keys, int n, uint32_t* values) const {
    std::vector<std::pair<uint32_t, uint32_t>> kv(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) kv[k] = {keys[k], values[k]};
    std::sort(kv.begin(), kv.end());
    for (int k = 0; k < n; ++k) std::tie(keys[k], values[k]) = kv[k];
  }
  void stable_sort_by_key(uint64_t* keys, int n, uint32_t* values) const {
    std::vector<std::pair<uint64_t, uint32_t>> kv(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) kv[k] = {keys[k], values[k]};
    std::stable_sort(kv.begin(), kv.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (int k = 0; k < n; ++k) std::tie(keys[k], values[k]) = kv[k];
  }
  void sort(uint64_t* p, std::size_t n) const { std::sort(p, p + n); }
  void exclusive_scan(const uint64_t* in, int n, uint64_t* out) const { std::exclusive_scan(in, in + n, out, uint64_t{0}); }
  void synchronize(const char* /*what*/) const {}
};

}  // namespace dustagg
