#pragma once
// The CUDA backend (backend "cuda"): the step of docs/physics.md 3.1 on one GPU, written to give the
// reference stepper's bits (engine/reference_stepper.cpp is its specification): the same
// operations in the same order per particle and per contact, through the same contact law
// (ContactLaw::full, physics/ compiled for the device), loads summed per particle in ascending
// contact order (a segmented reduction over adjacency rows, no floating-point atomics), the same
// contact-table order after events, and the same re-sort schedule. docs/performance.md, "For the
// GPU backend", describes the kernels. A plain C++ header: no CUDA type leaks out of cuda/.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dustagg/engine/stepper.hpp"

namespace dustagg {

// Why no CUDA device can be used here, or "" when one can.
std::string cuda_device_problem();

class CudaStepper final : public Stepper {
 public:
  // Adjacency rows start this wide (contacts per monomer); a row that fills is grown and its
  // step's sums redone, never truncated. Equal spheres touch at most 12 others.
  static constexpr int kInitialAdjacencyWidth = 16;

  // A copy of the state of `source` (initialized or resumed: forces at the current level) on the
  // current CUDA device. adjacency_width: the rows' starting width (tests start it small to
  // exercise growth). Throws std::runtime_error when no device can be used.
  explicit CudaStepper(const Stepper& source, int adjacency_width = kInitialAdjacencyWidth);
  ~CudaStepper() override;
  CudaStepper(const CudaStepper&) = delete;
  CudaStepper& operator=(const CudaStepper&) = delete;

  std::string_view backend() const override { return "cuda"; }
  // nsteps steps on the device; the views below hold the state when this returns.
  void run(int64_t nsteps) override;
  // Periodic cell side and its rate for the coming step (moving boundaries), as System::set_box.
  void set_box(double L, double Ldot) override { host_.box.L = L; host_.box.Ldot = Ldot; }
  // The box changes between steps on the host (each step's constants carry it), the state stays on
  // the device until the last step.
  void run_with_box(int64_t nsteps, const BoxSchedule& box_at) override;

  const ContactParams& params() const override { return host_.params; }
  double dt() const override { return host_.dt; }
  const Box& box() const override { return host_.box; }
  const Particles& particles() const override { return host_.particles; }
  const ContactTable& contacts() const override { return host_.contacts; }
  double time() const override { return host_.time; }
  int64_t step_count() const override { return host_.step; }
  const ChannelEnergy& broken_books() const override { return host_.broken; }
  double created_energy() const override { return host_.created; }
  const std::vector<ChannelEnergy>& particle_books() const override { return host_.particle_books; }

  // The device's name, for the outputs ("NVIDIA H100 80GB HBM3").
  const std::string& device_name() const { return device_name_; }
  // The adjacency rows' current width, and how often a full row made a step redo its sums.
  int adjacency_width() const;
  int64_t adjacency_regrowths() const;

  struct Device;  // the device buffers (cuda_stepper.cu)

 private:
  void step_on_device();
  void download();

  // The host copy of the state: what the views show, in step with the device after each run().
  struct HostState {
    Particles particles;
    ContactTable contacts;
    std::vector<ChannelEnergy> particle_books;
    ChannelEnergy broken;
    ContactParams params;
    Box box;
    double dt = 0, time = 0, created = 0;
    int64_t step = 0;
  };
  static HostState copy_state(const Stepper& s);
  HostState host_;
  std::string device_name_;
  std::unique_ptr<Device> dev_;
};

}  // namespace dustagg
