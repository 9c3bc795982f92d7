#pragma once
// The simulation: particles, contacts, box, and the velocity-Verlet step of docs/physics.md 3.1 with
// contact breaking/creation and the contact law of Section 2. Knows nothing of files or the CLI.
#include <cstdint>
#include <vector>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/deterministic_sum.hpp"
#include "dustagg/engine/contact_table.hpp"
#include "dustagg/engine/first_touch.hpp"
#include "dustagg/engine/observables.hpp"
#include "dustagg/engine/neighbor_list.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/engine/step_stages.hpp"
#include "dustagg/engine/stepper.hpp"
#include "dustagg/engine/team_governor.hpp"
#include "dustagg/engine/timers.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

// The CPU engine (backend "cpu"): the step of docs/physics.md 3.1 on a team of OpenMP threads,
// vectorised over blocks of contacts; bit for bit the reference stepper's results for any team.
class System final : public Stepper {
 public:
  System() = default;
  System(const ContactParams& params, double dt, const Box& box = {});

  // Mutable access may move particles behind the near list's travel bound: it is rebuilt at the
  // next step (cheap next to a run; the const accessor does not).
  Particles& particles() { near_valid_ = false; return particles_; }
  const Particles& particles() const override { return particles_; }
  ContactTable& contacts() { return contacts_; }
  const ContactTable& contacts() const override { return contacts_; }
  const ContactParams& params() const override { return params_; }
  ContactParams& params() { return params_; }
  const Box& box() const override { return box_; }
  double dt() const override { return dt_; }
  void set_dt(double dt) { dt_ = dt; }
  double time() const override { return time_; }
  int64_t step_count() const override { return step_; }
  const StepTimers& timers() const { return timers_; }
  StepTimers step_timers() const override { return timers_; }
  StepTimers& timers() { return timers_; }
  const NeighborList& neighbors() const { return neighbors_; }
  // How run() sizes its team between steps on shared cores (engine/team_governor.hpp); tests
  // force schedules on it.
  TeamGovernor& team_governor() { return governor_; }

  // Systems of at most this many particles step on one thread (kParallelMin by default). Results do
  // not depend on it; tests lower it so that small systems exercise the multi-threaded paths.
  void set_parallel_min(std::size_t n) { parallel_min_ = n; neighbors_.set_parallel_min(n); }
  // The near list's skin (code units; default 0.2 r1): how far particles may move between the
  // near list's rebuilds. Results do not depend on it (tests vary it); 0 rebuilds it every step.
  void set_near_skin(double skin) { near_skin_ = skin; near_valid_ = false; }

  // Periodic cell side and its rate for the coming step (moving boundaries).
  void set_box(double L, double Ldot) override;

  // Creates contacts for all touching pairs not yet in contact and evaluates the forces at the
  // current time level (no motion). Call once after building the state, and after edits.
  void initialize();
  // Prepares a state read from a checkpoint to continue: forces are already at the current level.
  void resume();
  void step();
  // nsteps steps, the same as step() nsteps times (bit for bit) but with each step's corrector
  // fused into the next step's predictor: prefer it wherever nothing has to happen between steps.
  void run(int64_t nsteps) override;
  std::string_view backend() const override { return "cpu"; }

  EnergyBooks energy() const { return energy_books(*this); }
  // Books of contacts already broken (their energies live on here) and of creation.
  const ChannelEnergy& broken_books() const override { return broken_dissipated_; }
  double created_energy() const override { return created_; }
  // Per-monomer share (half each) of the books of broken contacts and of contact creation; with
  // the live contacts' books this gives each monomer's cumulative dissipation (docs/physics.md 2.9).
  const std::vector<ChannelEnergy>& particle_books() const override { return particle_books_; }
  std::vector<ChannelEnergy>& particle_books() { return particle_books_; }
  std::vector<ChannelEnergy> particle_dissipation() const { return monomer_dissipation(*this); }
  Vec3 total_momentum() const;
  Vec3 total_angular_momentum() const;
  // Virial pressure (docs/physics.md 6.4) for a periodic cell; code units F_c / delta_c^2.
  double virial_pressure() const { return dustagg::virial_pressure(*this); }
  // The force and torques of contact c at the current state (step() does not keep them per
  // contact: they go straight into the particles' sums, and storing them would cost 72 B a contact).
  ContactLoad current_load(std::size_t c) const { return dustagg::current_load(*this, c); }

