// The CUDA backend's step. Each kernel is one stage of ReferenceStepper::step()
// (engine/reference_stepper.cpp), with the same operations in the same order:
//   predict            1. v^{n+1/2}, x^{n+1}, periodic wrap (one thread per particle)
//   evaluate_contacts  2. pointer rotation, breaking, ContactLaw::full (one thread per contact)
//   (search)           4. touching pairs not bonded at t_n from a hashed cell list, sorted into
//                         canonical (i, j) order; evaluate_new puts them through the law
//   sum_loads          3. each particle's loads in ascending contact order over its adjacency row
//                         (a segmented reduction: no floating-point atomics)
//   apply_events       4-5. books, new contacts appended, broken ones removed from the highest
//                         index down (one thread: a handful of events per step, in their order)
//   (sort)             the table back in canonical order every System::kContactSortInterval steps
//   correct            6. v^{n+1}, w^{n+1}
// Integer atomics only fill adjacency rows, which are then sorted: the result does not depend on
// the order the atomics happened in.
#include "dustagg/cuda/cuda_stepper.hpp"

#include <cuda_runtime.h>
#include <thrust/copy.h>
#include <thrust/execution_policy.h>
#include <thrust/functional.h>
#include <thrust/iterator/counting_iterator.h>
#include <thrust/reduce.h>
#include <thrust/scan.h>
#include <thrust/sequence.h>
#include <thrust/sort.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "dustagg/cuda/sort_schedule.hpp"
#include "dustagg/engine/box.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

namespace {

void check(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string("CUDA backend: ") + what + ": " + cudaGetErrorString(e));
}

// Device memory of T, grown on demand (keep: with its contents).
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
    check(cudaMalloc(&q, cap * sizeof(T)), "allocation");
    if (p_ && keep && cap_ > 0) check(cudaMemcpy(q, p_, cap_ * sizeof(T), cudaMemcpyDeviceToDevice), "copy on growth");
    if (p_) cudaFree(p_);
    p_ = q;
    cap_ = cap;
  }
  template <class Alloc>
  void upload(const std::vector<T, Alloc>& v) {
    reserve(v.size(), false);
    if (!v.empty()) check(cudaMemcpy(p_, v.data(), v.size() * sizeof(T), cudaMemcpyHostToDevice), "upload");
  }
  template <class Alloc>
  void download(std::vector<T, Alloc>& v, std::size_t n) const {
    v.resize(n);
    if (n) check(cudaMemcpy(v.data(), p_, n * sizeof(T), cudaMemcpyDeviceToHost), "download");
  }
  void swap(Buffer& o) { std::swap(p_, o.p_); std::swap(cap_, o.cap_); }

 private:
  T* p_ = nullptr;
  std::size_t cap_ = 0;
};

using Pair = std::array<int32_t, 2>;

struct Scalars {
  ChannelEnergy broken;
  double created;
  int overflow;
};

struct IsSet {
  __device__ bool operator()(uint8_t b) const { return b != 0; }
};

constexpr int kBlock = 256;
inline unsigned blocks(std::size_t n) { return static_cast<unsigned>((n + kBlock - 1) / kBlock); }
constexpr uint32_t kEmpty = 0xFFFFFFFFu;

__global__ void predict(int n, Vec3* x, Vec3* v, const Vec3* f, double dt, double hdt, Box box) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  Vec3 xi = x[i], vi = v[i];
  const Vec3 fi = f[i];
  for (int k = 0; k < 3; ++k) {
    vi[k] = vi[k] + hdt * fi[k];
    xi[k] = xi[k] + dt * vi[k];
    if (box.periodic) {
      const double s = std::floor(xi[k] / box.L);
      if (s != 0.0) {
        xi[k] = xi[k] - s * box.L;
        vi[k] = vi[k] - s * box.Ldot;
      }
    }
  }
  x[i] = xi;
  v[i] = vi;
}

struct StepConstants {
  ContactParams p;
  Box box;
  double dt, spin_m, rot_m, break_d, touch2;
};

