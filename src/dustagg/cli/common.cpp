#include "dustagg/cli/common.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <csignal>

#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/tasks/requests.hpp"

namespace dustagg::cli {

void MaterialChoice::add_to(CLI::App& cmd) {
  auto* p = cmd.add_option("--preset", preset, "built-in material (ice)");
  auto* f = cmd.add_option("--file", file, "material TOML file (keys carry units, see docs/materials.md)");
  p->excludes(f);
}

Material MaterialChoice::resolve() const { return MaterialSource{preset, file}.resolve(); }

void require_finite(double x, const std::string& option) {
  if (!std::isfinite(x)) throw InputError(option, "must be a finite number");
}

void require_positive(double x, const std::string& option) {
  require_finite(x, option);
  if (!(x > 0)) throw InputError(option, "must be positive");
}

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }
}  // namespace

const std::atomic<bool>& stop_on_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return g_stop;
}

void require_time_step(double dt, const std::string& option) {
  require_positive(dt, option);
  if (!(dt >= 1e-6 && dt <= 1)) throw InputError(option, fmt::format("time step {} t_c outside [1e-06, 1] t_c", dt));
}

void set_threads(int threads) { apply_thread_budget(threads); }

}  // namespace dustagg::cli