  // For the tests of the contact law: while on, every step records the load of each contact, as
  // ReferenceStepper::last_loads() does (the pass does not keep them otherwise).
  void record_loads(bool on) { record_loads_ = on; recorded_loads_.clear(); }
  const std::vector<ContactLoad>& recorded_loads() const { return recorded_loads_; }

  // For checkpoints: restores the books and the clock exactly.
  void restore_clock(double time, int64_t step) { time_ = time; step_ = step; }
  void restore_books(const ChannelEnergy& broken, double created) { broken_dissipated_ = broken; created_ = created; }
  void restore_box(const Box& b) { box_ = b; neighbors_.invalidate(); clear_shifts_if_open(); }

  // Adjacency: the contacts of each particle, entries (contact << 1) | side, sorted by contact
  // index (the order in which its loads are summed). Fixed-width rows, kept up to date in O(1) per
  // created or broken contact; rebuilt from the table by initialize(), resume() and this call.
  void rebuild_adjacency();
  std::size_t adjacency_begin(std::size_t i) const { return i * adj_width_; }
  std::size_t adjacency_end(std::size_t i) const { return i * adj_width_ + adj_count_[i]; }
  uint32_t adjacency_entry(std::size_t k) const { return adj_[k]; }  // (contact << 1) | side

  // Permutes the contact table into ascending order of its first particle (then the second), for
  // memory locality; contact state and books travel with their contacts. Deterministic: a pure
  // function of the table. Rebuilds the adjacency. The particles are not touched (their order is
  // the callers'; see engine/spatial_sort.hpp to sort them before a System is made).
  void sort_contacts();
  bool contacts_sorted() const;
  // step() restores that order every this many steps (when it was lost).
  static constexpr int64_t kContactSortInterval = stage::kContactSortInterval;

  // Counters of the current run, for the bench and its timing breakdown.
  struct Counters {
    int64_t contacts_made = 0, contacts_broken = 0, event_steps = 0, adjacency_rebuilds = 0, near_builds = 0;
  };
  const Counters& counters() const { return counters_; }

 private:
  struct Candidate {
    int32_t i, j;
    uint32_t entry;  // index in the neighbour list, for its bonded flag
    Vec3 r12;
    ImageShift s;
  };
  struct BorderLoad {
    uint32_t contact;
    ContactLoad load;
  };
  // Per-thread scratch; aligned to keep threads off each other's cache lines.
  struct alignas(64) ThreadScratch {
    std::vector<uint32_t> broken;       // contacts that broke, ascending
    std::vector<Candidate> found;       // new contacts, canonical order
    std::vector<uint32_t> border;       // particles whose contacts span two threads' ranges
    std::vector<BorderLoad> border_loads;  // loads of the contacts of those, ascending
    double max_disp2 = 0;
    double max_speed2 = 0;  // largest |v^{n+1/2}|^2 of the part's particles this step
    double busy = 0;        // seconds this step's contact pass took this part
  };
  // Measurements for the parts' shares of the contact table (balance_parts).
  struct Balance {
    int64_t steps = 0;
    std::vector<double> busy, contacts;
  };
  static constexpr int64_t kBalanceSteps = 50;
  // A neighbour-list pair that may touch before the near list is next rebuilt (see build_near).
  struct NearPair {
    int32_t i, j;    // i < j, the list's row and neighbour
    uint32_t entry;  // index in the neighbour list
  };

  // The team a step may use: its threads (one for small systems), then as the governor allows.
  int full_team() const;
  int team_size() const;
  int govern_team();
  void clear_shifts_if_open();
  void prepare_scratch(int nth);
  // The particles' parts of this step, or equal parts of the team where the step has none for the
  // particles there are now: what the per-particle arrays are first written by (first_touch.hpp).
  std::vector<std::size_t> particle_parts() const;
  // The particle and contact arrays were written by one thread (a reader, a builder, the events):
  // moved into memory that the parts of this partition write first (first_touch.hpp).
  void place_on_team(int nparts);
  void place_contacts_on_team(int nparts);
  template <bool kCorrectFirst>
  void predict(int nth);
  void mark_border(std::size_t lo, std::size_t hi, int nt, ThreadScratch& scratch);
  void update_neighbors(int nth);
  void contact_phase(double dt_twist, int nth);
  template <class Law, bool kPeriodic, bool kDamping>
  void evaluate_range(std::size_t lo, std::size_t hi, double dt_twist, ThreadScratch& scratch);
  void scan_range(std::size_t lo, std::size_t hi, ThreadScratch& scratch) const;
  void sum_border_loads(int nth);
  void balance_parts(int nparts);
  void apply_events(double dt_twist, int nth);
  void correct(bool correct_velocities, int nth);
  void mark_bonded();
  void build_near();
  void update_near(bool list_rebuilt, int nparts);
  void unbond(int32_t i, int32_t j);
  static constexpr std::size_t kNoEntry = static_cast<std::size_t>(-1);
  std::size_t list_entry(int32_t i, int32_t j) const;
  void adjacency_append(int32_t particle, uint32_t entry);
  void adjacency_erase(int32_t particle, uint32_t entry);
  void adjacency_renumber(int32_t particle, uint32_t from, uint32_t to);
  void remove_contact(std::size_t c);
  ContactLoad evaluate_new(const Candidate& cand, double dt_twist, ContactState& s, ChannelEnergy& dis) const;
  void add_load(std::size_t i, std::size_t j, const ContactLoad& l);