__global__ void evaluate_contacts(int live, const Pair* pair, ContactState* state, ImageShift* shift,
                                  ChannelEnergy* dissipated, ContactLoad* loads, uint8_t* broken, const Vec3* x,
                                  const Vec3* v, const Vec3* w, const Vec3* m, StepConstants sc) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= live) return;
  const ContactParams& p = sc.p;
  const int i = pair[c][0], j = pair[c][1];
  ContactState st = state[c];
  const Vec3 wi = w[i], wj = w[j], mi = m[i], mj = m[j];
  st.n1 = renormalized(rotation_matrix_step(sc.dt * wi + sc.rot_m * mi) * st.n1);
  st.n2 = renormalized(rotation_matrix_step(sc.dt * wj + sc.rot_m * mj) * st.n2);
  ImageShift s = shift[c];
  const Vec3 r12 = sc.box.minimum_image(x[i], x[j], s);
  shift[c] = s;
  const ContactGeometry g = contact_geometry(r12, p.r1);
  ChannelEnergy dis = dissipated[c];
  if (g.d > sc.break_d) {
    dis += contact_energy(p, st, g);  // stored energy at breaking (docs/physics.md A10)
    broken[c] = 1;
  } else {
    ContactKinematics k;
    k.r12 = r12;
    k.dw_old = wi - wj;
    k.dw_pred = (wi + sc.spin_m * mi) - (wj + sc.spin_m * mj);
    k.v_rel_half = sc.box.relative_velocity(v[i], v[j], s);
    const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
    loads[c] = ContactLaw::full<true>(p, g, 1.0 / g.d, fn, k, sc.dt, st, dis);
    broken[c] = 0;
  }
  state[c] = st;
  dissipated[c] = dis;
}

// Adjacency rows: row p holds (contact << 1) | side for each contact of particle p, ascending.
__global__ void fill_rows(int ncontacts, const Pair* pair, int* count, uint32_t* adj, int width, int* overflow) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= ncontacts) return;
  for (int side = 0; side < 2; ++side) {
    const int q = pair[c][side];
    const int slot = atomicAdd(&count[q], 1);
    if (slot < width)
      adj[static_cast<std::size_t>(q) * width + slot] = (static_cast<uint32_t>(c) << 1) | static_cast<uint32_t>(side);
    else
      *overflow = 1;
  }
}
__global__ void sort_rows(int n, const int* count, uint32_t* adj, int width) {
  const int q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q >= n) return;
  uint32_t* row = adj + static_cast<std::size_t>(q) * width;
  const int m = count[q] < width ? count[q] : width;
  for (int a = 1; a < m; ++a) {
    const uint32_t e = row[a];
    int b = a - 1;
    while (b >= 0 && row[b] > e) { row[b + 1] = row[b]; --b; }
    row[b + 1] = e;
  }
}

__device__ inline bool bonded(int i, int j, const int* count, const uint32_t* adj, int width, const Pair* pair) {
  const uint32_t* row = adj + static_cast<std::size_t>(i) * width;
  for (int q = 0; q < count[i]; ++q) {
    const uint32_t e = row[q];
    if (pair[e >> 1][1 - (e & 1u)] == j) return true;
  }
  return false;
}

// The cell search: cells of side >= the touching reach, hashed into a table (cells that share a
// slot only cost extra distance tests; a slot met twice among the 27 neighbours is visited once).
struct Cells {
  double side;
  int64_t per_side;  // periodic: cells a side (the coordinates wrap); 0: open box
  uint32_t mask;
};
__device__ inline void cell_of(const Vec3& x, const Cells& cl, int64_t c[3]) {
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<int64_t>(std::floor(x[k] / cl.side));
    if (cl.per_side > 0) c[k] = ((c[k] % cl.per_side) + cl.per_side) % cl.per_side;
  }
}
__device__ inline uint32_t cell_hash(int64_t a, int64_t b, int64_t c, uint32_t mask) {
  uint64_t h = static_cast<uint64_t>(a) * 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(b) * 0xC2B2AE3D27D4EB4Full ^
               static_cast<uint64_t>(c) * 0x165667B19E3779F9ull;
  h ^= h >> 29;
  return static_cast<uint32_t>(h) & mask;
}
__global__ void hash_particles(int n, const Vec3* x, Cells cl, uint32_t* key, uint32_t* member) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  int64_t c[3];
  cell_of(x[i], cl, c);
  key[i] = cell_hash(c[0], c[1], c[2], cl.mask);
  member[i] = static_cast<uint32_t>(i);
}
__global__ void mark_cells(int n, const uint32_t* key, uint32_t* start, uint32_t* end) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= n) return;
  if (k == 0 || key[k] != key[k - 1]) start[key[k]] = static_cast<uint32_t>(k);
  if (k == n - 1 || key[k] != key[k + 1]) end[key[k]] = static_cast<uint32_t>(k + 1);
}

