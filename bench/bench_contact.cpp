// Microbenchmarks of the contact kernel (physics/contact_law.hpp) and its pieces, and of whole
// engine steps on the bench collision. Build: cmake --build build --target bench_contact; run:
// build/bin/bench_contact [--benchmark_filter=REGEX]. Per-item times are per contact (kernel) or
// per particle-step (engine); compare them only within one run on one machine.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <vector>

#include "dustagg/engine/aggregate.hpp"
#include "dustagg/engine/random.hpp"
#include "dustagg/collide/bench_scenario.hpp"
#include "dustagg/physics/contact_law.hpp"
#include "dustagg/physics/jkr.hpp"
#include "dustagg/physics/material.hpp"

namespace {

using namespace dustagg;

const MaterialConstants& ice() {
  static const MaterialConstants c = derive_constants(Material::ice());
  return c;
}

// A set of contacts near equilibrium with slightly rotated pointers (no slip), as in a relaxed
// aggregate: the common case of the hot loop.
struct ContactSet {
  std::vector<ContactGeometry> geometry;
  std::vector<ContactKinematics> kinematics;
  std::vector<ContactState> state;
  std::vector<ChannelEnergy> books;
  std::vector<ContactLoad> load;
  explicit ContactSet(std::size_t n, double tilt) {
    Rng rng(42);
    const double r1 = ice().r1;
    for (std::size_t c = 0; c < n; ++c) {
      const Vec3 nc = rng.unit_vector();
      const double d = 2 * r1 - jkr::kDelta0 + 0.2 * (rng.uniform() - 0.5);
      geometry.push_back(contact_geometry(d * nc, r1));
      ContactState s = new_contact_state(nc);
      s.n1 = rotate(s.n1, tilt * rng.unit_vector());
      s.n2 = rotate(s.n2, tilt * rng.unit_vector());
      state.push_back(s);
      ContactKinematics k;
      k.dw_old = 1e-6 * rng.unit_vector();
      k.dw_pred = 1e-6 * rng.unit_vector();
      kinematics.push_back(k);
    }
    books.resize(n);
    load.resize(n);
  }
};

void BM_ContactKernel(benchmark::State& st) {
  const ContactParams p = ContactParams::from(ice());
  ContactSet set(static_cast<std::size_t>(st.range(0)), 1e-4);
  const std::vector<ContactState> fresh = set.state;
  for (auto _ : st) {
    for (std::size_t c = 0; c < set.state.size(); ++c)
      set.load[c] = evaluate_contact(p, set.geometry[c], set.kinematics[c], 0.1, set.state[c], set.books[c]);
    benchmark::DoNotOptimize(set.load.data());
    benchmark::ClobberMemory();
    set.state = fresh;  // no drift of the twist angle over iterations
  }
  st.SetItemsProcessed(st.iterations() * st.range(0));
}
BENCHMARK(BM_ContactKernel)->Arg(1024)->Arg(65536);

// The same with every contact slipping (sliding and rolling corrections each step): the slow path.
void BM_ContactKernelSlipping(benchmark::State& st) {
  const ContactParams p = ContactParams::from(ice());
  ContactSet set(static_cast<std::size_t>(st.range(0)), 0.05);
  const std::vector<ContactState> fresh = set.state;
  for (auto _ : st) {
    for (std::size_t c = 0; c < set.state.size(); ++c)
      set.load[c] = evaluate_contact(p, set.geometry[c], set.kinematics[c], 0.1, set.state[c], set.books[c]);
    benchmark::DoNotOptimize(set.load.data());
    benchmark::ClobberMemory();
    st.PauseTiming();
    set.state = fresh;
    st.ResumeTiming();
  }
  st.SetItemsProcessed(st.iterations() * st.range(0));
}
BENCHMARK(BM_ContactKernelSlipping)->Arg(1024);

std::vector<double> overlaps(std::size_t n) {
  Rng rng(7);
  std::vector<double> d(n);
  for (double& x : d) x = -1.0 + 6.0 * rng.uniform();  // -delta_c .. 5 delta_c
  return d;
}

// Sums F_n over the overlaps with the given inversion (the sum keeps the work from being dropped).
template <class ForceOfDelta>
void time_jkr(benchmark::State& st, ForceOfDelta force) {
  const std::vector<double> d = overlaps(4096);
  for (auto _ : st) {
    double acc = 0;
    for (double x : d) acc += force(x);
    benchmark::DoNotOptimize(acc);
  }
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(d.size()));
}

void BM_JkrFast(benchmark::State& st) {
  time_jkr(st, [](double x) { return jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(x)); });
}
BENCHMARK(BM_JkrFast);

void BM_JkrClosedForm(benchmark::State& st) {
  time_jkr(st, [](double x) { return jkr::force_of_alpha(jkr::alpha_of_delta_closed(x)); });
}
BENCHMARK(BM_JkrClosedForm);

void BM_JkrNewton(benchmark::State& st) {
  time_jkr(st, [](double x) { return jkr::force_of_alpha(jkr::alpha_of_delta_newton(x)); });
}
BENCHMARK(BM_JkrNewton);

std::vector<Vec3> small_rotations(std::size_t n) {
  Rng rng(9);
  std::vector<Vec3> t(n);
  for (Vec3& v : t) v = 1e-3 * rng.uniform() * rng.unit_vector();
  return t;
}

template <class RotationOf>
void time_rotation(benchmark::State& st, RotationOf rotation) {
  const std::vector<Vec3> t = small_rotations(4096);
  std::vector<Mat3> out(t.size());
  for (auto _ : st) {
    for (std::size_t k = 0; k < t.size(); ++k) out[k] = rotation(t[k]);
    benchmark::DoNotOptimize(out.data());
  }
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(t.size()));
}

void BM_RotationMatrixStep(benchmark::State& st) { time_rotation(st, [](const Vec3& t) { return rotation_matrix_step(t); }); }
BENCHMARK(BM_RotationMatrixStep);

void BM_RotationMatrixRodrigues(benchmark::State& st) { time_rotation(st, [](const Vec3& t) { return rotation_matrix(t); }); }
BENCHMARK(BM_RotationMatrixRodrigues);

// Whole engine steps of the bench collision (two bodies of range(0) monomers), one thread.
void BM_EngineStep(benchmark::State& st) {
  omp_set_num_threads(1);
  BenchScenario sc;
  sc.monomers_per_body = static_cast<std::size_t>(st.range(0));
  System sys = make_system(make_bench_collision(sc, ice()), ContactParams::from(ice()), 0.1);
  for (auto _ : st) sys.step();
  st.SetItemsProcessed(st.iterations() * static_cast<int64_t>(sys.particles().size()));
  st.counters["contacts"] = static_cast<double>(sys.contacts().size());
}
BENCHMARK(BM_EngineStep)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
