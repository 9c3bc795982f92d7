#include "dustagg/cli/bench_device.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "dustagg/cli/state_hash.hpp"
#include "dustagg/collide/bench_scenario.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"

namespace dustagg::cli {

nlohmann::json run_stepper_bench(std::size_t monomers_per_body, long steps, bool spatial_sort, Device device) {
  const MaterialConstants c = derive_constants(Material::ice());
  BenchScenario sc;
  sc.monomers_per_body = monomers_per_body;
  sc.spatial_sort = spatial_sort;
  const auto tb0 = std::chrono::steady_clock::now();
  Aggregate agg = make_bench_collision(sc, c);
  const std::size_t n = agg.size();
  System sys = make_system(std::move(agg), ContactParams::from(c), 0.1);
  const EnergyBooks e0 = sys.energy();
  const std::size_t contacts0 = sys.contacts().size();
  const std::unique_ptr<Stepper> stepper = stepper_factory(device)(std::move(sys));
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - tb0).count();
  const auto t0 = std::chrono::steady_clock::now();
  stepper->run(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const EnergyBooks e1 = energy_books(*stepper);
  return {{"code", code_json()},
          {"device", std::string(to_string(device))},
          {"backend", std::string(stepper->backend())},
          {"device_name", device_description(*stepper)},
          {"monomers", n},
          {"monomers_per_body", monomers_per_body},
          {"spatial_sort", spatial_sort},
          {"steps", steps},
          {"wall_s", wall},
          {"setup_s", setup},
          {"steps_per_s", static_cast<double>(steps) / wall},
          {"particle_steps_per_s", static_cast<double>(n) * static_cast<double>(steps) / wall},
          {"contacts_initial", contacts0},
          {"contacts_final", stepper->contacts().size()},
          {"energy_error_rel", std::abs(e1.total() - e0.total()) / e0.kinetic()},
          {"state_hash", state_hash(*stepper)}};
}

void print_stepper_bench(const nlohmann::json& r) {
  fmt::print("dustagg bench: {} monomers, {} steps on {} ({})\n", r["monomers"].get<long>(), r["steps"].get<long>(),
             r["backend"].get<std::string>(), r["device_name"].get<std::string>());
  fmt::print("  particle-steps/s  {:.4e}\n  steps/s           {:.1f}\n  wall              {:.3f} s (set-up {:.3f} s)\n",
             r["particle_steps_per_s"].get<double>(), r["steps_per_s"].get<double>(), r["wall_s"].get<double>(),
             r["setup_s"].get<double>());
  fmt::print("  contacts {} -> {}, energy error |dE|/K_ini {:.2e}, state hash {}\n", r["contacts_initial"].get<long>(),
             r["contacts_final"].get<long>(), r["energy_error_rel"].get<double>(), r["state_hash"].get<std::string>());
}

}  // namespace dustagg::cli