struct Adjacency {
  const int* count;
  const uint32_t* adj;
  int width;
  const Pair* pair;
};

// kWrite false: counts each particle's new pairs (i, j > i); true: writes them from offset[i].
template <bool kWrite>
__device__ inline void consider(int i, int j, const Vec3* x, const StepConstants& sc, const Adjacency& a, int& found,
                                uint64_t* out) {
  ImageShift s;
  const Vec3 r = sc.box.minimum_image(x[i], x[j], s);
  if (norm2(r) <= sc.touch2 && !bonded(i, j, a.count, a.adj, a.width, a.pair)) {
    if constexpr (kWrite) out[found] = (static_cast<uint64_t>(i) << 32) | static_cast<uint32_t>(j);
    ++found;
  }
}
template <bool kWrite>
__global__ void find_pairs_cells(int n, const Vec3* x, Cells cl, const uint32_t* start, const uint32_t* end,
                                 const uint32_t* member, StepConstants sc, Adjacency a, uint32_t* counts,
                                 const uint32_t* offsets, uint64_t* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  int64_t c[3];
  cell_of(x[i], cl, c);
  uint32_t seen[27];
  int nseen = 0, found = 0;
  uint64_t* dst = kWrite ? out + offsets[i] : nullptr;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        int64_t nb[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
        if (cl.per_side > 0)
          for (int64_t& ck : nb) ck = ((ck % cl.per_side) + cl.per_side) % cl.per_side;
        const uint32_t h = cell_hash(nb[0], nb[1], nb[2], cl.mask);
        bool again = false;
        for (int q = 0; q < nseen; ++q) again |= seen[q] == h;
        if (again) continue;
        seen[nseen++] = h;
        if (start[h] == kEmpty) continue;
        for (uint32_t q = start[h]; q < end[h]; ++q) {
          const int j = static_cast<int>(member[q]);
          if (j > i) consider<kWrite>(i, j, x, sc, a, found, dst);
        }
      }
  if constexpr (!kWrite) counts[i] = static_cast<uint32_t>(found);
}
// A periodic cell too small for three cells a side: all pairs, as the reference does.
template <bool kWrite>
__global__ void find_pairs_all(int n, const Vec3* x, StepConstants sc, Adjacency a, uint32_t* counts,
                               const uint32_t* offsets, uint64_t* out) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  int found = 0;
  uint64_t* dst = kWrite ? out + offsets[i] : nullptr;
  for (int j = i + 1; j < n; ++j) consider<kWrite>(i, j, x, sc, a, found, dst);
  if constexpr (!kWrite) counts[i] = static_cast<uint32_t>(found);
}

struct NewContact {
  Pair pair;
  ContactState state;
  ImageShift shift;
  ChannelEnergy dissipated;
  ContactLoad load;
  double u0;
};
__global__ void evaluate_new(int nn, const uint64_t* keys, const Vec3* x, const Vec3* v, const Vec3* w, const Vec3* m,
                             StepConstants sc, NewContact* out) {
  const int k = blockIdx.x * blockDim.x + threadIdx.x;
  if (k >= nn) return;
  const ContactParams& p = sc.p;
  const int i = static_cast<int>(keys[k] >> 32), j = static_cast<int>(keys[k] & 0xFFFFFFFFu);
  NewContact nc;
  nc.pair = {i, j};
  const Vec3 r12 = sc.box.minimum_image(x[i], x[j], nc.shift);
  const ContactGeometry g = contact_geometry(r12, p.r1);
  nc.state = new_contact_state(g.nc);
  nc.dissipated = ChannelEnergy{};
  ContactKinematics kin;
  kin.r12 = r12;
  kin.dw_old = w[i] - w[j];
  kin.dw_pred = (w[i] + sc.spin_m * m[i]) - (w[j] + sc.spin_m * m[j]);
  kin.v_rel_half = sc.box.relative_velocity(v[i], v[j], nc.shift);
  const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
  nc.load = ContactLaw::full<true>(p, g, 1.0 / g.d, fn, kin, sc.dt, nc.state, nc.dissipated);
  nc.u0 = jkr::energy(2 * p.r1 - norm(r12));  // what a contact made at delta > 0 skipped (A31)
  out[k] = nc;
}

