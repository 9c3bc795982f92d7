#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <fstream>
#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/collide/bench_scenario.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"

namespace dustagg::cli {

namespace {
void write_positions(const std::string& path, const Aggregate& agg, const MaterialConstants& c) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path, "cannot write the positions file");
    out << "# dustagg bench initial configuration: x y z agg_id (metres); r1 = " << c.r1 * c.delta_c_m << " m\n";
    out << "# touching pairs sit at 2 r1 - delta0; aggregate 1 at x < 0 moves +x\n";
    char line[160];
    for (std::size_t i = 0; i < agg.size(); ++i) {
      const Vec3 x = agg.particles.x[i] * c.delta_c_m;
      std::snprintf(line, sizeof line, "%.15e %.15e %.15e %d\n", x.x, x.y, x.z, agg.particles.body[i]);
      out << line;
    }
    if (!out) throw InputError(path, "write failed");
  }
  std::rename(tmp.c_str(), path.c_str());
}
}  // namespace

void add_bench_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "fixed collision of two ~10^4-monomer compact aggregates: particle-steps per second");
  struct Args {
    int threads = 0;
    long steps = 1000;
    std::size_t monomers = 10000;
    bool json = false;
    std::string positions;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--threads", a->threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)");
  cmd->add_option("--steps", a->steps, "time steps to time")->capture_default_str();
  cmd->add_option("--monomers", a->monomers, "monomers per aggregate")->capture_default_str();
  cmd->add_flag("--json", a->json, "print the result as JSON");
  cmd->add_option("--write-positions", a->positions,
                  "write the initial configuration (x y z agg_id, metres) for the LAMMPS comparison and exit");
  cmd->callback([a] {
    if (a->steps <= 0) throw InputError("--steps", "must be positive");
    if (a->monomers < 10) throw InputError("--monomers", "must be at least 10");
    set_threads(a->threads);
    const Material m = Material::ice();
    const MaterialConstants c = derive_constants(m);
    BenchScenario sc;
    sc.monomers_per_body = a->monomers;
    Aggregate agg = make_bench_collision(sc, c);
    if (!a->positions.empty()) {
      write_positions(a->positions, agg, c);
      fmt::print(stderr, "wrote {} monomers to {}\n", agg.size(), a->positions);
      return;
    }
    const std::size_t n = agg.size();
    System sys = make_system(std::move(agg), ContactParams::from(c), 0.1);
    const EnergyBooks e0 = sys.energy();
    sys.timers() = StepTimers{};
    const auto t0 = std::chrono::steady_clock::now();
    sys.run(a->steps);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const EnergyBooks e1 = sys.energy();
    const double ps = static_cast<double>(n) * static_cast<double>(a->steps) / wall;
    const int threads = omp_get_max_threads();
    const StepTimers& tm = sys.timers();
    nlohmann::json out = {{"code", code_json()},
                          {"monomers", n},
                          {"steps", a->steps},
                          {"threads", threads},
                          {"wall_s", wall},
                          {"steps_per_s", a->steps / wall},
                          {"particle_steps_per_s", ps},
                          {"contacts_final", sys.contacts().size()},
                          {"neighbor_builds", sys.neighbors().builds()},
                          {"energy_error_rel", std::abs(e1.total() - e0.total()) / e0.kinetic()},
                          {"timing_s", {{"neighbor", tm.neighbor}, {"contacts", tm.contacts}, {"integration", tm.integration}}}};
    if (a->json) { fmt::print("{}\n", out.dump(2)); return; }
    fmt::print("dustagg bench: {} monomers, {} steps, {} thread(s)\n", n, a->steps, threads);
    fmt::print("  particle-steps/s  {:.4e}\n  steps/s           {:.1f}\n  wall              {:.3f} s\n", ps, a->steps / wall, wall);
    fmt::print("  time: neighbour {:.3f} s, contacts {:.3f} s, integration {:.3f} s\n", tm.neighbor, tm.contacts, tm.integration);
    fmt::print("  energy error |dE|/K_ini {:.2e}, contacts {}\n", out["energy_error_rel"].get<double>(), sys.contacts().size());
  });
}

}  // namespace dustagg::cli
