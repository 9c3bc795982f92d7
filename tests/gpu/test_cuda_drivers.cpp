// The drivers on the CUDA backend (through the backend seam, engine/stepper.hpp): `collide
// --device gpu` gives the CPU engine's run bit for bit and a run cut on the GPU continues on the
// CPU; a compression (the box moved before every step by CudaStepper::run_with_box, a hold,
// damping) and a relaxation give the CPU engine's cells. Label `gpu`: skipped, with the reason,
// where no CUDA device can be used.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "dustagg/backend/make_stepper.hpp"
#include "dustagg/prepare/bcca.hpp"
#include "dustagg/prepare/compress.hpp"
#include "dustagg/prepare/cpe.hpp"
#include "dustagg/prepare/relax.hpp"
#include "dustagg/collide/collision_run.hpp"
#include "../integration/stopping_stepper.hpp"
#include "gpu_available.hpp"

namespace fs = std::filesystem;
using namespace dustagg;

namespace {

nlohmann::json summary_physics(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  nlohmann::json s = nlohmann::json::parse(in);
  for (const char* k : {"wall_s", "particle_steps_per_s", "timing_s", "team", "resumed", "command", "backend"}) s.erase(k);
  return s;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST(CudaDrivers, CollisionEqualsTheCpuAndContinuesOnIt) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  const fs::path root = fs::temp_directory_path() / ("dustagg-test-gpu-collide-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  CollisionInputs in;
  in.path_a = in.path_b = (root / "cpe.agg").string();
  {
    AggregateFile f;
    f.material = Material::ice();
    CpeOptions opt;
    opt.radius_r1 = 10;
    opt.phi = 0.5;
    opt.seed = 21;
    f.agg = build_cpe(opt, derive_constants(f.material));
    f.properties["radius_r1"] = opt.radius_r1;
    write_aggregate_file(in.path_a, f);
  }
  in.a = in.b = read_aggregate_file(in.path_a);
  CollisionConfig cfg;
  cfg.v_imp_m_s = 5.0;
  cfg.seed = 3;
  cfg.end_coefficient = 250;
  cfg.progress = false;
  std::atomic<bool> go{false};
  ASSERT_EQ(run_collision(cfg, in, (root / "cpu").string(), go), RunStatus::Finished);
  ASSERT_EQ(run_collision(cfg, in, (root / "gpu").string(), go, stepper_factory(Device::gpu)), RunStatus::Finished);
  {
    std::ifstream g(root / "gpu" / "summary.json");
    EXPECT_EQ(nlohmann::json::parse(g)["backend"], "cuda");
  }
  EXPECT_EQ(summary_physics(root / "cpu"), summary_physics(root / "gpu"));
  EXPECT_EQ(bytes_of(root / "cpu" / "timeseries.csv"), bytes_of(root / "gpu" / "timeseries.csv"));

  // Cut on the GPU after 1500 of the driver's ~2500 run() calls (past the contact), finished on
  // the CPU: the CPU run's results.
  std::atomic<bool> stop{false};
  ASSERT_EQ(run_collision(cfg, in, (root / "cut").string(), stop, tsupport::stopping_after(stepper_factory(Device::gpu), &stop, 1500)),
            RunStatus::Interrupted);
  ASSERT_EQ(run_collision(cfg, in, (root / "cut").string(), go), RunStatus::Finished);
  EXPECT_EQ(summary_physics(root / "cpu"), summary_physics(root / "cut"));
  EXPECT_EQ(bytes_of(root / "cpu" / "timeseries.csv"), bytes_of(root / "cut" / "timeseries.csv"));
  fs::remove_all(root);
}

TEST(CudaDrivers, CompressionAndRelaxationEqualTheCpu) {
  DUSTAGG_SKIP_WITHOUT_GPU();
  const MaterialConstants mc = derive_constants(Material::ice());
  const BccaResult b = build_bcca({512, 4}, mc.r1);
  const Aggregate cell0 = make_initial_cell(b.agg, mc.r1);
  CompressOptions opt;
  opt.targets = {0.15, 0.3};
  opt.strain_rate = 1e-3;
  opt.hold_time = 200;
  auto compress_on = [&](const StepperFactory& backend) {
    std::vector<Aggregate> cells;
    CompressCallbacks cb;
    cb.backend = backend;
    cb.snapshot = [&](double, const Stepper& sys) { cells.push_back(extract_aggregate(sys)); };
    compress_cell(cell0, ContactParams::from(mc), opt, cb);
    return cells;
  };
  const auto cpu = compress_on({}), gpu = compress_on(stepper_factory(Device::gpu));
  ASSERT_EQ(cpu.size(), 2u);
  ASSERT_EQ(gpu.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(cpu[k].particles.x, gpu[k].particles.x) << "target " << k;
    EXPECT_EQ(cpu[k].contacts.pair, gpu[k].contacts.pair) << "target " << k;
  }

  CpeOptions co;
  co.radius_r1 = 8;
  co.phi = 0.5;
  co.seed = 6;
  const Aggregate sphere = build_cpe(co, mc);
  auto relax_on = [&](const StepperFactory& backend) {
    Aggregate a = sphere;
    RelaxHooks hooks;
    hooks.backend = backend;
    relax_aggregate(a, ContactParams::from(mc), RelaxOptions::fast(), {}, &hooks);
    return a;
  };
  const Aggregate rc = relax_on({}), rg = relax_on(stepper_factory(Device::gpu));
  EXPECT_EQ(rc.particles.x, rg.particles.x);
  EXPECT_EQ(rc.contacts.pair, rg.contacts.pair);
}