  ContactParams params_;
  double dt_ = 0.1;
  Box box_;
  Particles particles_;
  ContactTable contacts_;
  NeighborList neighbors_;
  TeamGovernor governor_;
  int governed_team_ = 0;  // the governor's team for the current step; 0: the full team
  // engine_threads() as the last govern_team read it: a grant arriving mid-step (a signal) is
  // taken at the next step, so that every phase of a step sees one partition.
  int threads_now_ = 0;
  StepTimers timers_;
  Counters counters_;
  double time_ = 0;
  int64_t step_ = 0;
  ChannelEnergy broken_dissipated_;
  double created_ = 0;
  std::vector<ChannelEnergy> particle_books_;
  bool record_loads_ = false;
  std::vector<ContactLoad> recorded_loads_;

  // Per-step state. During a step particles_.v holds the half-step velocity v^{n+1/2} and
  // particles_.force accumulates F^{n+1}; torque_new_ accumulates M^{n+1} (M^n, in
  // particles_.torque, is needed until the correction). The predicted spin w^n + dt M^n / I1 is
  // recomputed where needed rather than stored.
  std::size_t parallel_min_ = kParallelMin;
  FirstTouchVector<Vec3> torque_new_;
  // The step's arrays that only the engine sees are placed by the parts that use them
  // (engine/first_touch.hpp), as are the particle and contact arrays (place_on_team);
  // torque_new_ trades places with particles_.torque at every step.
  std::size_t placed_contact_capacity_ = 0;  // the contact arrays' capacity when last placed
  FirstTouchVector<uint8_t> border_;  // 1: the particle's contacts span two threads' contact ranges
  int border_parts_ = 0;  // team size for which border_ and the scratch border lists hold; 0: stale
  static constexpr uint32_t kNoSlot = 0xFFFFFFFFu;
  std::vector<uint32_t> border_slot_;  // per contact: its index in the merged border loads, or kNoSlot
  std::vector<BorderLoad> border_all_;       // the parts' border loads, merged in part order
  std::vector<std::size_t> border_offsets_;  // where each part's begin in border_all_
  std::vector<std::size_t> contact_bounds_;  // this step's partition of the contacts among threads
  std::vector<std::size_t> particle_bounds_;  // the particles' partition, following the contacts'
  std::vector<double> split_;  // the parts' bounds as fractions of the table; empty: equal shares
  Balance balance_;
  std::vector<ThreadScratch> scratch_;
  // Adjacency rows of adj_width_ entries; adj_count_[i] of them used.
  std::size_t adj_width_ = 0;
  FirstTouchVector<uint16_t> adj_count_;
  FirstTouchVector<uint32_t> adj_;
  // Per neighbour-list entry: kBonded when that pair is in the contact table (only the others can
  // touch anew), kNear when it is in near_. Recomputed at every list build, updated with every
  // created or broken contact.
  static constexpr uint8_t kBonded = 1, kNear = 2;
  FirstTouchVector<uint8_t> bonded_;
  // The unbonded pairs of the neighbour list within touching + near_skin_ at the near list's build,
  // plus the pairs unbonded since: the only ones that can touch until travel (a bound on how far
  // any particle has moved since) reaches half the skin. The per-step search for new contacts
  // scans these instead of the whole list (whose skin is set for rebuild cost, not scan cost).
  std::vector<NearPair> near_;
  std::vector<std::vector<NearPair>> near_parts_;  // build_near's per-part scratch
  double near_skin_ = 0;
  double near_travel_ = 0;
  double near_L_ = 0;
  bool near_valid_ = false;
};

}  // namespace dustagg
