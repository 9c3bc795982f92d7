#include "dustagg/engine/system.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>

#include "dustagg/engine/deterministic_sum.hpp"

namespace dustagg {

namespace {
// Contacts are made at touching, with a tolerance so that exactly touching bonds of a BCCA
// (d = 2 r1 up to round-off) count as in contact (PHYSICS.md 2.2).
constexpr double kTouchTolerance = 1e-10;
}  // namespace

System::System(const ContactParams& params, double dt, const Box& box) : params_(params), dt_(dt), box_(box) {
  // The list only has to find pairs closer than 2 r1; the skin trades rebuilds against list size.
  neighbors_.configure(2 * params_.r1, 0.1 * params_.r1);
}

void System::set_box(double L, double Ldot) {
  box_.L = L;
  box_.Ldot = Ldot;
}

ContactKinematics System::kinematics(std::size_t i, std::size_t j, const Vec3& r12, const ImageShift& s) const {
  ContactKinematics k;
  k.r12 = r12;
  k.dw_old = particles_.omega[i] - particles_.omega[j];
  k.dw_pred = omega_pred_[i] - omega_pred_[j];
  k.v_rel_half = v_half_[i] - v_half_[j];
  if (box_.periodic) k.v_rel_half -= box_.Ldot * Vec3(s[0], s[1], s[2]);
  return k;
}

void System::predict() {
  ScopedTimer t(timers_.integration);
  const std::size_t n = particles_.size();
  const double dt = dt_, inv_I = 1.0 / params_.I1;
  Vec3* x = particles_.x.data();
  const Vec3* v = particles_.v.data();
  const Vec3* w = particles_.omega.data();
  const Vec3* f = particles_.force.data();
  const Vec3* m = particles_.torque.data();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    v_half_[i] = v[i] + (0.5 * dt) * f[i];
    x[i] += dt * v_half_[i];
    rotation_[i] = rotation_matrix(dt * w[i] + (0.5 * dt * dt * inv_I) * m[i]);
    omega_pred_[i] = w[i] + (dt * inv_I) * m[i];
  }
}

void System::wrap_periodic() {
  if (!box_.periodic) return;
  const std::size_t n = particles_.size();
  const double L = box_.L, Ldot = box_.Ldot;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3& p = particles_.x[i];
    for (int k = 0; k < 3; ++k) {
      const double s = std::floor(p[k] / L);
      if (s != 0.0) {
        p[k] -= s * L;
        particles_.v[i][k] -= s * Ldot;
        v_half_[i][k] -= s * Ldot;
      }
    }
  }
}

void System::update_neighbors() {
  ScopedTimer t(timers_.neighbor);
  if (neighbors_.needs_rebuild(particles_.x, box_)) neighbors_.build(particles_.x, box_);
}

// Rotates the pointers, breaks over-stretched contacts and evaluates the rest.
bool System::evaluate_contacts(double dt_twist) {
  const std::size_t nc = contacts_.size();
  broken_.assign(nc, 0);
  int any_broken = 0;
  const double break_d = 2 * params_.r1 - params_.delta_break;
#pragma omp parallel for schedule(static) reduction(| : any_broken) if (nc > kParallelMin)
  for (std::size_t c = 0; c < nc; ++c) {
    const auto [i, j] = contacts_.pair[c];
    ContactState& s = contacts_.state[c];
    s.n1 = normalized(rotation_[i] * s.n1);
    s.n2 = normalized(rotation_[j] * s.n2);
    ImageShift sh;
    const Vec3 r12 = box_.minimum_image(particles_.x[i], particles_.x[j], sh);
    contacts_.shift[c] = sh;
    const ContactGeometry g = contact_geometry(r12, params_.r1);
    if (g.d > break_d) {
      // Energies stored at the moment of breaking go to their own channels (PHYSICS.md 2.9, A10).
      contacts_.dissipated[c] += contact_energy(params_, s, g);
      contacts_.load[c] = ContactLoad{};
      broken_[c] = 1;
      any_broken = 1;
      continue;
    }
    contacts_.load[c] = evaluate_contact(params_, g, kinematics(i, j, r12, sh), dt_twist, s, contacts_.dissipated[c]);
  }
  return any_broken != 0;
}

bool System::in_contact(std::size_t i, int32_t j) const {
  for (std::size_t k = adj_start_[i]; k < adj_start_[i + 1]; ++k) {
    const uint32_t e = adj_[k];
    const auto& p = contacts_.pair[e >> 1];
    if (p[(e & 1u) ^ 1u] == j) return true;
  }
  return false;
}

