#pragma once
// The GPU's execution space for the kernel stepper (engine/kernel_step.hpp): device memory,
// for_each as one kernel launch over the functor (one thread per index), Thrust on the device for
// the collective operations. A kernel's fault surfaces at a later synchronising call: the error
// then names every stage launched since the last call that succeeded, not the one that noticed.
#include <cuda_runtime.h>
#include <thrust/copy.h>
#include <thrust/execution_policy.h>
#include <thrust/functional.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/reduce.h>
#include <thrust/scan.h>
#include <thrust/sort.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace dustagg {

namespace device_detail {

template <class F>
__global__ void for_each_kernel(int n, F f) {
  const int64_t i = static_cast<int64_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < n) f(static_cast<int>(i));
}
template <class F>
__global__ void serial_kernel(F f) {
  if (blockIdx.x == 0 && threadIdx.x == 0) f();
}
template <class T>
__global__ void fill_kernel(T* p, std::size_t n, T value) {
  const std::size_t i = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (i < n) p[i] = value;
}
struct IsSet {
  __device__ bool operator()(uint8_t b) const { return b != 0; }
};
constexpr int kBlock = 256;
inline unsigned blocks(std::size_t n) { return static_cast<unsigned>((n + kBlock - 1) / kBlock); }

// The stages launched since the last call that succeeded, for the error of the next one.
struct Pending {
  std::string stages;
  void add(const char* what) {
    if (stages.find(what) != std::string::npos) return;
    if (!stages.empty()) stages += ", ";
    stages += what;
  }
};

}  // namespace device_detail

class DeviceSpace {
 public:
  // Throws with what and the CUDA error when e is not success; names the stages in flight.
  void check(cudaError_t e, const char* what) const {
    if (e == cudaSuccess) return;
    std::string msg = std::string("CUDA backend: ") + what + ": " + cudaGetErrorString(e);
    if (!pending_.stages.empty()) msg += " (a fault of one of the stages launched since the last check: " + pending_.stages + ")";
    throw std::runtime_error(msg);
  }
  // After a synchronising call: the stages before it are done.
  void done() const { pending_.stages.clear(); }

  template <class T>
  class Buffer {
   public:
    Buffer() = default;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer() { if (p_) cudaFree(p_); }
    T* get() const { return p_; }
    std::size_t capacity() const { return cap_; }
    void reserve(std::size_t n, bool keep) {
      if (n <= cap_) return;
      const std::size_t cap = std::max<std::size_t>(n, cap_ + cap_ / 2);
      T* q = nullptr;
      ok(cudaMalloc(&q, cap * sizeof(T)), "allocation");
      if (p_ && keep && cap_ > 0) ok(cudaMemcpy(q, p_, cap_ * sizeof(T), cudaMemcpyDeviceToDevice), "copy on growth");
      if (p_) cudaFree(p_);
      p_ = q;
      cap_ = cap;
    }
    template <class V>
    void upload(const V& v) {
      reserve(v.size(), false);
      if (!v.empty()) ok(cudaMemcpy(p_, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
    }
    template <class V>
    void download(V& v, std::size_t n) const {
      v.resize(n);
      if (n) ok(cudaMemcpy(v.data(), p_, n * sizeof(T), cudaMemcpyDeviceToHost), "download");
    }
    void swap(Buffer& o) { std::swap(p_, o.p_); std::swap(cap_, o.cap_); }

   private:
    static void ok(cudaError_t e, const char* what) {
      if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA backend: ") + what + ": " + cudaGetErrorString(e));
    }
    T* p_ = nullptr;
    std::size_t cap_ = 0;
  };

  template <class F>
  void for_each(const char* what, int n, const F& f) const {
    if (n <= 0) return;
    device_detail::for_each_kernel<<<device_detail::blocks(static_cast<std::size_t>(n)), device_detail::kBlock>>>(n, f);
    launched(what);
  }
  template <class F>
  void serial(const char* what, const F& f) const {
    device_detail::serial_kernel<<<1, 1>>>(f);
    launched(what);
  }
  template <class T>
  void fill(T* p, std::size_t n, const T& value) const {
    if (n == 0) return;
    device_detail::fill_kernel<<<device_detail::blocks(n), device_detail::kBlock>>>(p, n, value);
    launched("fill");
  }
  template <class T>
  T read(const T* p) const {
    T v;
    check(cudaMemcpy(&v, p, sizeof(T), cudaMemcpyDeviceToHost), "read");
    done();
    return v;
  }
  template <class T>
  void write(T* p, const T& value) const {
    check(cudaMemcpy(p, &value, sizeof(T), cudaMemcpyHostToDevice), "write");
  }
  int max(const int* p, int n) const {
    const int m = thrust::reduce(thrust::device, p, p + n, 0, thrust::maximum<int>());
    done();
    return m;
  }
  int flagged_indices(const uint8_t* flags, int n, uint32_t* out) const {
    uint32_t* end = thrust::copy_if(thrust::device, thrust::counting_iterator<uint32_t>(0),
                                    thrust::counting_iterator<uint32_t>(static_cast<uint32_t>(n)), flags, out,
                                    device_detail::IsSet());
    launched("broken list");
    return static_cast<int>(end - out);
  }
  void sort_by_key(uint32_t* keys, int n, uint32_t* values) const {
    thrust::sort_by_key(thrust::device, keys, keys + n, values);
    launched("cell sort");
  }
  void stable_sort_by_key(uint64_t* keys, int n, uint32_t* values) const {
    thrust::stable_sort_by_key(thrust::device, keys, keys + n, values);
    launched("contact order sort");
  }
  void sort(uint64_t* p, std::size_t n) const {
    thrust::sort(thrust::device, p, p + n);
    launched("new pair sort");
  }
  void exclusive_scan(const uint64_t* in, int n, uint64_t* out) const {
    thrust::exclusive_scan(thrust::device, in, in + n, out, uint64_t{0});
    launched("pair offsets");
  }
  void synchronize(const char* what) const {
    check(cudaDeviceSynchronize(), what);
    done();
  }

 private:
  void launched(const char* what) const {
    pending_.add(what);
    check(cudaGetLastError(), what);
  }
  mutable device_detail::Pending pending_;
};

}  // namespace dustagg
