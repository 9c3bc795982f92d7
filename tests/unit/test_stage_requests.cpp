// The study planner's typed requests (study/tasks.cpp -> tasks/requests.hpp): the values a study
// gives reach the request's fields, and the equivalent command line (a task's log and its outputs'
// "command" record) is the command the planner wrote as strings before requests existed, so the
// records of a study's outputs are unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "dustagg/study/study_file.hpp"
#include "dustagg/study/tasks.hpp"

using namespace dustagg;
namespace fs = std::filesystem;

namespace {

const StudyTask& task(const std::vector<StudyTask>& tasks, const std::string& id) {
  const StudyTask* t = find_task(tasks, id);
  if (!t) throw std::runtime_error("no task " + id);
  return *t;
}

using Args = std::vector<std::string>;

}  // namespace

TEST(StageRequests, TheTinyStudysRequestsAndTheirCommandLines) {
  const StudySpec s = read_study_file(std::string(DUSTAGG_SOURCE_DIR) + "/studies/tiny.toml");
  const std::string d = (fs::temp_directory_path() / "dustagg_requests_never_created").string();
  const auto tasks = plan_study(s, d);

  const auto& b = std::get<BccaRequest>(task(tasks, "bcca_s2").request);
  EXPECT_EQ(b.material.file, d + "/material.toml");
  EXPECT_EQ(b.monomers, 256u);
  EXPECT_EQ(request_args(b), (Args{"bcca", "--file", d + "/material.toml", "--monomers", "256", "--seed",
                                   std::to_string(b.seed), "-o", d + "/prep/bcca_s2.agg"}));

  const auto& c = std::get<CompressRequest>(task(tasks, "compress_s1").request);
  EXPECT_EQ(c.targets, std::vector<double>{0.5});
  EXPECT_EQ(c.strain_rate, 1e-3);
  EXPECT_EQ(c.damping, CompressRequest{}.damping);  // the study gives none: the command's default
  EXPECT_EQ(request_args(c), (Args{"compress", d + "/prep/bcca_s1.agg", "--phi", "0.5", "--strain-rate", "0.001", "-o",
                                   d + "/prep/cell_s1"}));

  const auto& sp = std::get<SphereRequest>(task(tasks, "sphere_phi0.5_R6_s2").request);
  EXPECT_EQ(sp.radius_r1, 6);
  EXPECT_TRUE(sp.relax.fast);
  EXPECT_LT(sp.relax.ke, 0);  // unset: the stage's default
  EXPECT_EQ(request_args(sp), (Args{"sphere", d + "/prep/cell_s2_phi0.5.agg", "--radius", "6", "--seed",
                                    std::to_string(sp.seed), "-o", d + "/prep/sphere_phi0.5_R6_s2.agg", "--relax-fast"}));

  const auto& co = std::get<CollideRequest>(task(tasks, "collide_phi0.5_R5_s1_v12.000").request);
  EXPECT_EQ(co.a, d + "/prep/sphere_phi0.5_R5_s1.agg");
  EXPECT_TRUE(co.b.empty());
  EXPECT_EQ(co.cfg.v_imp_m_s, 12);
  EXPECT_EQ(co.cfg.end_coefficient, 200);
  EXPECT_EQ(co.cfg.early_end, EarlyEnd::On);
  EXPECT_FALSE(co.cfg.progress);
  EXPECT_EQ(request_args(co), (Args{"collide", d + "/prep/sphere_phi0.5_R5_s1.agg", "--velocity", "12", "--seed",
                                    std::to_string(co.cfg.seed), "--dt", "0.1", "--end-coefficient", "200", "--early-end",
                                    "on", "-q", "-o", d + "/runs/phi0.5_R5_s1_v12.000", "--snapshots", "0"}));
  // All velocities of a sphere share its orientation seed (docs/physics.md 7); spheres do not.
  EXPECT_EQ(std::get<CollideRequest>(task(tasks, "collide_phi0.5_R5_s1_v2.000").request).cfg.seed, co.cfg.seed);
  EXPECT_NE(std::get<CollideRequest>(task(tasks, "collide_phi0.5_R5_s2_v12.000").request).cfg.seed, co.cfg.seed);
}

