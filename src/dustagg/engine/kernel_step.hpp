#pragma once
// The kernel stepper's step: the stages of engine/step_stages.hpp as data-parallel loops over
// particles and contacts, orchestrated once for every execution space. A Space gives buffers,
// for_each(what, n, f) (f(i) for i in [0, n), in any order and concurrently), serial(what, f) and
// the few collective operations below (fill, read/write of one element, max, the indices of set
// flags, sorts, an exclusive scan). Two spaces exist: the GPU (cuda/device_space.cuh: device
// memory, kernel launches, Thrust) and the host (engine/host_space.hpp: host memory, OpenMP loops,
// the standard algorithms), so the GPU's kernels run, and are tested bit for bit, on any machine.
//   predict            1. v^{n+1/2}, x^{n+1}, periodic wrap (one index per particle)
//   evaluate_contacts  2. pointer rotation, breaking, the law (one index per contact)
//   (search)           4. touching pairs not bonded at t_n from a hashed cell list, sorted into
//                         canonical (i, j) order; evaluate_new puts them through the law
//   sum_loads          3. each particle's loads in ascending contact order over its adjacency row
//                         (a segmented reduction: no floating-point atomics)
//   apply_events       4-5. books, new contacts appended, broken ones removed from the highest
//                         index down (serial: a handful of events per step, in their order)
//   (sort)             the table back in canonical order every kContactSortInterval steps
//   correct            6. v^{n+1}, w^{n+1}
// Integer atomics only fill adjacency rows, which are then sorted: the result does not depend on
// the order the atomics happened in. Header only, no CUDA: each space's translation unit
// instantiates it (engine/host_kernel_stepper.cpp, cuda/cuda_stepper.cu).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "dustagg/engine/step_stages.hpp"
#include "dustagg/engine/step_state.hpp"

