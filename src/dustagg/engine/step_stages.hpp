#pragma once
// The stages of one step of docs/physics.md 3.1, each a function over one index (a particle, a
// contact, a cell visit), marked DUSTAGG_HD so that the kernel stepper (engine/kernel_step.hpp)
// runs the very same definitions on the GPU (cuda/) and on the host (--device host-kernels). This
// header includes nothing of CUDA: under a C++ compiler DUSTAGG_HD is empty. The operations and
// their order are those of the reference stepper (engine/reference_stepper.cpp), which is the
// specification every backend is checked against bit for bit. A file that computes them with
// GCC turns its basic-block vectoriser off (#pragma GCC optimize("no-tree-slp-vectorize") before
// its includes, as engine/reference_stepper.cpp): GCC 12 fuses their cross products into
// multiply-add-subtracts despite -ffp-contract=off.
#include <cmath>
#include <cstdint>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/kernel_atomics.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg::stage {

using Pair = std::array<int32_t, 2>;

// The contact table is put back in canonical order (by first, then second particle) after every
// this many steps (when it was lost): every stepper keeps this schedule, so their tables agree.
inline constexpr int64_t kContactSortInterval = 1000;

// The step's constants, computed once per step on the host by the reference's expressions.
struct StepConstants {
  ContactParams p;
  Box box;
  double dt, hdt, spin_c, spin_m, rot_m, break_d, touch2;

  static StepConstants of(const ContactParams& p, double dt, const Box& box) {
    StepConstants sc;
    sc.p = p;
    sc.box = box;
    sc.dt = dt;
    sc.hdt = 0.5 * dt;
    sc.spin_c = sc.hdt * (1.0 / p.I1);
    sc.spin_m = dt / p.I1;
    sc.rot_m = 0.5 * dt * dt * (1.0 / p.I1);
    sc.break_d = ContactLaw::break_distance(p);
    sc.touch2 = touch_distance2(p.r1);
    return sc;
  }
};

// 1. Predictor of particle i: v^{n+1/2} = v^n + dt/2 F^n, x^{n+1} = x^n + dt v^{n+1/2}; a particle
// leaving the periodic cell re-enters on the other side with the velocity of its new image.
DUSTAGG_HD inline void predict(Vec3& x, Vec3& v, const Vec3& f, double dt, double hdt, const Box& box) {
  for (int k = 0; k < 3; ++k) {
    v[k] = v[k] + hdt * f[k];
    x[k] = x[k] + dt * v[k];
    if (box.periodic) {
      const double s = std::floor(x[k] / box.L);
      if (s != 0.0) {
        x[k] = x[k] - s * box.L;
        v[k] = v[k] - s * box.Ldot;
      }
    }
  }
}

// 6. Corrector of particle i: v^{n+1} = v^{n+1/2} + dt/2 F^{n+1}, w^{n+1} = w^n + dt/(2 I1) (M^n + M^{n+1}).
DUSTAGG_HD inline void correct(Vec3& v, Vec3& w, const Vec3& f_new, const Vec3& m_old, const Vec3& m_new, double hdt,
                               double spin_c) {
  for (int k = 0; k < 3; ++k) {
    v[k] = v[k] + hdt * f_new[k];
    w[k] = w[k] + spin_c * (m_old[k] + m_new[k]);
  }
}

// What a contact needs from its two particles (r12 is the minimum image through shift s).
DUSTAGG_HD inline ContactKinematics contact_kinematics(const Vec3& r12, const Vec3& vi, const Vec3& vj, const Vec3& wi,
                                                       const Vec3& wj, const Vec3& mi, const Vec3& mj,
                                                       const ImageShift& s, const StepConstants& sc) {
  ContactKinematics k;
  k.r12 = r12;
  k.dw_old = wi - wj;
  k.dw_pred = (wi + sc.spin_m * mi) - (wj + sc.spin_m * mj);
  k.v_rel_half = sc.box.relative_velocity(vi, vj, s);
  return k;
}

// 2. A contact that existed at t_n: both pointers rotated by their particles' step rotations
// (docs/physics.md 2.4); broken when over-stretched (its stored energy booked, docs/physics.md
// A10: returns false and leaves `load` alone), else through the full law (returns true).
struct ParticleView {
  const Vec3 *x, *v, *w, *m;
};
DUSTAGG_HD inline bool evaluate_live(int i, int j, ContactState& st, ImageShift& shift, ChannelEnergy& dissipated,
                                     ContactLoad& load, const ParticleView& pv, const StepConstants& sc) {
  const ContactParams& p = sc.p;
  const Vec3 wi = pv.w[i], wj = pv.w[j], mi = pv.m[i], mj = pv.m[j];
  st.n1 = renormalized(rotation_matrix_step(sc.dt * wi + sc.rot_m * mi) * st.n1);
  st.n2 = renormalized(rotation_matrix_step(sc.dt * wj + sc.rot_m * mj) * st.n2);
  const Vec3 r12 = sc.box.minimum_image(pv.x[i], pv.x[j], shift);
  const ContactGeometry g = contact_geometry(r12, p.r1);
  if (g.d > sc.break_d) {
    dissipated += contact_energy(p, st, g);
    return false;
  }
  const ContactKinematics k = contact_kinematics(r12, pv.v[i], pv.v[j], wi, wj, mi, mj, shift, sc);
  load = evaluate_contact(p, g, k, sc.dt, st, dissipated);
  return true;
}

