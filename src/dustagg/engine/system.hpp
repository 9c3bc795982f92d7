#pragma once
// The simulation: particles, contacts, box, and the velocity-Verlet step of PHYSICS.md 3.1 with
// contact breaking/creation and the contact law of Section 2. Knows nothing of files or the CLI.
#include <cstdint>
#include <vector>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/contact_table.hpp"
#include "dustagg/engine/neighbor_list.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/engine/timers.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

// Energy books of PHYSICS.md 2.9, code units (F_c delta_c).
struct EnergyBooks {
  double kinetic_translation = 0, kinetic_rotation = 0;
  ChannelEnergy elastic;     // stored in live contacts (damp unused)
  ChannelEnergy dissipated;  // cumulative, per channel
  double created = 0;        // E_create diagnostic: -U_n(delta_new) summed over created contacts
  double kinetic() const { return kinetic_translation + kinetic_rotation; }
  double total() const { return kinetic() + elastic.total() + dissipated.total(); }
};

class System {
 public:
  System() = default;
  System(const ContactParams& params, double dt, const Box& box = {});

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  ContactTable& contacts() { return contacts_; }
  const ContactTable& contacts() const { return contacts_; }
  const ContactParams& params() const { return params_; }
  ContactParams& params() { return params_; }
  const Box& box() const { return box_; }
  double dt() const { return dt_; }
  void set_dt(double dt) { dt_ = dt; }
  double time() const { return time_; }
  int64_t step_count() const { return step_; }
  const StepTimers& timers() const { return timers_; }
  StepTimers& timers() { return timers_; }
  const NeighborList& neighbors() const { return neighbors_; }

  // Periodic cell side and its rate for the coming step (moving boundaries).
  void set_box(double L, double Ldot);

  // Creates contacts for all touching pairs not yet in contact and evaluates the forces at the
  // current time level (no motion). Call once after building the state, and after edits.
  void initialize();
  // Prepares a state read from a checkpoint to continue: forces are already at the current level.
  void resume();
  void step();
  void run(int64_t nsteps) { for (int64_t k = 0; k < nsteps; ++k) step(); }

  EnergyBooks energy() const;
  // Books of contacts already broken (their energies live on here) and of creation.
  const ChannelEnergy& broken_books() const { return broken_dissipated_; }
  double created_energy() const { return created_; }
  // Per-monomer share (half each) of the books of broken contacts and of contact creation; with
  // the live contacts' books this gives each monomer's cumulative dissipation (PHYSICS.md 2.9).
  const std::vector<ChannelEnergy>& particle_books() const { return particle_books_; }
  std::vector<ChannelEnergy>& particle_books() { return particle_books_; }
  std::vector<ChannelEnergy> particle_dissipation() const;
  Vec3 total_momentum() const;
  Vec3 total_angular_momentum() const;
  // Virial pressure (PHYSICS.md 6.4) for a periodic cell; code units F_c / delta_c^2.
  double virial_pressure() const;

  // For checkpoints: restores the books and the clock exactly.
  void restore_clock(double time, int64_t step) { time_ = time; step_ = step; }
  void restore_books(const ChannelEnergy& broken, double created) { broken_dissipated_ = broken; created_ = created; }
  void restore_box(const Box& b) { box_ = b; neighbors_.invalidate(); }

  // Adjacency (contacts of each particle, CSR); rebuilt whenever the contact table changes.
  void rebuild_adjacency();
  std::size_t adjacency_begin(std::size_t i) const { return adj_start_[i]; }
  std::size_t adjacency_end(std::size_t i) const { return adj_start_[i + 1]; }
  uint32_t adjacency_entry(std::size_t k) const { return adj_[k]; }  // (contact << 1) | side

 private:
  void predict();
  void wrap_periodic();
  void update_neighbors();
  bool evaluate_contacts(double dt_twist);
  std::size_t create_contacts(double dt_twist);
  void remove_broken();
  void gather_and_correct(bool correct_velocities);
  bool in_contact(std::size_t i, int32_t j) const;
  ContactKinematics kinematics(std::size_t i, std::size_t j, const Vec3& r12, const ImageShift& s) const;

  ContactParams params_;
  double dt_ = 0.1;
  Box box_;
  Particles particles_;
  ContactTable contacts_;
  NeighborList neighbors_;
  StepTimers timers_;
  double time_ = 0;
  int64_t step_ = 0;
  ChannelEnergy broken_dissipated_;
  double created_ = 0;
  std::vector<ChannelEnergy> particle_books_;

  // Per-step scratch, sized to the particle count.
  std::vector<Mat3> rotation_;
  std::vector<Vec3> omega_pred_, v_half_;
  std::vector<uint8_t> broken_;
  std::vector<std::size_t> adj_start_;
  std::vector<uint32_t> adj_;
  bool adjacency_valid_ = false;
};

}  // namespace dustagg