// New contacts for touching pairs, in the canonical (i ascending, j ascending) order.
std::size_t System::create_contacts(double dt_twist) {
  const std::size_t n = particles_.size();
  const double touch2 = 4 * params_.r1 * params_.r1 * (1 + kTouchTolerance);
  struct Candidate { int32_t i, j; Vec3 r12; ImageShift s; };
  std::vector<std::vector<Candidate>> found;
#pragma omp parallel if (n > kParallelMin)
  {
    const int nth = omp_get_num_threads(), tid = omp_get_thread_num();
#pragma omp single
    found.resize(static_cast<std::size_t>(nth));
    // Contiguous ranges in thread order: concatenation reproduces the serial order.
    const std::size_t lo = n * static_cast<std::size_t>(tid) / nth, hi = n * static_cast<std::size_t>(tid + 1) / nth;
    auto& mine = found[static_cast<std::size_t>(tid)];
    for (std::size_t i = lo; i < hi; ++i)
      for (std::size_t k = neighbors_.begin(i); k < neighbors_.end(i); ++k) {
        const int32_t j = neighbors_.neighbor(k);
        ImageShift s;
        const Vec3 r = box_.minimum_image(particles_.x[i], particles_.x[j], s);
        if (norm2(r) <= touch2 && !in_contact(i, j)) mine.push_back({static_cast<int32_t>(i), j, r, s});
      }
  }
  std::size_t added = 0;
  for (const auto& list : found)
    for (const Candidate& cand : list) {
      const ContactGeometry g = contact_geometry(cand.r12, params_.r1);
      ContactState s = new_contact_state(g.nc);
      // A contact made inside a step starts at delta > 0; what the potential skipped is E_create
      // (PHYSICS.md 2.9, A31), booked as dissipation only if asked (see ContactParams).
      const double u0 = jkr::energy(g.delta);
      created_ -= u0;
      if (params_.creation_books_potential) {
        broken_dissipated_.normal -= u0;
        particle_books_[cand.i].normal -= 0.5 * u0;
        particle_books_[cand.j].normal -= 0.5 * u0;
      }
      ChannelEnergy dis;
      const ContactLoad load = evaluate_contact(params_, g, kinematics(cand.i, cand.j, cand.r12, cand.s), dt_twist, s, dis);
      contacts_.add(cand.i, cand.j, s, cand.s);
      contacts_.load.back() = load;
      contacts_.dissipated.back() = dis;
      broken_.push_back(0);
      ++added;
    }
  return added;
}

void System::remove_broken() {
  std::size_t out = 0;
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (broken_[c]) {
      broken_dissipated_ += contacts_.dissipated[c];
      const ChannelEnergy half = contacts_.dissipated[c].scaled(0.5);
      particle_books_[contacts_.pair[c][0]] += half;
      particle_books_[contacts_.pair[c][1]] += half;
      continue;
    }
    if (out != c) {
      contacts_.pair[out] = contacts_.pair[c];
      contacts_.state[out] = contacts_.state[c];
      contacts_.shift[out] = contacts_.shift[c];
      contacts_.dissipated[out] = contacts_.dissipated[c];
      contacts_.load[out] = contacts_.load[c];
    }
    ++out;
  }
  contacts_.pair.resize(out); contacts_.state.resize(out); contacts_.shift.resize(out);
  contacts_.dissipated.resize(out); contacts_.load.resize(out);
}

void System::rebuild_adjacency() {
  const std::size_t n = particles_.size(), nc = contacts_.size();
  adj_start_.assign(n + 1, 0);
  for (const auto& p : contacts_.pair) { ++adj_start_[p[0] + 1]; ++adj_start_[p[1] + 1]; }
  for (std::size_t i = 0; i < n; ++i) adj_start_[i + 1] += adj_start_[i];
  adj_.resize(2 * nc);
  std::vector<std::size_t> fill(adj_start_.begin(), adj_start_.end() - 1);
  for (std::size_t c = 0; c < nc; ++c) {
    adj_[fill[contacts_.pair[c][0]]++] = static_cast<uint32_t>(c << 1);
    adj_[fill[contacts_.pair[c][1]]++] = static_cast<uint32_t>((c << 1) | 1u);
  }
  adjacency_valid_ = true;
}

