#include "dustagg/engine/reference_stepper.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <span>
#include <unordered_map>
#include <utility>

#include "dustagg/engine/contact_order.hpp"
#include "dustagg/engine/system.hpp"

namespace dustagg {

ReferenceStepper::ReferenceStepper(const System& sys)
    : params_(sys.params()),
      dt_(sys.dt()),
      box_(sys.box()),
      particles_(sys.particles()),
      contacts_(sys.contacts()),
      time_(sys.time()),
      step_(sys.step_count()),
      broken_(sys.broken_books()),
      created_(sys.created_energy()),
      particle_books_(sys.particle_books()) {
  particle_books_.resize(particles_.size());
}

void ReferenceStepper::run(int64_t nsteps) {
  for (int64_t k = 0; k < nsteps; ++k) step();
}

// All pairs i < j that touch (d^2 <= touch_distance2), from cells of side >= 2 r1 searched anew
// at every step; all pairs directly when the periodic cell is too small for three cells a side.
std::vector<ReferenceStepper::Touching> ReferenceStepper::touching_pairs() const {
  const std::span<const Vec3> x = particles_.x;
  const auto n = static_cast<int32_t>(x.size());
  const double touch2 = touch_distance2(params_.r1);
  std::vector<Touching> out;
  auto consider = [&](int32_t i, int32_t j) {
    ImageShift s;
    const Vec3 r = box_.minimum_image(x[i], x[j], s);
    if (norm2(r) <= touch2) out.push_back({i, j, r, s});
  };
  const double reach = std::sqrt(touch2) * (1 + 1e-9);
  int64_t cells_per_side = 0;
  if (box_.periodic) cells_per_side = static_cast<int64_t>(std::floor(box_.L / reach));
  if (box_.periodic && cells_per_side < 3) {
    for (int32_t i = 0; i < n; ++i)
      for (int32_t j = i + 1; j < n; ++j) consider(i, j);
  } else {
    const double side = box_.periodic ? box_.L / static_cast<double>(cells_per_side) : reach;
    using Cell = std::array<int64_t, 3>;
    auto cell_of = [&](const Vec3& p) {
      Cell c;
      for (int k = 0; k < 3; ++k) c[k] = static_cast<int64_t>(std::floor(p[k] / side));
      if (box_.periodic)
        for (int64_t& ck : c) ck = ((ck % cells_per_side) + cells_per_side) % cells_per_side;
      return c;
    };
    auto key = [](const Cell& c) { return (c[0] * 1000003 + c[1]) * 1000033 + c[2]; };
    std::unordered_map<int64_t, std::vector<int32_t>> members;
    for (int32_t i = 0; i < n; ++i) members[key(cell_of(x[i]))].push_back(i);
    for (int32_t i = 0; i < n; ++i) {
      const Cell c = cell_of(x[i]);
      for (int64_t dx = -1; dx <= 1; ++dx)
        for (int64_t dy = -1; dy <= 1; ++dy)
          for (int64_t dz = -1; dz <= 1; ++dz) {
            Cell nb{c[0] + dx, c[1] + dy, c[2] + dz};
            if (box_.periodic)
              for (int64_t& ck : nb) ck = ((ck % cells_per_side) + cells_per_side) % cells_per_side;
            const auto it = members.find(key(nb));
            if (it == members.end()) continue;
            for (const int32_t j : it->second)
              if (j > i) consider(i, j);
          }
    }
  }
  std::sort(out.begin(), out.end(), [](const Touching& a, const Touching& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  return out;
}

void ReferenceStepper::step() {
  const ContactParams& p = params_;
  const std::size_t n = particles_.size();
  FirstTouchVector<Vec3>&x = particles_.x, &v = particles_.v, &w = particles_.omega;
  FirstTouchVector<Vec3>&f = particles_.force, &m = particles_.torque;
  const double dt = dt_, hdt = 0.5 * dt, spin_c = hdt * (1.0 / p.I1);
  const double spin_m = dt / p.I1, rot_m = 0.5 * dt * dt * (1.0 / p.I1);

  // 1. Predictor: v^{n+1/2} = v^n + dt/2 F^n, x^{n+1} = x^n + dt v^{n+1/2}; a particle leaving the
  // periodic cell re-enters on the other side with the velocity of its new image.
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      v[i][k] = v[i][k] + hdt * f[i][k];
      x[i][k] = x[i][k] + dt * v[i][k];
      if (box_.periodic) {
        const double s = std::floor(x[i][k] / box_.L);
        if (s != 0.0) {
          x[i][k] = x[i][k] - s * box_.L;
          v[i][k] = v[i][k] - s * box_.Ldot;
        }
      }
    }

  // 2. The contacts that existed at t_n: rotate both pointers by their particles' step rotations
  // (docs/physics.md 2.4), break the over-stretched ones, the others through the full law.
  const std::set<std::pair<int32_t, int32_t>> bonded = [&] {
    std::set<std::pair<int32_t, int32_t>> s;
    for (const auto& pr : contacts_.pair) s.insert(pair_order_key(pr));
    return s;
  }();
  const double break_d = 2 * p.r1 - p.delta_break;
  const std::size_t live = contacts_.size();
  std::vector<ContactLoad> loads(live);
  std::vector<uint32_t> broken;
  for (std::size_t c = 0; c < live; ++c) {
    const auto [i, j] = contacts_.pair[c];
    ContactState& st = contacts_.state[c];
    st.n1 = renormalized(rotation_matrix_step(dt * w[i] + rot_m * m[i]) * st.n1);
    st.n2 = renormalized(rotation_matrix_step(dt * w[j] + rot_m * m[j]) * st.n2);
    const Vec3 r12 = box_.minimum_image(x[i], x[j], contacts_.shift[c]);
    const ContactGeometry g = contact_geometry(r12, p.r1);
    if (g.d > break_d) {
      contacts_.dissipated[c] += contact_energy(p, st, g);  // stored energy at breaking (docs/physics.md A10)
      broken.push_back(static_cast<uint32_t>(c));
      constexpr double nan = std::numeric_limits<double>::quiet_NaN();
      loads[c] = {{nan, nan, nan}, {nan, nan, nan}, {nan, nan, nan}};
      continue;
    }
    ContactKinematics k;
    k.r12 = r12;
    k.dw_old = w[i] - w[j];
    k.dw_pred = (w[i] + spin_m * m[i]) - (w[j] + spin_m * m[j]);
    k.v_rel_half = box_.relative_velocity(v[i], v[j], contacts_.shift[c]);
    const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
    loads[c] = ContactLaw::full<true>(p, g, 1.0 / g.d, fn, k, dt, st, contacts_.dissipated[c]);
  }

  // 3. Loads summed per particle in contact order, the broken ones left out.
  FirstTouchVector<Vec3> f_new(n), m_new(n);
  auto add_load = [&](int32_t i, int32_t j, const ContactLoad& l) {
    f_new[i] += l.force1;
    m_new[i] += l.torque1;
    f_new[j] -= l.force1;
    m_new[j] += l.torque2;
  };
  std::size_t next_broken = 0;
  for (std::size_t c = 0; c < live; ++c) {
    if (next_broken < broken.size() && broken[next_broken] == c) { ++next_broken; continue; }
    add_load(contacts_.pair[c][0], contacts_.pair[c][1], loads[c]);
  }

  // 4. New contacts for the pairs that touch now and were not in contact at t_n, in canonical
  // order, appended to the table; their loads come after all others.
  for (const Touching& t : touching_pairs()) {
    if (bonded.count({t.i, t.j})) continue;
    const ContactGeometry g = contact_geometry(t.r12, p.r1);
    ContactState s = new_contact_state(g.nc);
    ChannelEnergy dis;
    ContactKinematics k;
    k.r12 = t.r12;
    k.dw_old = w[t.i] - w[t.j];
    k.dw_pred = (w[t.i] + spin_m * m[t.i]) - (w[t.j] + spin_m * m[t.j]);
    k.v_rel_half = box_.relative_velocity(v[t.i], v[t.j], t.s);
    const double fn = jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(g.delta));
    const ContactLoad l = ContactLaw::full<true>(p, g, 1.0 / g.d, fn, k, dt, s, dis);
    // What the potential skipped by a contact made at delta > 0 (docs/physics.md 2.9, A31).
    const double u0 = jkr::energy(2 * p.r1 - norm(t.r12));
    created_ -= u0;
    if (p.creation_books_potential) {
      broken_.normal -= u0;
      particle_books_[t.i].normal -= 0.5 * u0;
      particle_books_[t.j].normal -= 0.5 * u0;
    }
    contacts_.add(t.i, t.j, s, t.s);
    contacts_.dissipated.back() = dis;
    loads.push_back(l);
    add_load(t.i, t.j, l);
  }

  // 5. Broken contacts: their books go to the system and half to each monomer, in ascending order;
  // then each is removed from the highest index down, its place taken by the table's last entry
  // (the table order every stepper keeps).
  for (const uint32_t c : broken) {
    broken_ += contacts_.dissipated[c];
    const ChannelEnergy half = contacts_.dissipated[c].scaled(0.5);
    particle_books_[contacts_.pair[c][0]] += half;
    particle_books_[contacts_.pair[c][1]] += half;
  }
  for (auto it = broken.rbegin(); it != broken.rend(); ++it) {
    const std::size_t c = *it, last = contacts_.size() - 1;
    contacts_.pair[c] = contacts_.pair[last];
    contacts_.state[c] = contacts_.state[last];
    contacts_.shift[c] = contacts_.shift[last];
    contacts_.dissipated[c] = contacts_.dissipated[last];
    contacts_.pair.pop_back();
    contacts_.state.pop_back();
    contacts_.shift.pop_back();
    contacts_.dissipated.pop_back();
  }
  last_loads_ = std::move(loads);

  ++step_;
  time_ += dt;
  // The table back in canonical order on the engine's schedule (System::kContactSortInterval).
  if (step_ % System::kContactSortInterval == 0) permute(contacts_, canonical_order(contacts_.pair));

  // 6. Corrector: v^{n+1} = v^{n+1/2} + dt/2 F^{n+1}, w^{n+1} = w^n + dt/(2 I1) (M^n + M^{n+1}).
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      v[i][k] = v[i][k] + hdt * f_new[i][k];
      w[i][k] = w[i][k] + spin_c * (m[i][k] + m_new[i][k]);
    }
  f = std::move(f_new);
  m = std::move(m_new);
}

}  // namespace dustagg
