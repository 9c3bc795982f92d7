#pragma once
// The full pair interaction (docs/physics.md 2.8, order of operations 2.10), composed of the normal,
// sliding, rolling, twisting and damping pieces. Inline, no virtual calls, no allocation: this is
// the body of the engine's hot loop.
#include <limits>

#include "dustagg/physics/contact_geometry.hpp"
#include "dustagg/physics/damping.hpp"
#include "dustagg/physics/jkr.hpp"
#include "dustagg/physics/material.hpp"
#include "dustagg/physics/rolling.hpp"
#include "dustagg/physics/sliding.hpp"
#include "dustagg/physics/twisting.hpp"

namespace dustagg {

// Contact-law coefficients in code units. Thresholds set to infinity switch a friction off.
struct ContactParams {
  double r1 = 0, R = 0, I1 = 0;
  double k_s = 0, k_r = 0, k_t = 0;
  double xi_s_crit = 0, xi_crit = 0, phi_crit = 0;
  double delta_break = -1.0;  // contact breaks below this overlap (delta_c units); -inf disables
  double damping = 0.0;       // k_n of the relaxation damping; 0 in collisions
  // How an inelastic slip is booked (docs/physics-choices.md). Work: the friction work k x_c
  // (|x| - x_c), which is what the velocity-Verlet motion loses against the capped spring force;
  // the books then close to O(dt^2). Potential: the exact drop of the spring energy (docs/physics.md
  // A9), which books an extra k (|x| - x_c)^2 / 2 per slipping step that the motion never had.
  bool slip_books_work = true;
  // Whether a contact created at delta_new > 0 books -U_n(delta_new) as dissipation (docs/physics.md
  // A31). The skipped potential is regained by the motion through the first velocity-Verlet kick,
  // so booking it double counts on average; off by default. E_create is recorded either way.
  bool creation_books_potential = false;

  static ContactParams from(const MaterialConstants& c) {
    ContactParams p;
    p.r1 = c.r1; p.R = c.R; p.I1 = c.I1;
    p.k_s = c.k_s; p.k_r = c.k_r; p.k_t = c.k_t;
    p.xi_s_crit = c.xi_s_crit; p.xi_crit = c.xi_crit; p.phi_crit = c.phi_crit;
    return p;
  }
  ContactParams& without_friction() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    xi_s_crit = xi_crit = phi_crit = inf;
    return *this;
  }
  ContactParams& without_breaking() {
    delta_break = -std::numeric_limits<double>::infinity();
    return *this;
  }
};

// What a contact needs from its two particles at this step.
struct ContactKinematics {
  Vec3 r12;          // x1 - x2, minimum image
  Vec3 dw_old;       // omega1 - omega2 at t_n
  Vec3 dw_pred;      // predicted omega1 - omega2 at t_{n+1}
  Vec3 v_rel_half;   // v1 - v2 (image velocity included) at t_{n+1/2}, for damping
};

struct ContactLoad {
  Vec3 force1;   // force on 1; on 2 it is -force1
  Vec3 torque1;  // torque on 1
  Vec3 torque2;  // torque on 2
};

// Stored elastic energies of a contact, per channel (normal in the paper's zero point).
DUSTAGG_HD inline ChannelEnergy contact_energy(const ContactParams& p, const ContactState& s, const ContactGeometry& g) {
  const Vec3 w = sliding::w_vector(s.n1, s.n2, p.r1);
  ChannelEnergy e;
  e.normal = jkr::energy(g.delta);
  e.slide = sliding::energy(p.k_s, sliding::displacement(w, g.nc));
  e.roll = rolling::energy(p.k_r, rolling::displacement(s.n1, s.n2, p.R));
  e.twist = twisting::energy(p.k_t, s.phi);
  return e;
}