__global__ void sum_loads(int n, const int* count, const uint32_t* adj, int width, const ContactLoad* loads,
                          const uint8_t* broken, Vec3* f_new, Vec3* m_new) {
  const int q = blockIdx.x * blockDim.x + threadIdx.x;
  if (q >= n) return;
  const uint32_t* row = adj + static_cast<std::size_t>(q) * width;
  Vec3 f{}, t{};
  for (int a = 0; a < count[q]; ++a) {
    const uint32_t e = row[a], c = e >> 1;
    if (broken[c]) continue;
    const ContactLoad& l = loads[c];
    if ((e & 1u) == 0) {
      f += l.force1;
      t += l.torque1;
    } else {
      f -= l.force1;
      t += l.torque2;
    }
  }
  f_new[q] = f;
  m_new[q] = t;
}

// Steps 4 (the books and loads of new contacts, appended in canonical order) and 5 (the books of
// broken contacts in ascending order, then their removal from the highest index down, each hole
// filled by the table's last entry), serially and in the reference's order.
__global__ void apply_events(int live, int nn, const NewContact* fresh, int nb, const uint32_t* broken_list,
                             Pair* pair, ContactState* state, ImageShift* shift, ChannelEnergy* dissipated,
                             ChannelEnergy* books, Vec3* f_new, Vec3* m_new, Scalars* sc, bool creation_books_potential) {
  if (blockIdx.x != 0 || threadIdx.x != 0) return;
  int size = live;
  for (int k = 0; k < nn; ++k) {
    const NewContact& nc = fresh[k];
    const int i = nc.pair[0], j = nc.pair[1];
    sc->created -= nc.u0;
    if (creation_books_potential) {
      sc->broken.normal -= nc.u0;
      books[i].normal -= 0.5 * nc.u0;
      books[j].normal -= 0.5 * nc.u0;
    }
    pair[size] = nc.pair;
    state[size] = nc.state;
    shift[size] = nc.shift;
    dissipated[size] = nc.dissipated;
    ++size;
    f_new[i] += nc.load.force1;
    m_new[i] += nc.load.torque1;
    f_new[j] -= nc.load.force1;
    m_new[j] += nc.load.torque2;
  }
  for (int b = 0; b < nb; ++b) {
    const uint32_t c = broken_list[b];
    sc->broken += dissipated[c];
    const ChannelEnergy half = dissipated[c].scaled(0.5);
    books[pair[c][0]] += half;
    books[pair[c][1]] += half;
  }
  for (int b = nb - 1; b >= 0; --b) {
    const uint32_t c = broken_list[b];
    const int last = size - 1;
    pair[c] = pair[last];
    state[c] = state[last];
    shift[c] = shift[last];
    dissipated[c] = dissipated[last];
    --size;
  }
}

__global__ void order_keys(int nc, const Pair* pair, uint64_t* key, uint32_t* index) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= nc) return;
  const int a = pair[c][0] < pair[c][1] ? pair[c][0] : pair[c][1];
  const int b = pair[c][0] < pair[c][1] ? pair[c][1] : pair[c][0];
  key[c] = (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
  index[c] = static_cast<uint32_t>(c);
}
template <class T>
__global__ void gather(int nc, const uint32_t* from, const T* in, T* out) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c < nc) out[c] = in[from[c]];
}