namespace dustagg {

namespace kernels {

using stage::Pair;
inline constexpr uint32_t kEmpty = 0xFFFFFFFFu;

struct Predict {
  Vec3 *x, *v;
  const Vec3* f;
  double dt, hdt;
  Box box;
  DUSTAGG_HD void operator()(int i) const { stage::predict(x[i], v[i], f[i], dt, hdt, box); }
};

struct EvaluateContacts {
  const Pair* pair;
  ContactState* state;
  ImageShift* shift;
  ChannelEnergy* dissipated;
  ContactLoad* loads;
  uint8_t* broken;
  stage::ParticleView pv;
  stage::StepConstants sc;
  DUSTAGG_HD void operator()(int c) const {
    ContactState st = state[c];
    ImageShift s = shift[c];
    ChannelEnergy dis = dissipated[c];
    ContactLoad load;
    broken[c] = stage::evaluate_live(pair[c][0], pair[c][1], st, s, dis, load, pv, sc) ? 0 : 1;
    if (!broken[c]) loads[c] = load;
    state[c] = st;
    shift[c] = s;
    dissipated[c] = dis;
  }
};

struct FillRows {
  const Pair* pair;
  int* count;
  uint32_t* adj;
  int width;
  int* overflow;
  DUSTAGG_HD void operator()(int c) const {
    for (int side = 0; side < 2; ++side) {
      const int q = pair[c][side];
      const int slot = atomic_fetch_add(&count[q], 1);
      if (slot < width)
        adj[static_cast<std::size_t>(q) * static_cast<std::size_t>(width) + static_cast<std::size_t>(slot)] =
            (static_cast<uint32_t>(c) << 1) | static_cast<uint32_t>(side);
      else
        atomic_fetch_add(overflow, 1);
    }
  }
};

struct SortRows {
  const int* count;
  uint32_t* adj;
  int width;
  DUSTAGG_HD void operator()(int q) const {
    uint32_t* row = adj + static_cast<std::size_t>(q) * static_cast<std::size_t>(width);
    const int m = count[q] < width ? count[q] : width;
    for (int a = 1; a < m; ++a) {
      const uint32_t e = row[a];
      int b = a - 1;
      while (b >= 0 && row[b] > e) { row[b + 1] = row[b]; --b; }
      row[b + 1] = e;
    }
  }
};

struct HashParticles {
  const Vec3* x;
  stage::Cells cl;
  uint32_t *key, *member;
  DUSTAGG_HD void operator()(int i) const {
    int64_t c[3];
    stage::cell_of(x[i], cl, c);
    key[i] = stage::cell_hash(c[0], c[1], c[2], cl.mask);
    member[i] = static_cast<uint32_t>(i);
  }
};

struct MarkCells {
  int n;
  const uint32_t* key;
  uint32_t *start, *end;
  DUSTAGG_HD void operator()(int k) const {
    if (k == 0 || key[k] != key[k - 1]) start[key[k]] = static_cast<uint32_t>(k);
    if (k == n - 1 || key[k] != key[k + 1]) end[key[k]] = static_cast<uint32_t>(k + 1);
  }
};

// The new pairs (i, j > i) of particle i: counted (out == nullptr) or written from out.
struct PairSink {
  const Vec3* x;
  const stage::StepConstants* sc;
  const stage::Adjacency* a;
  int i;
  uint64_t found;
  uint64_t* out;
  DUSTAGG_HD void consider(int j) {
    ImageShift s;
    const Vec3 r = sc->box.minimum_image(x[i], x[j], s);
    if (norm2(r) <= sc->touch2 && !a->bonded(i, j)) {
      if (out) out[found] = (static_cast<uint64_t>(i) << 32) | static_cast<uint32_t>(j);
      ++found;
    }
  }
};

struct FindPairsCells {
  const Vec3* x;
  stage::Cells cl;
  const uint32_t *start, *end, *member;
  stage::StepConstants sc;
  stage::Adjacency a;
  uint64_t* counts;          // count pass
  const uint64_t* offsets;   // write pass
  uint64_t* out;
  DUSTAGG_HD void operator()(int i) const {
    PairSink sink{x, &sc, &a, i, 0, offsets ? out + offsets[i] : nullptr};
    stage::visit_27_cells(x[i], cl, [&](uint32_t h) {
      if (start[h] == kEmpty) return;
      for (uint32_t q = start[h]; q < end[h]; ++q) {
        const int j = static_cast<int>(member[q]);
        if (j > i) sink.consider(j);
      }
    });
    if (!offsets) counts[i] = sink.found;
  }
};

// A periodic cell too small for three cells a side: all pairs, as the reference does.
struct FindPairsAll {
  int n;
  const Vec3* x;
  stage::StepConstants sc;
  stage::Adjacency a;
  uint64_t* counts;
  const uint64_t* offsets;
  uint64_t* out;
  DUSTAGG_HD void operator()(int i) const {
    PairSink sink{x, &sc, &a, i, 0, offsets ? out + offsets[i] : nullptr};
    for (int j = i + 1; j < n; ++j) sink.consider(j);
    if (!offsets) counts[i] = sink.found;
  }
};

struct EvaluateNew {
  const uint64_t* keys;
  stage::ParticleView pv;
  stage::StepConstants sc;
  stage::NewContact* out;
  DUSTAGG_HD void operator()(int k) const {
    out[k] = stage::evaluate_new(static_cast<int>(keys[k] >> 32), static_cast<int>(keys[k] & 0xFFFFFFFFu), pv, sc);
  }
};

struct SumLoads {
  stage::Adjacency a;
  const ContactLoad* loads;
  const uint8_t* broken;
  Vec3 *f_new, *m_new;
  DUSTAGG_HD void operator()(int q) const {
    const uint32_t* row = a.row(q);
    Vec3 f{}, t{};
    for (int e = 0; e < a.count[q]; ++e) {
      const uint32_t entry = row[e], c = entry >> 1;
      if (broken[c]) continue;
      const ContactLoad& l = loads[c];
      if ((entry & 1u) == 0) {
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
};

// Steps 4 (the books and loads of new contacts, appended in canonical order) and 5 (the books of
// broken contacts in ascending order, then their removal from the highest index down), serially
// and in the reference's order.
struct ApplyEvents {
  int live, nn, nb;
  const stage::NewContact* fresh;
  const uint32_t* broken_list;
  stage::TableView t;
  ChannelEnergy* books;
  Vec3 *f_new, *m_new;
  stage::Books* sys;
  bool creation_books_potential;
  DUSTAGG_HD void operator()() const {
    int size = live;
    for (int k = 0; k < nn; ++k) {
      const stage::NewContact& nc = fresh[k];
      const int i = nc.pair[0], j = nc.pair[1];
      stage::book_creation(nc.u0, i, j, creation_books_potential, *sys, books);
      t.pair[size] = nc.pair;
      t.state[size] = nc.state;
      t.shift[size] = nc.shift;
      t.dissipated[size] = nc.dissipated;
      ++size;
      stage::add_load(f_new, m_new, i, j, nc.load);
    }
    for (int b = 0; b < nb; ++b) {
      const uint32_t c = broken_list[b];
      stage::book_break(t.dissipated[c], t.pair[c][0], t.pair[c][1], *sys, books);
    }
    for (int b = nb - 1; b >= 0; --b) stage::swap_remove(t, broken_list[b], size--);
  }
};

struct OrderKeys {
  const Pair* pair;
  uint64_t* key;
  uint32_t* index;
  DUSTAGG_HD void operator()(int c) const {
    const int a = pair[c][0] < pair[c][1] ? pair[c][0] : pair[c][1];
    const int b = pair[c][0] < pair[c][1] ? pair[c][1] : pair[c][0];
    key[c] = (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b);
    index[c] = static_cast<uint32_t>(c);
  }
};

template <class T>
struct Gather {
  const uint32_t* from;
  const T* in;
  T* out;
  DUSTAGG_HD void operator()(int c) const { out[c] = in[from[c]]; }
};

struct Correct {
  Vec3 *v, *w;
  const Vec3 *f_new, *m_old, *m_new;
  double hdt, spin_c;
  DUSTAGG_HD void operator()(int i) const { stage::correct(v[i], w[i], f_new[i], m_old[i], m_new[i], hdt, spin_c); }
};

}  // namespace kernels

// The limits of the kernel stepper's index types, checked where they could be passed: particles
// index 32-bit cell members and hash slots of up to 2^31 (twice the particles); contacts are
// 31-bit in the adjacency entries ((c << 1) | side).
inline constexpr int64_t kKernelMaxParticles = int64_t{1} << 30;
inline constexpr int64_t kKernelMaxContacts = (int64_t{1} << 31) - 1;

template <class Space>
class KernelStep {
 public:
  template <class T>
  using Buffer = typename Space::template Buffer<T>;
  using Pair = stage::Pair;

  // Rows start this wide (contacts per monomer); a row that fills is grown and its step's sums
  // redone, never truncated. Equal spheres touch at most 12 others.
  static constexpr int kInitialAdjacencyWidth = 16;

  // The state's copy in the space's memory; its clock is the state's.
  KernelStep(const StepState& s, int adjacency_width, Space space = Space{}) : space_(std::move(space)) {
    if (adjacency_width < 1) throw std::invalid_argument("kernel stepper: adjacency width must be positive");
    if (static_cast<int64_t>(s.particles.size()) > kKernelMaxParticles)
      throw std::runtime_error("kernel stepper: " + std::to_string(s.particles.size()) + " particles, more than its limit of 2^30");
    check_contacts(static_cast<int64_t>(s.contacts.size()));
    n_ = static_cast<int>(s.particles.size());
    ncontacts_ = static_cast<int>(s.contacts.size());
    width_ = adjacency_width;
    step_ = s.step;
    time_ = s.time;
    x_.upload(s.particles.x);
    v_.upload(s.particles.v);
    w_.upload(s.particles.omega);
    f_.upload(s.particles.force);
    m_.upload(s.particles.torque);
    f_new_.reserve(s.particles.size(), false);
    m_new_.reserve(s.particles.size(), false);
    std::vector<ChannelEnergy> books = s.particle_books;
    books.resize(s.particles.size());
    books_.upload(books);
    pair_.upload(s.contacts.pair);
    state_.upload(s.contacts.state);
    shift_.upload(s.contacts.shift);
    dissipated_.upload(s.contacts.dissipated);
    scalars_.reserve(1, false);
    space_.write(scalars_.get(), Scalars{{s.broken, s.created}, 0});
  }

  // One step with the given coefficients, dt and box (the box may change between steps).
  void step(const ContactParams& p, double dt, const Box& box);
  // The state as it stands, into s (particles, contacts, books, clock; s's params, dt, box kept).
  void download(StepState& s) const;

  int64_t step_count() const { return step_; }
  int adjacency_width() const { return width_; }
  int64_t adjacency_regrowths() const { return regrowths_; }
  Space& space() { return space_; }

 private:
  struct Scalars {
    stage::Books books;
    int overflow;
  };
  static void check_contacts(int64_t nc) {
    if (nc > kKernelMaxContacts)
      throw std::runtime_error("kernel stepper: " + std::to_string(nc) + " contacts, more than its limit of 2^31 - 1");
  }
  stage::Adjacency adjacency() { return {count_.get(), adj_.get(), width_, pair_.get()}; }
  void rebuild_adjacency();
  int search(const stage::StepConstants& sc, const Box& box);
  void sort_contacts();

  Space space_;
  int n_ = 0, ncontacts_ = 0;
  int64_t step_ = 0;
  double time_ = 0;
  Buffer<Vec3> x_, v_, w_, f_, m_, f_new_, m_new_;
  Buffer<ChannelEnergy> books_;
  Buffer<Pair> pair_, pair_tmp_;
  Buffer<ContactState> state_, state_tmp_;
  Buffer<ImageShift> shift_, shift_tmp_;
  Buffer<ChannelEnergy> dissipated_, dissipated_tmp_;
  Buffer<ContactLoad> loads_;
  Buffer<uint8_t> broken_;
  Buffer<uint32_t> broken_list_;
  Buffer<Scalars> scalars_;
  // Adjacency of the table at the start of the step (stale after events and sorts).
  int width_ = kInitialAdjacencyWidth;
  int64_t regrowths_ = 0;
  bool adjacency_stale_ = true;
  Buffer<int> count_;
  Buffer<uint32_t> adj_;
  // Search.
  Buffer<uint32_t> cell_key_, member_, cell_start_, cell_end_;
  Buffer<uint64_t> pair_count_, pair_offset_, found_;
  Buffer<stage::NewContact> fresh_;
  // Sort.
  Buffer<uint64_t> order_key_;
  Buffer<uint32_t> order_index_;
};

template <class Space>
void KernelStep<Space>::rebuild_adjacency() {
  for (;;) {
    count_.reserve(static_cast<std::size_t>(n_), false);
    adj_.reserve(static_cast<std::size_t>(n_) * static_cast<std::size_t>(width_), false);
    space_.fill(count_.get(), static_cast<std::size_t>(n_), 0);
    Scalars s = space_.read(scalars_.get());
    s.overflow = 0;
    space_.write(scalars_.get(), s);
    space_.for_each("fill_rows", ncontacts_,
                    kernels::FillRows{pair_.get(), count_.get(), adj_.get(), width_, &scalars_.get()->overflow});
    if (space_.read(scalars_.get()).overflow == 0) break;
    // A row filled: grow every row to fit the fullest, and fill them again.
    const int fullest = space_.max(count_.get(), n_);
    if (fullest > (std::numeric_limits<int>::max() >> 1))
      throw std::runtime_error("kernel stepper: a particle with " + std::to_string(fullest) + " contacts");
    width_ = std::max(2 * width_, fullest);
    ++regrowths_;
  }
  space_.for_each("sort_rows", n_, kernels::SortRows{count_.get(), adj_.get(), width_});
  adjacency_stale_ = false;
}

// Pairs that touch now and were not bonded at t_n, in canonical order, evaluated into fresh_:
// returns how many.
template <class Space>
int KernelStep<Space>::search(const stage::StepConstants& sc, const Box& box) {
  const int n = n_;
  const stage::Adjacency a = adjacency();
  const double reach = std::sqrt(sc.touch2) * (1 + 1e-9);
  const int64_t per_side = box.periodic ? static_cast<int64_t>(std::floor(box.L / reach)) : 0;
  const bool all_pairs = box.periodic && per_side < 3;
  pair_count_.reserve(static_cast<std::size_t>(n), false);
  pair_offset_.reserve(static_cast<std::size_t>(n), false);
  stage::Cells cl{};
  if (!all_pairs) {
    // Twice the particles, rounded up to a power of two (n <= 2^30: at most 2^31 slots).
    uint64_t slots = 1024;
    while (slots < 2 * static_cast<uint64_t>(n)) slots <<= 1;
    cl.side = box.periodic ? box.L / static_cast<double>(per_side) : reach;
    cl.per_side = box.periodic ? per_side : 0;
    cl.mask = static_cast<uint32_t>(slots - 1);
    cell_key_.reserve(static_cast<std::size_t>(n), false);
    member_.reserve(static_cast<std::size_t>(n), false);
    cell_start_.reserve(slots, false);
    cell_end_.reserve(slots, false);
    space_.for_each("hash_particles", n, kernels::HashParticles{x_.get(), cl, cell_key_.get(), member_.get()});
    space_.sort_by_key(cell_key_.get(), n, member_.get());
    space_.fill(cell_start_.get(), slots, kernels::kEmpty);
    space_.for_each("mark_cells", n, kernels::MarkCells{n, cell_key_.get(), cell_start_.get(), cell_end_.get()});
    space_.for_each("find_pairs (count)", n,
                    kernels::FindPairsCells{x_.get(), cl, cell_start_.get(), cell_end_.get(), member_.get(), sc, a,
                                            pair_count_.get(), nullptr, nullptr});
  } else {
    space_.for_each("find_pairs (count)", n,
                    kernels::FindPairsAll{n, x_.get(), sc, a, pair_count_.get(), nullptr, nullptr});
  }
  space_.exclusive_scan(pair_count_.get(), n, pair_offset_.get());
  const uint64_t total = space_.read(pair_offset_.get() + (n - 1)) + space_.read(pair_count_.get() + (n - 1));
  if (total > static_cast<uint64_t>(kKernelMaxContacts - ncontacts_))
    throw std::runtime_error("kernel stepper: " + std::to_string(total) + " new contacts in one step, beyond its limit of 2^31 - 1 contacts");
  const int nn = static_cast<int>(total);
  if (nn == 0) return 0;
  found_.reserve(static_cast<std::size_t>(nn), false);
  if (!all_pairs)
    space_.for_each("find_pairs (write)", n,
                    kernels::FindPairsCells{x_.get(), cl, cell_start_.get(), cell_end_.get(), member_.get(), sc, a,
                                            nullptr, pair_offset_.get(), found_.get()});
  else
    space_.for_each("find_pairs (write)", n,
                    kernels::FindPairsAll{n, x_.get(), sc, a, nullptr, pair_offset_.get(), found_.get()});
  space_.sort(found_.get(), static_cast<std::size_t>(nn));
  fresh_.reserve(static_cast<std::size_t>(nn), false);
  const stage::ParticleView pv{x_.get(), v_.get(), w_.get(), m_.get()};
  space_.for_each("evaluate_new", nn, kernels::EvaluateNew{found_.get(), pv, sc, fresh_.get()});
  return nn;
}

template <class Space>
void KernelStep<Space>::sort_contacts() {
  const int nc = ncontacts_;
  const auto snc = static_cast<std::size_t>(nc);
  order_key_.reserve(snc, false);
  order_index_.reserve(snc, false);
  space_.for_each("order_keys", nc, kernels::OrderKeys{pair_.get(), order_key_.get(), order_index_.get()});
  space_.stable_sort_by_key(order_key_.get(), nc, order_index_.get());
  pair_tmp_.reserve(pair_.capacity(), false);
  state_tmp_.reserve(state_.capacity(), false);
  shift_tmp_.reserve(shift_.capacity(), false);
  dissipated_tmp_.reserve(dissipated_.capacity(), false);
  const uint32_t* from = order_index_.get();
  space_.for_each("gather", nc, kernels::Gather<Pair>{from, pair_.get(), pair_tmp_.get()});
  space_.for_each("gather", nc, kernels::Gather<ContactState>{from, state_.get(), state_tmp_.get()});
  space_.for_each("gather", nc, kernels::Gather<ImageShift>{from, shift_.get(), shift_tmp_.get()});
  space_.for_each("gather", nc, kernels::Gather<ChannelEnergy>{from, dissipated_.get(), dissipated_tmp_.get()});
  pair_.swap(pair_tmp_);
  state_.swap(state_tmp_);
  shift_.swap(shift_tmp_);
  dissipated_.swap(dissipated_tmp_);
  adjacency_stale_ = true;
}

template <class Space>
void KernelStep<Space>::step(const ContactParams& p, double dt, const Box& box) {
  const stage::StepConstants sc = stage::StepConstants::of(p, dt, box);
  const int n = n_;
  if (n == 0) {
    ++step_;
    time_ += dt;
    return;
  }
  if (adjacency_stale_) rebuild_adjacency();

  // 1. Predictor.
  space_.for_each("predict", n, kernels::Predict{x_.get(), v_.get(), f_.get(), sc.dt, sc.hdt, box});

  // 2. The contacts of t_n; the broken ones listed in ascending order, as the reference collects them.
  const int live = ncontacts_;
  loads_.reserve(static_cast<std::size_t>(live), false);
  broken_.reserve(static_cast<std::size_t>(live), false);
  broken_list_.reserve(static_cast<std::size_t>(live), false);
  const stage::ParticleView pv{x_.get(), v_.get(), w_.get(), m_.get()};
  int nb = 0;
  if (live > 0) {
    space_.for_each("evaluate_contacts", live,
                    kernels::EvaluateContacts{pair_.get(), state_.get(), shift_.get(), dissipated_.get(), loads_.get(),
                                              broken_.get(), pv, sc});
    nb = space_.flagged_indices(broken_.get(), live, broken_list_.get());
  }

  // 4 (search).
  const int nn = search(sc, box);

  // 3. Loads per particle in contact order, the broken ones left out.
  if (live > 0) {
    space_.for_each("sum_loads", n, kernels::SumLoads{adjacency(), loads_.get(), broken_.get(), f_new_.get(), m_new_.get()});
  } else {
    space_.fill(f_new_.get(), static_cast<std::size_t>(n), Vec3{});
    space_.fill(m_new_.get(), static_cast<std::size_t>(n), Vec3{});
  }

  // 4-5. Events.
  if (nb + nn > 0) {
    const std::size_t size = static_cast<std::size_t>(live) + static_cast<std::size_t>(nn);
    pair_.reserve(size, true);
    state_.reserve(size, true);
    shift_.reserve(size, true);
    dissipated_.reserve(size, true);
    const stage::TableView t{pair_.get(), state_.get(), shift_.get(), dissipated_.get()};
    space_.serial("apply_events", kernels::ApplyEvents{live, nn, nb, fresh_.get(), broken_list_.get(), t, books_.get(),
                                                       f_new_.get(), m_new_.get(), &scalars_.get()->books,
                                                       p.creation_books_potential});
    ncontacts_ = live + nn - nb;
    adjacency_stale_ = true;
  }

  ++step_;
  time_ += dt;
  // The table back in canonical order on the engine's schedule.
  if (step_ % stage::kContactSortInterval == 0 && ncontacts_ > 0) sort_contacts();

  // 6. Corrector; the new sums become the current level.
  space_.for_each("correct", n, kernels::Correct{v_.get(), w_.get(), f_new_.get(), m_.get(), m_new_.get(), sc.hdt, sc.spin_c});
  f_.swap(f_new_);
  m_.swap(m_new_);
}

template <class Space>
void KernelStep<Space>::download(StepState& s) const {
  space_.synchronize("the step's last kernels");
  const auto n = static_cast<std::size_t>(n_), nc = static_cast<std::size_t>(ncontacts_);
  x_.download(s.particles.x, n);
  v_.download(s.particles.v, n);
  w_.download(s.particles.omega, n);
  f_.download(s.particles.force, n);
  m_.download(s.particles.torque, n);
  books_.download(s.particle_books, n);
  pair_.download(s.contacts.pair, nc);
  state_.download(s.contacts.state, nc);
  shift_.download(s.contacts.shift, nc);
  dissipated_.download(s.contacts.dissipated, nc);
  const Scalars sc = space_.read(scalars_.get());
  s.broken = sc.books.broken;
  s.created = sc.books.created;
  s.step = step_;
  s.time = time_;
}

}  // namespace dustagg