// 4. A pair (i, j) that touches now and was not in contact at t_n: its new contact through the
// law, and u0, what the potential skipped by a contact made at delta > 0 (docs/physics.md 2.9, A31).
struct NewContact {
  Pair pair;
  ContactState state;
  ImageShift shift;
  ChannelEnergy dissipated;
  ContactLoad load;
  double u0;
};
DUSTAGG_HD inline NewContact evaluate_new(int i, int j, const ParticleView& pv, const StepConstants& sc) {
  const ContactParams& p = sc.p;
  NewContact nc;
  nc.pair = {i, j};
  const Vec3 r12 = sc.box.minimum_image(pv.x[i], pv.x[j], nc.shift);
  const ContactGeometry g = contact_geometry(r12, p.r1);
  nc.state = new_contact_state(g.nc);
  nc.dissipated = ChannelEnergy{};
  const ContactKinematics k = contact_kinematics(r12, pv.v[i], pv.v[j], pv.w[i], pv.w[j], pv.m[i], pv.m[j], nc.shift, sc);
  nc.load = evaluate_contact(p, g, k, sc.dt, nc.state, nc.dissipated);
  nc.u0 = jkr::energy(2 * p.r1 - norm(r12));
  return nc;
}

// The load of contact (i, j) added to both particles' sums.
DUSTAGG_HD inline void add_load(Vec3* f, Vec3* m, int i, int j, const ContactLoad& l) {
  f[i] += l.force1;
  m[i] += l.torque1;
  f[j] -= l.force1;
  m[j] += l.torque2;
}

// 4. The books of a creation: E_create, and where the potential is booked (ContactParams), the
// system's and each monomer's half.
struct Books {
  ChannelEnergy broken;
  double created;
};
DUSTAGG_HD inline void book_creation(double u0, int i, int j, bool books_potential, Books& sys, ChannelEnergy* per_particle) {
  sys.created -= u0;
  if (books_potential) {
    sys.broken.normal -= u0;
    per_particle[i].normal -= 0.5 * u0;
    per_particle[j].normal -= 0.5 * u0;
  }
}
// 5. The books of a broken contact: to the system, and half to each monomer.
DUSTAGG_HD inline void book_break(const ChannelEnergy& dissipated, int i, int j, Books& sys, ChannelEnergy* per_particle) {
  sys.broken += dissipated;
  const ChannelEnergy half = dissipated.scaled(0.5);
  per_particle[i] += half;
  per_particle[j] += half;
}

// 5. Contact c removed from a table of `size` entries: its place taken by the last entry.
struct TableView {
  Pair* pair;
  ContactState* state;
  ImageShift* shift;
  ChannelEnergy* dissipated;
};
DUSTAGG_HD inline void swap_remove(const TableView& t, uint32_t c, int size) {
  const int last = size - 1;
  t.pair[c] = t.pair[last];
  t.state[c] = t.state[last];
  t.shift[c] = t.shift[last];
  t.dissipated[c] = t.dissipated[last];
}

// The cell search: cells of side >= the touching reach, hashed into a table of 2^k slots (cells
// that share a slot only cost extra distance tests; a slot met twice among the 27 neighbours is
// visited once).
struct Cells {
  double side;
  int64_t per_side;  // periodic: cells a side (the coordinates wrap); 0: open box
  uint32_t mask;
};
DUSTAGG_HD inline int64_t wrap_cell(int64_t c, int64_t per_side) {
  return per_side > 0 ? ((c % per_side) + per_side) % per_side : c;
}
DUSTAGG_HD inline void cell_of(const Vec3& x, const Cells& cl, int64_t c[3]) {
  for (int k = 0; k < 3; ++k) c[k] = wrap_cell(static_cast<int64_t>(std::floor(x[k] / cl.side)), cl.per_side);
}
DUSTAGG_HD inline uint32_t cell_hash(int64_t a, int64_t b, int64_t c, uint32_t mask) {
  uint64_t h = static_cast<uint64_t>(a) * 0x9E3779B97F4A7C15ull ^ static_cast<uint64_t>(b) * 0xC2B2AE3D27D4EB4Full ^
               static_cast<uint64_t>(c) * 0x165667B19E3779F9ull;
  h ^= h >> 29;
  return static_cast<uint32_t>(h) & mask;
}
// The distinct hash slots of the 27 cells around (and including) the cell of x, in a fixed order:
// visit(slot) once for each.
template <class Visit>
DUSTAGG_HD inline void visit_27_cells(const Vec3& x, const Cells& cl, Visit&& visit) {
  int64_t c[3];
  cell_of(x, cl, c);
  uint32_t seen[27];
  int nseen = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const uint32_t h = cell_hash(wrap_cell(c[0] + dx, cl.per_side), wrap_cell(c[1] + dy, cl.per_side),
                                     wrap_cell(c[2] + dz, cl.per_side), cl.mask);
        bool again = false;
        for (int q = 0; q < nseen; ++q) again |= seen[q] == h;
        if (again) continue;
        seen[nseen++] = h;
        visit(h);
      }
}

// Adjacency rows: row p holds (contact << 1) | side for each contact of particle p, ascending
// once sorted. The entries are 32 bits: the kernel stepper keeps contacts below 2^31.
struct Adjacency {
  int* count;
  uint32_t* adj;
  int width;
  const Pair* pair;

  DUSTAGG_HD const uint32_t* row(int q) const { return adj + static_cast<std::size_t>(q) * static_cast<std::size_t>(width); }
  // Whether i and j were bonded at t_n.
  DUSTAGG_HD bool bonded(int i, int j) const {
    const uint32_t* r = row(i);
    for (int q = 0; q < count[i]; ++q) {
      const uint32_t e = r[q];
      if (pair[e >> 1][1 - (e & 1u)] == j) return true;
    }
    return false;
  }
};

}  // namespace dustagg::stage