__global__ void correct(int n, Vec3* v, Vec3* w, const Vec3* f_new, const Vec3* m_old, const Vec3* m_new, double hdt,
                        double spin_c) {
  const int i = blockIdx.x * blockDim.x + threadIdx.x;
  if (i >= n) return;
  Vec3 vi = v[i], wi = w[i];
  const Vec3 fi = f_new[i], mo = m_old[i], mn = m_new[i];
  for (int k = 0; k < 3; ++k) {
    vi[k] = vi[k] + hdt * fi[k];
    wi[k] = wi[k] + spin_c * (mo[k] + mn[k]);
  }
  v[i] = vi;
  w[i] = wi;
}

void launched(const char* what) { check(cudaGetLastError(), what); }

}  // namespace

struct CudaStepper::Device {
  int n = 0;
  int ncontacts = 0;
  Buffer<Vec3> x, v, w, f, m, f_new, m_new;
  Buffer<ChannelEnergy> books;
  Buffer<Pair> pair, pair_tmp;
  Buffer<ContactState> state, state_tmp;
  Buffer<ImageShift> shift, shift_tmp;
  Buffer<ChannelEnergy> dissipated, dissipated_tmp;
  Buffer<ContactLoad> loads;
  Buffer<uint8_t> broken;
  Buffer<uint32_t> broken_list;
  Buffer<Scalars> scalars;
  // Adjacency of the table at the start of the step (stale after events and sorts).
  int width = kInitialAdjacencyWidth;
  int64_t regrowths = 0;
  bool adjacency_stale = true;
  Buffer<int> count;
  Buffer<uint32_t> adj;
  // Search.
  Buffer<uint32_t> cell_key, member, cell_start, cell_end, pair_count, pair_offset;
  Buffer<uint64_t> found;
  Buffer<NewContact> fresh;
  // Sort.
  Buffer<uint64_t> order_key;
  Buffer<uint32_t> order_index;

  void rebuild_adjacency() {
    for (;;) {
      count.reserve(static_cast<std::size_t>(n), false);
      adj.reserve(static_cast<std::size_t>(n) * width, false);
      check(cudaMemset(count.get(), 0, sizeof(int) * static_cast<std::size_t>(n)), "adjacency");
      Scalars* s = scalars.get();
      check(cudaMemset(&s->overflow, 0, sizeof(int)), "adjacency");
      if (ncontacts > 0) {
        fill_rows<<<blocks(ncontacts), kBlock>>>(ncontacts, pair.get(), count.get(), adj.get(), width, &s->overflow);
        launched("fill_rows");
      }
      int overflow = 0;
      check(cudaMemcpy(&overflow, &s->overflow, sizeof(int), cudaMemcpyDeviceToHost), "adjacency");
      if (!overflow) break;
      // A row filled: grow every row to fit the fullest, and fill them again.
      const int fullest = thrust::reduce(thrust::device, count.get(), count.get() + n, 0, thrust::maximum<int>());
      width = std::max(2 * width, fullest);
      ++regrowths;
    }
    if (n > 0) {
      sort_rows<<<blocks(n), kBlock>>>(n, count.get(), adj.get(), width);
      launched("sort_rows");
    }
    adjacency_stale = false;
  }
};

CudaStepper::HostState CudaStepper::copy_state(const Stepper& s) {
  HostState h;
  h.particles = s.particles();
  h.contacts = s.contacts();
  h.particle_books = s.particle_books();
  h.particle_books.resize(h.particles.size());
  h.broken = s.broken_books();
  h.params = s.params();
  h.box = s.box();
  h.dt = s.dt();
  h.time = s.time();
  h.created = s.created_energy();
  h.step = s.step_count();
  return h;
}

std::string cuda_device_problem() {
  int devices = 0;
  const cudaError_t e = cudaGetDeviceCount(&devices);
  if (e == cudaSuccess && devices > 0) return {};
  return std::string("no CUDA device can be used (") + (e != cudaSuccess ? cudaGetErrorString(e) : "none found") + ")";
}

