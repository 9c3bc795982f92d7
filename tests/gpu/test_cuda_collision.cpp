// `collide --device gpu`: the collision driver on the CUDA backend (through the backend seam,
// engine/stepper.hpp) gives the CPU engine's run bit for bit, and a run cut on the GPU continues
// on the CPU. Label `gpu`: needs a CUDA device; without one this fails, it does not skip.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "dustagg/backend/make_stepper.hpp"
#include "dustagg/build/cpe.hpp"
#include "dustagg/collide/collision_run.hpp"
#include "../integration/stopping_stepper.hpp"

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

TEST(CudaCollision, GpuRunEqualsCpuRunAndContinuesOnTheCpu) {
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