TEST(StageRequests, StudyValuesOtherThanTheDefaultsAreCarried) {
  StudySpec s = read_study_file(std::string(DUSTAGG_SOURCE_DIR) + "/studies/tiny.toml");
  s.damping = 0.02;
  s.relax_ke = 5e-3;
  s.relax_stable = 300;
  s.snapshot_every = 400;
  s.dt = 0.08;
  s.early_end = "shadow";
  const auto tasks = plan_study(s, "D");
  const auto& c = std::get<CompressRequest>(task(tasks, "compress_s1").request);
  EXPECT_EQ(c.damping, 0.02);
  EXPECT_EQ(request_args(c), (Args{"compress", "D/prep/bcca_s1.agg", "--phi", "0.5", "--strain-rate", "0.001", "-o",
                                   "D/prep/cell_s1", "--damping", "0.02"}));
  const auto& sp = std::get<SphereRequest>(task(tasks, "sphere_phi0.5_R5_s1").request);
  EXPECT_EQ(sp.relax.ke, 5e-3);
  EXPECT_EQ(sp.relax.stable, 300);
  EXPECT_EQ(sp.relax.damping, 0.02);
  const RelaxOptions ro = sp.relax.resolve();
  EXPECT_EQ(ro.ke_per_monomer, 5e-3);
  EXPECT_EQ(ro.stable_time, 300);
  EXPECT_EQ(ro.damping, 0.02);
  EXPECT_EQ(ro.max_time, RelaxOptions::fast().max_time);  // --relax-fast's, not overridden
  EXPECT_EQ(request_args(sp), (Args{"sphere", "D/prep/cell_s1_phi0.5.agg", "--radius", "5", "--seed",
                                    std::to_string(sp.seed), "-o", "D/prep/sphere_phi0.5_R5_s1.agg", "--relax-fast",
                                    "--relax-ke", "0.005", "--relax-stable", "300", "--relax-damping", "0.02"}));
  const auto& co = std::get<CollideRequest>(task(tasks, "collide_phi0.5_R5_s1_v2.000").request);
  EXPECT_EQ(co.cfg.dt, 0.08);
  EXPECT_EQ(co.cfg.snapshot_every, 400);
  EXPECT_EQ(co.cfg.early_end, EarlyEnd::Shadow);
  const Args ca = request_args(co);
  EXPECT_EQ(Args(ca.end() - 2, ca.end()), (Args{"--snapshot-every", "400"}));
}

TEST(StageRequests, EveryFieldShowsInTheRequestsJson) {
  // Two studies' tasks writing one file are one task only if their JSON is equal (TaskList).
  CollideRequest base;
  const auto j0 = request_json(base);
  auto differs = [&](auto change) {
    CollideRequest r = base;
    change(r);
    return request_json(r) != j0;
  };
  EXPECT_TRUE(differs([](CollideRequest& r) { r.b = "x.agg"; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.v_imp_m_s = 2; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.seed = 2; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.dt = 0.05; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.end_coefficient = 1; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.footnote_factor = 1; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.impact_parameter_r1 = 1; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.gap_r1 = 2; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.radius_r1 = 3; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.sample_every = 3; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.snapshot_every = 3; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.snapshots = 3; }));
  EXPECT_TRUE(differs([](CollideRequest& r) { r.cfg.early_end = EarlyEnd::Shadow; }));
  EXPECT_EQ(request_json(CompressRequest{})["command"], "compress");
  EXPECT_EQ(shell_command("/bin/dustagg", {"collide", "a b.agg", "it's"}), "/bin/dustagg collide 'a b.agg' 'it'\\''s'");
}
