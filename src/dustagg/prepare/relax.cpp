#include "dustagg/prepare/relax.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace dustagg {

RelaxOptions RelaxOptions::fast() {
  RelaxOptions o;
  o.sample_every = 50;
  o.stable_time = 1e3;
  o.min_time = 5e2;
  o.max_time = 2e4;
  o.ke_per_monomer = 1e-2;
  return o;
}

namespace {

// Solves A x = b for a symmetric positive definite 3x3 A (Cramer's rule; A is well conditioned:
// the inertia tensor of N >= 1 spheres includes N I1 on the diagonal).
Vec3 solve3(const double a[3][3], const Vec3& b) {
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  Vec3 x;
  for (int c = 0; c < 3; ++c) {
    double m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) m[r][k] = (k == c) ? b[r] : a[r][k];
    x[c] = (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])) / det;
  }
  return x;
}

// Kinetic energy per monomer of the largest component in its own centre-of-mass frame. Fragments
// that broke off keep their flight energy for ever (nothing damps free motion), so counting them
// would stop the criterion from ever being met; they are dropped at the end anyway.
double internal_kinetic_energy_per_monomer(const Stepper& sys) {
  const Particles& p = sys.particles();
  std::size_t ncomp = 0;
  const auto label = component_labels(p.size(), sys.contacts(), &ncomp);
  std::vector<std::size_t> size(ncomp, 0);
  for (std::size_t l : label) ++size[l];
  const std::size_t big = static_cast<std::size_t>(std::max_element(size.begin(), size.end()) - size.begin());
  Vec3 vsum;
  double k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (label[i] != big) continue;
    vsum += p.v[i];
    k += 0.5 * norm2(p.v[i]) + 0.5 * sys.params().I1 * norm2(p.omega[i]);
  }
  const double m = static_cast<double>(size[big]);
  return (k - 0.5 * norm2(vsum) / m) / m;
}

}  // namespace

void remove_rigid_motion(Aggregate& agg, double I1) {
  Particles& p = agg.particles;
  const std::size_t n = p.size();
  if (n == 0) return;
  const Vec3 c = center_of_mass(p);
  Vec3 vcm;
  for (const Vec3& v : p.v) vcm += v;
  vcm = vcm / static_cast<double>(n);
  for (Vec3& v : p.v) v -= vcm;
  // Angular momentum about the COM and the inertia tensor (unit masses, spheres of inertia I1).
  Vec3 L;
  double inertia[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r = p.x[i] - c;
    L += cross(r, p.v[i]) + I1 * p.omega[i];
    const double r2 = norm2(r);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) inertia[a][b] += (a == b ? r2 + I1 : 0.0) - r[a] * r[b];
  }
  const Vec3 w = solve3(inertia, L);
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] -= cross(w, p.x[i] - c);
    p.omega[i] -= w;
  }
}

RelaxReport relax_aggregate(Aggregate& agg, ContactParams params, const RelaxOptions& opt,
                            const RelaxCallback& progress, RelaxHooks* hooks) {
  if (agg.box.periodic) throw std::invalid_argument("relax_aggregate is for open aggregates");
  if (!(opt.sample_every > 0) || !(opt.dt > 0)) throw std::invalid_argument("relaxation needs positive dt and sampling");
  RelaxReport rep;
  rep.monomers_before = agg.size();
  rep.contacts_before = agg.contacts.size();
  params.damping = opt.damping;
  System state;
  if (hooks && hooks->resume) {
    state = std::move(*hooks->resume);
  } else {
    sort_for_locality(agg, params.r1);
    state = make_system(std::move(agg), params, opt.dt);
  }
  const std::unique_ptr<Stepper> stepper =
      hooks && hooks->backend ? hooks->backend(std::move(state)) : std::make_unique<System>(std::move(state));
  Stepper& sys = *stepper;
  StepTimers analysis;  // the stop criterion's checks
  auto timers = [&] {
    StepTimers t = sys.step_timers();
    t.analysis += analysis.analysis;
    return t;
  };
  const auto steps_per_sample = std::max<int64_t>(1, std::llround(opt.sample_every / opt.dt));
  RelaxCursor cur = hooks && hooks->resume ? hooks->cursor : RelaxCursor{};
  if (cur.last_count < 0) cur.last_count = static_cast<int64_t>(sys.contacts().size());
  double t = sys.time(), ke = 0;
  while (true) {
    // To the next sample (a multiple of steps_per_sample from the start), in pieces so that a
    // stop request is answered within kRelaxStopPoll steps; run() in pieces gives the same bits.
    const int64_t until = (sys.step_count() / steps_per_sample + 1) * steps_per_sample;
    while (sys.step_count() < until) {
      if (hooks && hooks->stop && hooks->stop()) {
        if (hooks->checkpoint) hooks->checkpoint(sys, cur, true);
        rep.interrupted = true;
        rep.timers = timers();
        return rep;
      }
      sys.run(std::min(kRelaxStopPoll, until - sys.step_count()));
    }
    t = sys.time();
    const auto count = static_cast<int64_t>(sys.contacts().size());
    if (count != cur.last_count) { cur.last_count = count; cur.last_change = t; }
    {
      ScopedTimer timer(analysis.analysis);
      ke = internal_kinetic_energy_per_monomer(sys);
    }
    if (progress) progress({t, static_cast<std::size_t>(count), ke, t - cur.last_change});
    // A19: constant contact count for stable_time and nearly at rest, after min_time; or the cap.
    if (t >= opt.min_time && t - cur.last_change >= opt.stable_time && ke < opt.ke_per_monomer) { rep.converged = true; break; }
    if (t >= opt.max_time) break;
    if (hooks && hooks->checkpoint) hooks->checkpoint(sys, cur, false);
  }
  rep.time = t;
  rep.ke_per_monomer = ke;
  rep.timers = timers();
  agg = extract_aggregate(sys);
  keep_largest_component(agg);
  remove_rigid_motion(agg, params.I1);
  rep.monomers_after = agg.size();
  rep.contacts_after = agg.contacts.size();
  return rep;
}

}  // namespace dustagg
