#pragma once
// Options shared by subcommands: the material choice, thread count, and number checks.
#include <CLI/CLI.hpp>
#include <atomic>
#include <string>

#include "dustagg/physics/material.hpp"
#include "dustagg/tasks/console.hpp"  // report_interrupted, timing_breakdown

namespace dustagg::cli {

struct MaterialChoice {
  std::string preset = "ice";
  std::string file;
  void add_to(CLI::App& cmd);
  Material resolve() const;
};

// Throws InputError naming the option when x is not finite (CLI11 lets "nan" through).
void require_finite(double x, const std::string& option);
void require_positive(double x, const std::string& option);
// A time step in t_c: positive and in [1e-6, 1], so that a mistyped value neither runs for ever
// nor steps past the contact oscillation (docs/physics.md 3.1).
void require_time_step(double dt, const std::string& option);
void set_threads(int threads);
// Turns SIGINT and SIGTERM into a request to stop: long runs poll it, write a checkpoint and exit
// with kInterruptedExit; the same command run again resumes (collide, compress, sphere, relax).
const std::atomic<bool>& stop_on_signals();
inline constexpr int kInterruptedExit = 130;

}  // namespace dustagg::cli
