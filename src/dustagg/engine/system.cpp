// The System: set-up and the step sequence (the jobs of a step live in files of their own:
// integrator.cpp, thread_partition.cpp, contact_search.cpp, contact_pass.cpp,
// contact_topology.cpp, observables.cpp; ARCHITECTURE.md).
#include "dustagg/engine/system.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>

#include "dustagg/engine/parts.hpp"
#include "dustagg/engine/thread_budget.hpp"

namespace dustagg {

using engine_parts::on_parts;

System::System(const ContactParams& params, double dt, const Box& box) : params_(params), dt_(dt), box_(box) {
  // The list only has to find pairs closer than 2 r1; the skin trades rebuilds against list size
  // and results do not depend on it. 0.8 r1: the bench collision at 10 m/s rebuilds 9 times in
  // 2000 steps (29 with 0.3 r1) and the longer rows cost the per-step scan less than the builds
  // saved (~5% of the step on two threads, docs/performance.md).
  neighbors_.configure(2 * params_.r1, 0.8 * params_.r1);
  // The near list's skin: rebuilt when some particle may have moved 0.1 r1 (every ~50 steps of the
  // bench collision); results do not depend on it either.
  near_skin_ = 0.2 * params_.r1;
}

void System::set_box(double L, double Ldot) {
  box_.L = L;
  box_.Ldot = Ldot;
}

// Small systems run on one thread: forking a team for a few hundred particles costs more than it
// saves (kParallelMin). The results do not depend on this choice.
int System::full_team() const {
  return particles_.size() > parallel_min_ ? (threads_now_ > 0 ? threads_now_ : engine_threads()) : 1;
}

int System::team_size() const {
  const int full = full_team();
  return governed_team_ > 0 ? std::min(governed_team_, full) : full;
}

// Only between steps: a step's predictor, contact phase and corrector must see one partition.
int System::govern_team() {
  threads_now_ = engine_threads();
  governed_team_ = governor_.team_for(step_, full_team(), static_cast<double>(particles_.size() + contacts_.size()), timers_.team);
  neighbors_.set_team_limit(governed_team_);
  const int team = team_size();
  timers_.team.largest_team = std::max(timers_.team.largest_team, team);
  timers_.team.last_team = team;
  return team;
}

// Without a periodic box no contact has an image shift; a table carried over from a periodic cell
// may still hold some. Cleared here once, so that the contact pass need not look at them.
void System::clear_shifts_if_open() {
  if (box_.periodic) return;
  std::fill(contacts_.shift.begin(), contacts_.shift.end(), ImageShift{0, 0, 0});
}

void System::initialize() {
  const std::size_t n = particles_.size();
  clear_shifts_if_open();
  particle_books_.resize(n);
  torque_new_.assign(n, Vec3{});
  const int nparts = team_size();
  prepare_scratch(nparts);  // this state's parts, which place the arrays made below
  place_on_team(nparts);
  fill_on_parts(border_, n, particle_bounds_, uint8_t{0});
  {
    ScopedTimer t(timers_.neighbor);
    neighbors_.invalidate();
    neighbors_.build(particles_.x, box_);
  }
  rebuild_adjacency();
  mark_bonded();
  build_near();
  prepare_scratch(nparts);
  on_parts(nparts, [&](int k) {
    const std::size_t lo = particle_bounds_[static_cast<std::size_t>(k)], hi = particle_bounds_[static_cast<std::size_t>(k) + 1];
    std::fill(particles_.force.begin() + static_cast<std::ptrdiff_t>(lo), particles_.force.begin() + static_cast<std::ptrdiff_t>(hi), Vec3{});
    mark_border(lo, hi, nparts, scratch_[static_cast<std::size_t>(k)]);
  });
  contact_phase(0.0, nparts);
  correct(false, nparts);
}

void System::resume() {
  const std::size_t n = particles_.size();
  clear_shifts_if_open();
  particle_books_.resize(n);
  torque_new_.assign(n, Vec3{});
  prepare_scratch(team_size());  // this state's parts, which place the arrays made below
  place_on_team(team_size());
  fill_on_parts(border_, n, particle_bounds_, uint8_t{0});
  neighbors_.invalidate();
  rebuild_adjacency();
}

void System::step() { run(1); }

// Steps of run(): predict, contacts, [correct + predict fused], contacts, ..., correct. The
// contact-order restoration between the contact phase and the corrector touches no particle data,
// so the sequence is step() repeated, bit for bit.
void System::run(int64_t nsteps) {
  if (nsteps <= 0) return;
  const std::size_t n = particles_.size();
  if (torque_new_.size() != n) throw std::logic_error("System::step before initialize");
  int nparts = govern_team();
  prepare_scratch(nparts);
  predict<false>(nparts);
  for (int64_t k = 0; k < nsteps; ++k) {
    update_neighbors(nparts);
    contact_phase(dt_, nparts);
    ++step_;
    time_ += dt_;
    // Each removal fills its hole with the last contact, and new contacts are appended, so the
    // table drifts out of particle order; its threads' ranges then share more and more particles,
    // whose loads are summed serially (sum_border_loads). Restoring the order on a fixed step
    // schedule keeps the results independent of the thread count and a resumed run identical to an
    // uninterrupted one.
    if (step_ % kContactSortInterval == 0) {
      if (!contacts_sorted()) sort_contacts();
      // Appends past the capacity moved the table into memory the event thread wrote first.
      if (contacts_.pair.capacity() != placed_contact_capacity_) place_contacts_on_team(nparts);
    }
    if (k + 1 < nsteps) {
      nparts = govern_team();
      prepare_scratch(nparts);
      predict<true>(nparts);
    } else {
      correct(true, nparts);
    }
  }
}

}  // namespace dustagg