CudaStepper::CudaStepper(const Stepper& source, int adjacency_width)
    : host_(copy_state(source)), dev_(std::make_unique<Device>()) {
  if (const std::string problem = cuda_device_problem(); !problem.empty()) throw std::runtime_error(problem);
  int current = 0;
  check(cudaGetDevice(&current), "device");
  cudaDeviceProp prop{};
  check(cudaGetDeviceProperties(&prop, current), "device properties");
  device_name_ = prop.name;
  if (adjacency_width < 1) throw std::invalid_argument("CudaStepper: adjacency width must be positive");
  const jkr::ScalarConstants constants = jkr::scalar_constants_from_host();
  check(cudaMemcpyToSymbol(jkr::g_device_scalars, &constants, sizeof constants), "JKR constants");
  check(cudaMemcpyToSymbol(jkr::g_device_inverse, &jkr::detail::kInverse, sizeof jkr::detail::kInverse), "JKR table");

  Device& d = *dev_;
  d.n = static_cast<int>(host_.particles.size());
  d.ncontacts = static_cast<int>(host_.contacts.size());
  d.width = adjacency_width;
  d.x.upload(host_.particles.x);
  d.v.upload(host_.particles.v);
  d.w.upload(host_.particles.omega);
  d.f.upload(host_.particles.force);
  d.m.upload(host_.particles.torque);
  d.f_new.reserve(host_.particles.size(), false);
  d.m_new.reserve(host_.particles.size(), false);
  d.books.upload(host_.particle_books);
  d.pair.upload(host_.contacts.pair);
  d.state.upload(host_.contacts.state);
  d.shift.upload(host_.contacts.shift);
  d.dissipated.upload(host_.contacts.dissipated);
  d.scalars.reserve(1, false);
  const Scalars s{host_.broken, host_.created, 0};
  check(cudaMemcpy(d.scalars.get(), &s, sizeof s, cudaMemcpyHostToDevice), "upload");
}

CudaStepper::~CudaStepper() = default;

int CudaStepper::adjacency_width() const { return dev_->width; }
int64_t CudaStepper::adjacency_regrowths() const { return dev_->regrowths; }

void CudaStepper::run(int64_t nsteps) {
  for (int64_t k = 0; k < nsteps; ++k) step_on_device();
  check(cudaDeviceSynchronize(), "run");
  download();
}

void CudaStepper::run_with_box(int64_t nsteps, const BoxSchedule& box_at) {
  for (int64_t k = 1; k <= nsteps; ++k) {
    const auto [L, Ldot] = box_at(k);
    set_box(L, Ldot);
    step_on_device();
  }
  check(cudaDeviceSynchronize(), "run_with_box");
  download();
}

void CudaStepper::download() {
  const Device& d = *dev_;
  const auto n = static_cast<std::size_t>(d.n), nc = static_cast<std::size_t>(d.ncontacts);
  d.x.download(host_.particles.x, n);
  d.v.download(host_.particles.v, n);
  d.w.download(host_.particles.omega, n);
  d.f.download(host_.particles.force, n);
  d.m.download(host_.particles.torque, n);
  d.books.download(host_.particle_books, n);
  d.pair.download(host_.contacts.pair, nc);
  d.state.download(host_.contacts.state, nc);
  d.shift.download(host_.contacts.shift, nc);
  d.dissipated.download(host_.contacts.dissipated, nc);
  Scalars s{};
  check(cudaMemcpy(&s, d.scalars.get(), sizeof s, cudaMemcpyDeviceToHost), "download");
  host_.broken = s.broken;
  host_.created = s.created;
}