// The contact law of Wada et al. (2007) (docs/physics.md 2.5-2.8, order of operations 2.10) as one type
// with two paths over the same terms, as HOOMD-blue's pair loops are templated on their evaluator:
//   fast: a contact within its elastic limits (most of them, most steps) gets elastic() and
//         add_velocity_terms(), which the engine runs over blocks of contacts in loops the
//         compiler vectorises (engine/contact_pass.cpp);
//   full: any contact (one beyond a limit needs it): the inelastic corrections of the pointers and
//         the twist, then the very same elastic() and add_velocity_terms().
// A term belongs in elastic() or add_velocity_terms() (or in the corrections, which only the full
// path needs), so that it reaches every contact on either path. The engine's contact pass is
// templated on the law type; tests/physics/test_reference_stepper.cpp checks every contact's load
// from the engine against full() on the same state, bit for bit, so a term added to one path only
// fails there.
struct WadaContactLaw {
  // The elastic loads from the pointers, normal and twist angle: sliding force and torques
  // (sliding::load, with the division by d as a product with inv_d), rolling torque
  // (rolling::torque1), twisting torque (twisting::torque1) and the JKR force fn. Straight-line
  // code, vectorised by the engine.
  [[gnu::always_inline]] DUSTAGG_HD static ContactLoad elastic(const ContactParams& p, const Vec3& nc, double inv_d, double fn,
                                                    const Vec3& n1, const Vec3& n2, const Vec3& w, const Vec3& zeta,
                                                    double phi) {
    const Vec3 f_s = (p.k_s * dot(w, nc) * inv_d) * zeta;
    const double ksr = p.k_s * p.r1;
    const Vec3 mr = rolling::torque1(p.k_r, p.R, n1, n2);
    const Vec3 mt = twisting::torque1(p.k_t, phi, nc);
    return {fn * nc + f_s, (-ksr) * cross(n1, zeta) + mr + mt, ksr * cross(n2, zeta) - mr - mt};
  }

  // The JKR normal force F_n(delta) (docs/physics.md 2.1; positive repulsive): the fn that
  // elastic() and full() take (the engine computes it for a block of lanes at a time with the same
  // table, engine/lane_jkr.hpp).
  DUSTAGG_HD static double normal_force(double delta) { return jkr::force_of_sqrt_alpha(jkr::sqrt_alpha_of_delta(delta)); }
  // The centre distance beyond which a contact breaks (overlap below delta_break, docs/physics.md
  // 2.2), and the test itself.
  DUSTAGG_HD static double break_distance(const ContactParams& p) { return 2 * p.r1 - p.delta_break; }
  DUSTAGG_HD static bool breaks(const ContactParams& p, double d) { return d > break_distance(p); }

  // Whether a contact needs the full path this step: its sliding or rolling displacement or its
  // (advanced) twist angle beyond the threshold (docs/physics.md 2.5-2.7).
  [[gnu::always_inline]] DUSTAGG_HD static bool beyond_elastic(const ContactParams& p, const Vec3& zeta, const Vec3& xi, double phi) {
    return (norm2(zeta) > p.xi_s_crit * p.xi_s_crit) | (norm2(xi) > p.xi_crit * p.xi_crit) | (std::abs(phi) > p.phi_crit);
  }

  // Whether add_velocity_terms() does anything with these coefficients: the engine then gathers
  // the relative velocities of all contacts (kDamping below), else of none.
  DUSTAGG_HD static bool has_velocity_terms(const ContactParams& p) { return p.damping > 0; }

  // The terms that depend on the relative velocity (v_rel_half: v1 - v2 at t_{n+1/2}, image
  // velocity included): the relaxation damping of docs/physics.md 4, with its dissipation booked.
  // kDamping: whether p.damping may be nonzero (v_rel_half is read only then).
  template <bool kDamping>
  [[gnu::always_inline]] DUSTAGG_HD static void add_velocity_terms(const ContactParams& p, const Vec3& v_rel_half, const Vec3& nc,
                                                        double dt, ContactLoad& load, ChannelEnergy& dissipated) {
    if constexpr (kDamping) {
      if (p.damping > 0) {
        const damping::Result dr = damping::normal(p.damping, v_rel_half, nc);
        load.force1 += dr.force1;
        dissipated.damp += dr.power * dt;
      }
    }
  }

