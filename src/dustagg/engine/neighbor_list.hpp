#pragma once
// Half neighbour list (j > i, ascending) from a cell list, with a Verlet skin. It is used only to
// find new contacts (d < 2 r1): existing contacts live in the contact table and do not depend on
// it, so rebuilding never loses contact history. The per-i ascending order makes the order in
// which new contacts are created canonical: independent of when the list was last rebuilt.
#include <cstdint>
#include <span>
#include <vector>

#include "dustagg/engine/deterministic_sum.hpp"

#include "dustagg/engine/box.hpp"

namespace dustagg {

class NeighborList {
 public:
  void configure(double cutoff, double skin) { cutoff_ = cutoff; skin_ = skin; }
  // Lists of at most this many particles are built on one thread (tests lower it to exercise the
  // parallel build on small systems; the list does not depend on it).
  void set_parallel_min(std::size_t n) { parallel_min_ = n; }
  // At most this many threads build the list (the step's team on shared cores); 0: no limit.
  void set_team_limit(int threads) { team_limit_ = threads; }
  double cutoff() const { return cutoff_; }
  double skin() const { return skin_; }

  // True when a particle may have moved (or the periodic cell shrunk) enough that a pair now
  // closer than the cutoff could be missing.
  bool needs_rebuild(std::span<const Vec3> x, const Box& box) const;
  void build(std::span<const Vec3> x, const Box& box);
  void invalidate() { valid_ = false; }
  bool valid() const { return valid_; }
  // Positions at the last build (for the displacement check fused into the integrator).
  const std::vector<Vec3>& reference_positions() const { return x_ref_; }
  // needs_rebuild given the largest squared displacement since the last build (minimum image),
  // computed by the caller for the n particles.
  bool needs_rebuild_after(double max_disp2, std::size_t n, const Box& box) const;

  std::size_t begin(std::size_t i) const { return start_[i]; }
  std::size_t end(std::size_t i) const { return start_[i + 1]; }
  int32_t neighbor(std::size_t k) const { return index_[k]; }
  std::size_t pair_count() const { return index_.size(); }
  long builds() const { return builds_; }
  // Seconds of the builds spent on one thread (binning and the counting sort, on teams of fewer
  // than kBinOnTeamMinThreads), for the step's serial fraction (StepTimers::serial).
  double serial_seconds() const { return serial_seconds_; }
  // From this many threads on, the binning runs on the team (a radix sort: more work than the
  // counting sort, which one or two threads do faster); the list is the same either way.
  static constexpr int kBinOnTeamMinThreads = 3;

 private:
  void build_brute_force(std::span<const Vec3> x, const Box& box);
  void sort_by_cell_on_team(std::span<const Vec3> x, std::size_t ncells, int nparts);
  double cutoff_ = 0, skin_ = 0;
  std::size_t parallel_min_ = kParallelMin;
  int team_limit_ = 0;
  bool valid_ = false;
  long builds_ = 0;
  double serial_seconds_ = 0;
  std::vector<std::size_t> part_base_;
  std::vector<Vec3> x_ref_;
  double L_ref_ = 0;
  std::vector<uint32_t> start_;
  std::vector<int32_t> index_;
  // Build scratch, kept between builds (no allocation per build once sized).
  std::vector<uint32_t> cell_, cell_start_;
  std::vector<int32_t> members_;
  std::vector<uint32_t> key_a_, key_b_, radix_counts_;  // the radix sort's keys and per-thread counts
  std::vector<int32_t> idx_b_;
  std::vector<Vec3> sorted_x_;
  std::vector<std::vector<int32_t>> parts_;
};

}  // namespace dustagg
