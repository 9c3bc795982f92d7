#pragma once
// The backend seam: what every stepper (the CPU engine, the reference stepper, a GPU backend) does
// and shows. A stepper owns a state (particles with the forces at the current time level, the
// contact table with its history and books, the box, the clock, the books of broken contacts) and
// advances it by whole steps of docs/physics.md 3.1. Every stepper is checked in the tests against
// the reference stepper (engine/reference_stepper.hpp): the same state in, the same bits out.
#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/contact_table.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/engine/timers.hpp"
#include "dustagg/physics/contact_law.hpp"

namespace dustagg {

class Stepper {
 public:
  Stepper() = default;
  Stepper(const Stepper&) = default;
  Stepper(Stepper&&) = default;
  Stepper& operator=(const Stepper&) = default;
  Stepper& operator=(Stepper&&) = default;
  virtual ~Stepper() = default;
  // "cpu", "reference", ...: recorded with the outputs.
  virtual std::string_view backend() const = 0;
  // nsteps whole steps; a backend that keeps its state elsewhere (device memory) has it back in
  // the views below when this returns.
  virtual void run(int64_t nsteps) = 0;
  // Periodic cell side and its rate for the coming steps (moving boundaries).
  virtual void set_box(double L, double Ldot) = 0;
  // The box of each of nsteps steps: box_at(k) = {L, Ldot} for the k-th of them (k = 1..nsteps).
  using BoxSchedule = std::function<std::pair<double, double>(int64_t k)>;
  // nsteps steps, the box of each set from box_at before it: set_box then run(1), nsteps times
  // (a compression). A backend that keeps its state elsewhere overrides it to bring the state
  // back only at the end.
  virtual void run_with_box(int64_t nsteps, const BoxSchedule& box_at) {
    for (int64_t k = 1; k <= nsteps; ++k) {
      const auto [L, Ldot] = box_at(k);
      set_box(L, Ldot);
      run(1);
    }
  }

  virtual const ContactParams& params() const = 0;
  virtual double dt() const = 0;
  virtual const Box& box() const = 0;
  virtual const Particles& particles() const = 0;
  virtual const ContactTable& contacts() const = 0;
  virtual double time() const = 0;
  virtual int64_t step_count() const = 0;
  // Books of contacts already broken, the creation diagnostic E_create, and each monomer's share of
  // both (docs/physics.md 2.9).
  virtual const ChannelEnergy& broken_books() const = 0;
  virtual double created_energy() const = 0;
  virtual const std::vector<ChannelEnergy>& particle_books() const = 0;
  // Where its steps' time went, for the backends that measure it (the others: zeros).
  virtual StepTimers step_timers() const { return {}; }
};

class System;

// How a driver is handed its backend: the stepper for a state built (or resumed) as a CPU System.
// Empty: the CPU engine itself (the System, moved).
using StepperFactory = std::function<std::unique_ptr<Stepper>(System&&)>;

}  // namespace dustagg