void CudaStepper::step_on_device() {
  Device& d = *dev_;
  const ContactParams& p = host_.params;
  const int n = d.n;
  // The step's constants, computed on the host by the reference's expressions.
  const double dt = host_.dt, hdt = 0.5 * dt, spin_c = hdt * (1.0 / p.I1);
  StepConstants sc;
  sc.p = p;
  sc.box = host_.box;
  sc.dt = dt;
  sc.spin_m = dt / p.I1;
  sc.rot_m = 0.5 * dt * dt * (1.0 / p.I1);
  sc.break_d = 2 * p.r1 - p.delta_break;
  sc.touch2 = touch_distance2(p.r1);

  if (n == 0) { ++host_.step; host_.time += dt; return; }
  if (d.adjacency_stale) d.rebuild_adjacency();

  // 1. Predictor.
  predict<<<blocks(n), kBlock>>>(n, d.x.get(), d.v.get(), d.f.get(), dt, hdt, sc.box);
  launched("predict");

  // 2. The contacts of t_n.
  const int live = d.ncontacts;
  d.loads.reserve(static_cast<std::size_t>(live), false);
  d.broken.reserve(static_cast<std::size_t>(live), false);
  d.broken_list.reserve(static_cast<std::size_t>(live), false);
  int nb = 0;
  if (live > 0) {
    evaluate_contacts<<<blocks(live), kBlock>>>(live, d.pair.get(), d.state.get(), d.shift.get(), d.dissipated.get(),
                                                d.loads.get(), d.broken.get(), d.x.get(), d.v.get(), d.w.get(),
                                                d.m.get(), sc);
    launched("evaluate_contacts");
    // Ascending, as the reference collects them.
    const uint8_t* flags = d.broken.get();
    uint32_t* end = thrust::copy_if(thrust::device, thrust::counting_iterator<uint32_t>(0),
                                    thrust::counting_iterator<uint32_t>(static_cast<uint32_t>(live)), flags,
                                    d.broken_list.get(), IsSet());
    nb = static_cast<int>(end - d.broken_list.get());
  }

  // 4 (search). Pairs that touch now and were not bonded at t_n, in canonical order.
  const Adjacency a{d.count.get(), d.adj.get(), d.width, d.pair.get()};
  const double reach = std::sqrt(sc.touch2) * (1 + 1e-9);
  const int64_t per_side = host_.box.periodic ? static_cast<int64_t>(std::floor(host_.box.L / reach)) : 0;
  const bool all_pairs = host_.box.periodic && per_side < 3;
  d.pair_count.reserve(static_cast<std::size_t>(n), false);
  d.pair_offset.reserve(static_cast<std::size_t>(n), false);
  Cells cl{};
  if (!all_pairs) {
    uint32_t slots = 1024;
    while (slots < 2u * static_cast<uint32_t>(n)) slots <<= 1;
    cl.side = host_.box.periodic ? host_.box.L / static_cast<double>(per_side) : reach;
    cl.per_side = host_.box.periodic ? per_side : 0;
    cl.mask = slots - 1;
    d.cell_key.reserve(static_cast<std::size_t>(n), false);
    d.member.reserve(static_cast<std::size_t>(n), false);
    d.cell_start.reserve(slots, false);
    d.cell_end.reserve(slots, false);
    hash_particles<<<blocks(n), kBlock>>>(n, d.x.get(), cl, d.cell_key.get(), d.member.get());
    launched("hash_particles");
    thrust::sort_by_key(thrust::device, d.cell_key.get(), d.cell_key.get() + n, d.member.get());
    check(cudaMemset(d.cell_start.get(), 0xFF, sizeof(uint32_t) * slots), "cells");
    mark_cells<<<blocks(n), kBlock>>>(n, d.cell_key.get(), d.cell_start.get(), d.cell_end.get());
    launched("mark_cells");
    find_pairs_cells<false><<<blocks(n), kBlock>>>(n, d.x.get(), cl, d.cell_start.get(), d.cell_end.get(),
                                                   d.member.get(), sc, a, d.pair_count.get(), nullptr, nullptr);
  } else {
    find_pairs_all<false><<<blocks(n), kBlock>>>(n, d.x.get(), sc, a, d.pair_count.get(), nullptr, nullptr);
  }
  launched("find_pairs (count)");
  thrust::exclusive_scan(thrust::device, d.pair_count.get(), d.pair_count.get() + n, d.pair_offset.get());
  uint32_t last[2] = {0, 0};
  check(cudaMemcpy(&last[0], d.pair_offset.get() + (n - 1), sizeof(uint32_t), cudaMemcpyDeviceToHost), "search");
  check(cudaMemcpy(&last[1], d.pair_count.get() + (n - 1), sizeof(uint32_t), cudaMemcpyDeviceToHost), "search");
  const int nn = static_cast<int>(last[0] + last[1]);
  if (nn > 0) {
    d.found.reserve(static_cast<std::size_t>(nn), false);
    if (!all_pairs)
      find_pairs_cells<true><<<blocks(n), kBlock>>>(n, d.x.get(), cl, d.cell_start.get(), d.cell_end.get(),
                                                    d.member.get(), sc, a, nullptr, d.pair_offset.get(), d.found.get());
    else
      find_pairs_all<true><<<blocks(n), kBlock>>>(n, d.x.get(), sc, a, nullptr, d.pair_offset.get(), d.found.get());
    launched("find_pairs (write)");
    thrust::sort(thrust::device, d.found.get(), d.found.get() + nn);
    d.fresh.reserve(static_cast<std::size_t>(nn), false);
    evaluate_new<<<blocks(nn), kBlock>>>(nn, d.found.get(), d.x.get(), d.v.get(), d.w.get(), d.m.get(), sc,
                                         d.fresh.get());
    launched("evaluate_new");
  }

  // 3. Loads per particle in contact order, the broken ones left out.
  if (live > 0) {
    sum_loads<<<blocks(n), kBlock>>>(n, d.count.get(), d.adj.get(), d.width, d.loads.get(), d.broken.get(),
                                     d.f_new.get(), d.m_new.get());
    launched("sum_loads");
  } else {
    check(cudaMemset(d.f_new.get(), 0, sizeof(Vec3) * static_cast<std::size_t>(n)), "loads");
    check(cudaMemset(d.m_new.get(), 0, sizeof(Vec3) * static_cast<std::size_t>(n)), "loads");
  }

  // 4-5. Events.
  if (nb + nn > 0) {
    const std::size_t size = static_cast<std::size_t>(live) + static_cast<std::size_t>(nn);
    d.pair.reserve(size, true);
    d.state.reserve(size, true);
    d.shift.reserve(size, true);
    d.dissipated.reserve(size, true);
    apply_events<<<1, 1>>>(live, nn, d.fresh.get(), nb, d.broken_list.get(), d.pair.get(), d.state.get(),
                           d.shift.get(), d.dissipated.get(), d.books.get(), d.f_new.get(), d.m_new.get(),
                           d.scalars.get(), p.creation_books_potential);
    launched("apply_events");
    d.ncontacts = live + nn - nb;
    d.adjacency_stale = true;
  }

  ++host_.step;
  host_.time += dt;
  // The table back in canonical order on the engine's schedule.
  if (host_.step % contact_sort_interval() == 0 && d.ncontacts > 0) {
    const int nc = d.ncontacts;
    const auto snc = static_cast<std::size_t>(nc);
    d.order_key.reserve(snc, false);
    d.order_index.reserve(snc, false);
    order_keys<<<blocks(nc), kBlock>>>(nc, d.pair.get(), d.order_key.get(), d.order_index.get());
    launched("order_keys");
    thrust::stable_sort_by_key(thrust::device, d.order_key.get(), d.order_key.get() + nc, d.order_index.get());
    d.pair_tmp.reserve(d.pair.capacity(), false);
    d.state_tmp.reserve(d.state.capacity(), false);
    d.shift_tmp.reserve(d.shift.capacity(), false);
    d.dissipated_tmp.reserve(d.dissipated.capacity(), false);
    gather<<<blocks(nc), kBlock>>>(nc, d.order_index.get(), d.pair.get(), d.pair_tmp.get());
    gather<<<blocks(nc), kBlock>>>(nc, d.order_index.get(), d.state.get(), d.state_tmp.get());
    gather<<<blocks(nc), kBlock>>>(nc, d.order_index.get(), d.shift.get(), d.shift_tmp.get());
    gather<<<blocks(nc), kBlock>>>(nc, d.order_index.get(), d.dissipated.get(), d.dissipated_tmp.get());
    launched("gather");
    d.pair.swap(d.pair_tmp);
    d.state.swap(d.state_tmp);
    d.shift.swap(d.shift_tmp);
    d.dissipated.swap(d.dissipated_tmp);
    d.adjacency_stale = true;
  }

  // 6. Corrector; the new sums become the current level.
  correct<<<blocks(n), kBlock>>>(n, d.v.get(), d.w.get(), d.f_new.get(), d.m.get(), d.m_new.get(), hdt, spin_c);
  launched("correct");
  d.f.swap(d.f_new);
  d.m.swap(d.m_new);
}

}  // namespace dustagg