// Sums the contact loads per particle in a fixed order (thread-count independent) and applies the
// velocity-Verlet correction.
void System::gather_and_correct(bool correct_velocities) {
  ScopedTimer t(timers_.integration);
  const std::size_t n = particles_.size();
  const double half_dt = 0.5 * dt_, inv_I = 1.0 / params_.I1;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f, m;
    for (std::size_t k = adj_start_[i]; k < adj_start_[i + 1]; ++k) {
      const uint32_t e = adj_[k];
      const ContactLoad& l = contacts_.load[e >> 1];
      if (e & 1u) { f -= l.force1; m += l.torque2; }
      else { f += l.force1; m += l.torque1; }
    }
    if (correct_velocities) {
      particles_.v[i] = v_half_[i] + half_dt * f;
      particles_.omega[i] += (half_dt * inv_I) * (particles_.torque[i] + m);
    }
    particles_.force[i] = f;
    particles_.torque[i] = m;
  }
}

void System::initialize() {
  const std::size_t n = particles_.size();
  particle_books_.resize(n);
  rotation_.assign(n, Mat3{});
  omega_pred_ = particles_.omega;
  v_half_ = particles_.v;
  neighbors_.invalidate();
  update_neighbors();
  rebuild_adjacency();
  {
    ScopedTimer t(timers_.contacts);
    const bool broke = evaluate_contacts(0.0);
    const std::size_t made = create_contacts(0.0);
    if (broke) remove_broken();
    if (broke || made) rebuild_adjacency();
  }
  gather_and_correct(false);
}

void System::resume() {
  const std::size_t n = particles_.size();
  particle_books_.resize(n);
  rotation_.assign(n, Mat3{});
  omega_pred_.assign(n, Vec3{});
  v_half_.assign(n, Vec3{});
  neighbors_.invalidate();
  rebuild_adjacency();
}

void System::step() {
  const std::size_t n = particles_.size();
  if (rotation_.size() != n) throw std::logic_error("System::step before initialize");
  predict();
  wrap_periodic();
  update_neighbors();
  {
    ScopedTimer t(timers_.contacts);
    const bool broke = evaluate_contacts(dt_);
    const std::size_t made = create_contacts(dt_);
    if (broke) remove_broken();
    if (broke || made) rebuild_adjacency();
  }
  gather_and_correct(true);
  ++step_;
  time_ += dt_;
}

EnergyBooks System::energy() const {
  EnergyBooks b;
  const Particles& p = particles_;
  struct Pair2 {
    double a = 0, b = 0;
    Pair2& operator+=(const Pair2& o) { a += o.a; b += o.b; return *this; }
  };
  const Pair2 k = deterministic_sum<Pair2>(p.size(), [&](std::size_t i) {
    return Pair2{0.5 * norm2(p.v[i]), 0.5 * params_.I1 * norm2(p.omega[i])};
  });
  b.kinetic_translation = k.a;
  b.kinetic_rotation = k.b;
  b.elastic = deterministic_sum<ChannelEnergy>(contacts_.size(), [&](std::size_t c) {
    const auto [i, j] = contacts_.pair[c];
    const ContactGeometry g = contact_geometry(box_.minimum_image(p.x[i], p.x[j]), params_.r1);
    return contact_energy(params_, contacts_.state[c], g);
  });
  b.dissipated = broken_dissipated_;
  b.dissipated += deterministic_sum<ChannelEnergy>(contacts_.size(), [&](std::size_t c) { return contacts_.dissipated[c]; });
  b.created = created_;
  return b;
}

std::vector<ChannelEnergy> System::particle_dissipation() const {
  std::vector<ChannelEnergy> out = particle_books_;
  out.resize(particles_.size());
  // Serial over contacts in table order: deterministic, and only called for analyses.
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const ChannelEnergy half = contacts_.dissipated[c].scaled(0.5);
    out[contacts_.pair[c][0]] += half;
    out[contacts_.pair[c][1]] += half;
  }
  return out;
}

Vec3 System::total_momentum() const {
  return deterministic_sum<Vec3>(particles_.size(), [&](std::size_t i) { return particles_.v[i]; });
}

Vec3 System::total_angular_momentum() const {
  return deterministic_sum<Vec3>(particles_.size(), [&](std::size_t i) {
    return cross(particles_.x[i], particles_.v[i]) + params_.I1 * particles_.omega[i];
  });
}

double System::virial_pressure() const {
  if (!box_.periodic) return 0.0;
  const double kin = deterministic_sum<double>(particles_.size(), [&](std::size_t i) { return norm2(particles_.v[i]); });
  const double vir = deterministic_sum<double>(contacts_.size(), [&](std::size_t c) {
    const auto [i, j] = contacts_.pair[c];
    return dot(box_.minimum_image(particles_.x[i], particles_.x[j]), contacts_.load[c].force1);
  });
  return (kin + vir) / (3 * box_.L * box_.L * box_.L);
}

}  // namespace dustagg