  // One live contact on the full path: inelastic corrections, twist update, then elastic() and
  // add_velocity_terms(), given the JKR normal force fn = F_n(g.delta) (the engine computes it for
  // a block of contacts at a time) and inv_d = 1/g.d. s.n1, s.n2 must already be rotated to
  // t_{n+1}. Adds exact dissipation to `dissipated`.
  template <bool kDamping>
  [[gnu::always_inline]] DUSTAGG_HD static ContactLoad full(const ContactParams& p, const ContactGeometry& g, double inv_d, double fn,
                                                 const ContactKinematics& k, double dt, ContactState& s,
                                                 ChannelEnergy& dissipated) {
    Vec3 w = sliding::w_vector(s.n1, s.n2, p.r1);
    Vec3 zeta = sliding::displacement(w, g.nc);
    Vec3 xi = rolling::displacement(s.n1, s.n2, p.R);

    // Energy released by a slip from |x| to x_c, per the booking choice of ContactParams. The small
    // change a correction causes in the other channel is always booked exactly, to that channel.
    auto released = [&](double kk, double x, double xc, double u_before, double u_after) {
      return p.slip_books_work ? kk * xc * (x - xc) : u_before - u_after;
    };
    const double zeta2 = norm2(zeta);
    if (zeta2 > p.xi_s_crit * p.xi_s_crit) [[unlikely]] {
      const double us0 = sliding::energy(p.k_s, zeta), ur0 = rolling::energy(p.k_r, xi);
      const double zn = std::sqrt(zeta2);
      sliding::correct(s.n1, s.n2, zeta, zn, p.xi_s_crit, p.r1);
      w = sliding::w_vector(s.n1, s.n2, p.r1);
      zeta = sliding::displacement(w, g.nc);
      xi = rolling::displacement(s.n1, s.n2, p.R);
      dissipated.slide += released(p.k_s, zn, p.xi_s_crit, us0, sliding::energy(p.k_s, zeta));
      dissipated.roll += ur0 - rolling::energy(p.k_r, xi);
    }
    const double xi2 = norm2(xi);
    if (xi2 > p.xi_crit * p.xi_crit) [[unlikely]] {
      const double us0 = sliding::energy(p.k_s, zeta), ur0 = rolling::energy(p.k_r, xi);
      const double xn = std::sqrt(xi2);
      rolling::correct(s.n1, s.n2, xi, xn, p.xi_crit, p.r1);
      w = sliding::w_vector(s.n1, s.n2, p.r1);
      zeta = sliding::displacement(w, g.nc);
      xi = rolling::displacement(s.n1, s.n2, p.R);
      dissipated.roll += released(p.k_r, xn, p.xi_crit, ur0, rolling::energy(p.k_r, xi));
      dissipated.slide += us0 - sliding::energy(p.k_s, zeta);
    }

    s.phi = twisting::advance(s.phi, dt, k.dw_old, s.nc_prev, k.dw_pred, g.nc);
    const double phi_abs = std::abs(s.phi);
    if (phi_abs > p.phi_crit) [[unlikely]] {
      const double twist_drop = twisting::clamp(s.phi, p.k_t, p.phi_crit);
      if (twist_drop > 0) dissipated.twist += p.slip_books_work ? p.k_t * p.phi_crit * (phi_abs - p.phi_crit) : twist_drop;
    }
    s.nc_prev = g.nc;

    ContactLoad out = elastic(p, g.nc, inv_d, fn, s.n1, s.n2, w, zeta, s.phi);
    add_velocity_terms<kDamping>(p, k.v_rel_half, g.nc, dt, out, dissipated);
    return out;
  }
};

// The law the engine runs (a variant is another type with the same members).
using ContactLaw = WadaContactLaw;

// One contact through the full path of the law, with the JKR force from its overlap.
DUSTAGG_HD inline ContactLoad evaluate_contact(const ContactParams& p, const ContactGeometry& g, const ContactKinematics& k,
                                    double dt, ContactState& s, ChannelEnergy& dissipated) {
  return ContactLaw::full<true>(p, g, 1.0 / g.d, ContactLaw::normal_force(g.delta), k, dt, s, dissipated);
}

}  // namespace dustagg
