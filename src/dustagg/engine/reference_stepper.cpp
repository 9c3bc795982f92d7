// GCC 12's basic-block (SLP) vectoriser forms fused multiply-add-subtracts (vfmaddsub) from the
// stages' cross products despite -ffp-contract=off, which changes their last bits: off in every
// file that computes the step's stages (engine/step_stages.hpp), as in the engine's own passes.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC optimize("no-tree-slp-vectorize")
#endif
#include "dustagg/engine/reference_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <span>
#include <unordered_map>
#include <utility>

#include "dustagg/engine/contact_order.hpp"
#include "dustagg/engine/step_stages.hpp"
#include "dustagg/engine/system.hpp"

namespace dustagg {

ReferenceStepper::ReferenceStepper(const System& sys) : s_(StepState::of(sys)) {}

void ReferenceStepper::run(int64_t nsteps) {
  for (int64_t k = 0; k < nsteps; ++k) step();
}

// All pairs i < j that touch (d^2 <= touch_distance2), from cells of side >= 2 r1 searched anew
// at every step (each cell's members kept under its hash slot, stage::visit_27_cells); all pairs
// directly when the periodic cell is too small for three cells a side.
std::vector<std::array<int32_t, 2>> ReferenceStepper::touching_pairs() const {
  const std::span<const Vec3> x = s_.particles.x;
  const Box& box = s_.box;
  const auto n = static_cast<int32_t>(x.size());
  const double touch2 = touch_distance2(s_.params.r1);
  std::vector<std::array<int32_t, 2>> out;
  auto consider = [&](int32_t i, int32_t j) {
    if (norm2(box.minimum_image(x[i], x[j])) <= touch2) out.push_back({i, j});
  };
  const double reach = std::sqrt(touch2) * (1 + 1e-9);
  int64_t cells_per_side = 0;
  if (box.periodic) cells_per_side = static_cast<int64_t>(std::floor(box.L / reach));
  if (box.periodic && cells_per_side < 3) {
    for (int32_t i = 0; i < n; ++i)
      for (int32_t j = i + 1; j < n; ++j) consider(i, j);
  } else {
    const stage::Cells cl{box.periodic ? box.L / static_cast<double>(cells_per_side) : reach,
                          box.periodic ? cells_per_side : 0, 0xFFFFFFFFu};
    auto slot_of = [&](const Vec3& p) {
      int64_t c[3];
      stage::cell_of(p, cl, c);
      return stage::cell_hash(c[0], c[1], c[2], cl.mask);
    };
    std::unordered_map<uint32_t, std::vector<int32_t>> members;
    for (int32_t i = 0; i < n; ++i) members[slot_of(x[i])].push_back(i);
    for (int32_t i = 0; i < n; ++i)
      stage::visit_27_cells(x[i], cl, [&](uint32_t slot) {
        const auto it = members.find(slot);
        if (it == members.end()) return;
        for (const int32_t j : it->second)
          if (j > i) consider(i, j);
      });
  }
  std::sort(out.begin(), out.end());
  return out;
}

void ReferenceStepper::step() {
  const ContactParams& p = s_.params;
  Particles& ps = s_.particles;
  ContactTable& table = s_.contacts;
  const std::size_t n = ps.size();
  const stage::StepConstants sc = stage::StepConstants::of(p, s_.dt, s_.box);

  // 1. Predictor.
  for (std::size_t i = 0; i < n; ++i) stage::predict(ps.x[i], ps.v[i], ps.force[i], sc.dt, sc.hdt, sc.box);

  // 2. The contacts that existed at t_n: rotated, broken when over-stretched, else through the law.
  const std::set<std::pair<int32_t, int32_t>> bonded = [&] {
    std::set<std::pair<int32_t, int32_t>> s;
    for (const auto& pr : table.pair) s.insert(pair_order_key(pr));
    return s;
  }();
  const stage::ParticleView pv{ps.x.data(), ps.v.data(), ps.omega.data(), ps.torque.data()};
  const std::size_t live = table.size();
  std::vector<ContactLoad> loads(live);
  std::vector<uint32_t> broken;
  for (std::size_t c = 0; c < live; ++c) {
    const auto [i, j] = table.pair[c];
    if (!stage::evaluate_live(i, j, table.state[c], table.shift[c], table.dissipated[c], loads[c], pv, sc)) {
      broken.push_back(static_cast<uint32_t>(c));
      constexpr double nan = std::numeric_limits<double>::quiet_NaN();
      loads[c] = {{nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan}};
    }
  }

  // 3. Loads summed per particle in contact order, the broken ones left out.
  FirstTouchVector<Vec3> f_new(n), m_new(n);
  std::size_t next_broken = 0;
  for (std::size_t c = 0; c < live; ++c) {
    if (next_broken < broken.size() && broken[next_broken] == c) { ++next_broken; continue; }
    stage::add_load(f_new.data(), m_new.data(), table.pair[c][0], table.pair[c][1], loads[c]);
  }

  // 4. New contacts for the pairs that touch now and were not in contact at t_n, in canonical
  // order, appended to the table; their loads come after all others.
  stage::Books books{s_.broken, s_.created};
  for (const auto& [i, j] : touching_pairs()) {
    if (bonded.count({i, j})) continue;
    const stage::NewContact nc = stage::evaluate_new(i, j, pv, sc);
    stage::book_creation(nc.u0, i, j, p.creation_books_potential, books, s_.particle_books.data());
    table.add(i, j, nc.state, nc.shift);
    table.dissipated.back() = nc.dissipated;
    loads.push_back(nc.load);
    stage::add_load(f_new.data(), m_new.data(), i, j, nc.load);
  }

  // 5. Broken contacts: their books, in ascending order; then each removed from the highest
  // index down, its place taken by the table's last entry (the table order every stepper keeps).
  for (const uint32_t c : broken)
    stage::book_break(table.dissipated[c], table.pair[c][0], table.pair[c][1], books, s_.particle_books.data());
  const stage::TableView view{table.pair.data(), table.state.data(), table.shift.data(), table.dissipated.data()};
  for (auto it = broken.rbegin(); it != broken.rend(); ++it) {
    stage::swap_remove(view, *it, static_cast<int>(table.size()));
    table.pair.pop_back();
    table.state.pop_back();
    table.shift.pop_back();
    table.dissipated.pop_back();
  }
  s_.broken = books.broken;
  s_.created = books.created;
  last_loads_ = std::move(loads);

  ++s_.step;
  s_.time += sc.dt;
  // The table back in canonical order on the engine's schedule (stage::kContactSortInterval).
  if (s_.step % stage::kContactSortInterval == 0) permute(table, canonical_order(table.pair));

  // 6. Corrector.
  for (std::size_t i = 0; i < n; ++i) stage::correct(ps.v[i], ps.omega[i], f_new[i], ps.torque[i], m_new[i], sc.hdt, sc.spin_c);
  ps.force = std::move(f_new);
  ps.torque = std::move(m_new);
}

}  // namespace dustagg
