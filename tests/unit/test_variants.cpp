// Study variants (issue 20): a [variants] entry changes exactly its keys of the baseline (the
// resolved specs compared field by field), shares the baseline's tasks upstream of the first stage
// its keys change (collision keys: the spheres; relaxation keys: the cells; compression keys: the
// BCCAs; material and BCCA size: nothing), and bad variants are refused with the file and key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "dustagg/io/input_error.hpp"
#include "dustagg/study/study_file.hpp"
#include "dustagg/study/tasks.hpp"
#include "small_study_file.hpp"

using namespace dustagg;
namespace fs = std::filesystem;

namespace {

std::string write_study(const std::string& name, const std::string& extra) {
  return test::write_small_study("variants", name, test::small_study_text("variants", 3) + extra);
}

// Flattened JSON: "a.b.c" -> value text.
void flatten(const nlohmann::json& j, const std::string& at, std::map<std::string, std::string>& out) {
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) flatten(v, at.empty() ? k : at + "." + k, out);
  } else {
    out[at] = j.dump();
  }
}

std::set<std::string> differing_fields(const StudySpec& a, const StudySpec& b) {
  std::map<std::string, std::string> fa, fb;
  flatten(study_json(a), "", fa);
  flatten(study_json(b), "", fb);
  std::set<std::string> keys;
  for (const auto& [k, v] : fa) if (!fb.count(k) || fb[k] != v) keys.insert(k);
  for (const auto& [k, v] : fb) if (!fa.count(k)) keys.insert(k);
  return keys;
}

std::string error_of(const std::string& extra) {
  try {
    read_study_file(write_study("bad", extra));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// One variant of each kind of key.
constexpr const char* kVariants = R"(
[variants.dt_half]
collision.dt = 0.05
[variants.c_end]
collision.end_coefficient = 1.66e3
[variants.slow]
preparation.strain_rate = 3.33e-4
[variants.relax_a19]
preparation.relax_ke = 1e-6
[variants.twist]
material.twist_stiffness = "material_shear"
[variants.gamma_up]
material.gamma_mJ_m2 = 150
[variants.small_bcca]
study.bcca_monomers = 128
)";

TEST(Variants, EachChangesExactlyItsKeys) {
  const StudySpec s = read_study_file(write_study("exact", kVariants));
  ASSERT_EQ(s.variants.size(), 7u);
  StudySpec baseline = s;
  baseline.variants.clear();
  const std::map<std::string, std::set<std::string>> want{
      {"dt_half", {"dt"}},
      {"c_end", {"end_coefficient"}},
      {"slow", {"strain_rate"}},
      {"relax_a19", {"relax_ke"}},
      {"twist", {"material.twist_stiffness"}},
      {"gamma_up", {"material.gamma_J_m2"}},
      {"small_bcca", {"bcca_monomers"}}};
  const std::map<std::string, VariantShares> shares{
      {"dt_half", VariantShares::Spheres}, {"c_end", VariantShares::Spheres}, {"slow", VariantShares::Bcca},
      {"relax_a19", VariantShares::Cells}, {"twist", VariantShares::Nothing}, {"gamma_up", VariantShares::Nothing},
      {"small_bcca", VariantShares::Nothing}};
  for (const StudyVariant& v : s.variants) {
    EXPECT_TRUE(v.spec.variants.empty());
    EXPECT_EQ(differing_fields(baseline, v.spec), want.at(v.name)) << v.name;
    EXPECT_EQ(v.shares, shares.at(v.name)) << v.name;
  }
  auto spec_of = [&](const std::string& name) -> const StudySpec& {
    for (const auto& v : s.variants) if (v.name == name) return v.spec;
    throw std::runtime_error("no variant " + name);
  };
  EXPECT_DOUBLE_EQ(spec_of("dt_half").dt, 0.05);
  EXPECT_DOUBLE_EQ(spec_of("gamma_up").material.gamma_J_m2, 0.15);
  EXPECT_DOUBLE_EQ(spec_of("gamma_up").material.young_Pa, s.material.young_Pa);
  EXPECT_EQ(spec_of("twist").material.twist, TwistStiffness::MaterialShear);
}

TEST(Variants, ShareTheBaselineTasksUpstreamOfTheirKeys) {
  const StudySpec s = read_study_file(write_study("share", kVariants));
  const std::string dir = (fs::temp_directory_path() / "dustagg_variants_plan_never_created").string();
  const auto all = plan_study(s, dir);
  std::map<std::string, std::map<Stage, int>> own;  // variant -> stage -> tasks it owns
  std::set<std::string> outputs;
  for (const auto& t : all) {
    ++own[t.variant][t.stage];
    EXPECT_TRUE(outputs.insert(t.done_file).second) << "two tasks write " << t.done_file;
  }
  // Baseline: 2 BCCAs, 2 compressions, 2 radii x 2 samples spheres, x 2 velocities collisions.
  EXPECT_EQ(own[""][Stage::Bcca], 2);
  EXPECT_EQ(own[""][Stage::Compress], 2);
  EXPECT_EQ(own[""][Stage::Sphere], 4);
  EXPECT_EQ(own[""][Stage::Collide], 8);
  const std::map<std::string, std::map<Stage, int>> want{
      {"c_end", {{Stage::Collide, 8}}},
      {"dt_half", {{Stage::Collide, 8}}},
      {"twist", {{Stage::Bcca, 2}, {Stage::Compress, 2}, {Stage::Sphere, 4}, {Stage::Collide, 8}}},
      {"small_bcca", {{Stage::Bcca, 2}, {Stage::Compress, 2}, {Stage::Sphere, 4}, {Stage::Collide, 8}}},
      {"relax_a19", {{Stage::Sphere, 4}, {Stage::Collide, 8}}},
      {"slow", {{Stage::Compress, 2}, {Stage::Sphere, 4}, {Stage::Collide, 8}}},
      {"gamma_up", {{Stage::Bcca, 2}, {Stage::Compress, 2}, {Stage::Sphere, 4}, {Stage::Collide, 8}}}};
  for (const auto& [name, stages] : want) EXPECT_EQ(own[name], stages) << name;

  // A collision variant's runs collide the baseline's spheres with the same seeds: its commands
  // differ from the baseline's only in the changed option and the run directory.
  const auto base = plan_one_study(s, dir, ""), cend = plan_one_study(s, dir, "c_end");
  std::map<std::string, const StudyTask*> base_runs;
  for (const auto& t : base) if (t.stage == Stage::Collide) base_runs[t.id] = &t;
  int compared = 0;
  for (const auto& t : cend) {
    if (t.stage != Stage::Collide) continue;
    const StudyTask& b = *base_runs.at(t.id.substr(std::string("c_end.").size()));
    const auto ta = request_args(t.request), ba = request_args(b.request);
    ASSERT_EQ(ta.size(), ba.size());
    for (std::size_t i = 0; i < ta.size(); ++i) {
      if (ta[i] == ba[i]) continue;
      const std::string& opt = ta[i - 1];
      EXPECT_TRUE(opt == "--end-coefficient" || opt == "-o") << "differs in " << opt << ": " << ta[i];
      if (opt == "--end-coefficient") {
        EXPECT_EQ(ta[i], "1660");
      }
    }
    const auto& tr = std::get<CollideRequest>(t.request), &br = std::get<CollideRequest>(b.request);
    EXPECT_EQ(tr.cfg.end_coefficient, 1660);
    EXPECT_EQ(tr.cfg.seed, br.cfg.seed);
    EXPECT_EQ(base[t.deps.at(0)].done_file, br.a);  // the sphere: the baseline's task's output
    ++compared;
  }
  EXPECT_EQ(compared, 8);
  // The relaxation variant passes the A19 stop to its own spheres, cut from the baseline's cells.
  for (const auto& t : plan_one_study(s, dir, "relax_a19"))
    if (t.stage == Stage::Sphere) {
      const auto& r = std::get<SphereRequest>(t.request);
      EXPECT_GT(r.relax.ke, 0);
      EXPECT_EQ(r.cell.find(dir + "/prep/cell_s"), 0u) << r.cell;
      EXPECT_EQ(t.done_file.find(variant_dir(dir, "relax_a19")), 0u) << t.done_file;
    }
}

TEST(Variants, BadVariantsAreRefusedWithTheirKey) {
  EXPECT_NE(error_of("[variants.x]\ncollision.dtt = 0.05\n").find("unknown key 'dtt' (did you mean 'dt'?)"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\ncollision.dt = -1\n").find("(variant x): [collision].dt"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\nanalysis.bootstrap = 4\n").find("cannot change [analysis]"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\ncollision.dt = 0.05\ngrid.filling_factors = [0.4]\n").find("only narrow grid.velocities_m_per_s"),
            std::string::npos);
  EXPECT_NE(error_of("[variants.x]\ncollision.dt = 0.05\ngrid.velocities_m_per_s = [5.0]\n").find("5 is not one of the baseline's"),
            std::string::npos);
  EXPECT_NE(error_of("[variants.x]\ncollision.dt = 0.05\ngrid.velocities_m_per_s = []\n").find("non-empty list"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\ngrid.velocities_m_per_s = [12.0]\n").find("changes no model choice"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\nstudy.seed = 4\n").find("cannot be varied"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\nmaterial.gamma_J_m2 = -0.1\n").find("gamma_J_m2"), std::string::npos);
  EXPECT_NE(error_of("[variants.x]\n").find("must be a table of the keys it changes"), std::string::npos);
  EXPECT_NE(error_of("[variants.baseline]\ncollision.dt = 0.05\n").find("not 'baseline'"), std::string::npos);
  EXPECT_NE(error_of("[variants]\nx = 3\n").find("must be a table of the keys it changes"), std::string::npos);
}

// A variant may run on some of the baseline's velocities: the same tasks as on the whole grid at
// those velocities (same seeds, same spheres), none at the others, and the narrowing is recorded
// apart from the model choice it changes.
TEST(Variants, MayRunOnPartOfTheBaselinesVelocities) {
  const StudySpec s = read_study_file(write_study("narrow", R"(
[variants.twist_fast]
material.twist_stiffness = "material_shear"
grid.velocities_m_per_s = [12.0]
[variants.twist]
material.twist_stiffness = "material_shear"
)"));
  ASSERT_EQ(s.variants.size(), 2u);
  const StudyVariant& narrow = s.variants[0].name == "twist_fast" ? s.variants[0] : s.variants[1];
  const StudyVariant& whole = s.variants[0].name == "twist_fast" ? s.variants[1] : s.variants[0];
  EXPECT_EQ(narrow.changed, whole.changed);
  EXPECT_EQ(narrow.shares, whole.shares);
  EXPECT_EQ(narrow.grid, "velocities_m_per_s = [12]");
  EXPECT_TRUE(whole.grid.empty());
  EXPECT_EQ(narrow.spec.velocities_m_s, std::vector<double>{12.0});
  EXPECT_EQ(differing_fields(whole.spec, narrow.spec), std::set<std::string>{"velocities_m_per_s"});
  EXPECT_EQ(study_json(s)["variants"]["twist_fast"]["grid"], "velocities_m_per_s = [12]");
  EXPECT_FALSE(study_json(s)["variants"]["twist"].contains("grid"));

  const std::string dir = (fs::temp_directory_path() / "dustagg_variants_narrow_never_created").string();
  std::map<std::string, const CollideRequest*> at_12;
  const auto whole_plan = plan_one_study(s, dir, "twist"), narrow_plan = plan_one_study(s, dir, "twist_fast");
  for (const auto& t : whole_plan)
    if (t.stage == Stage::Collide && std::get<CollideRequest>(t.request).cfg.v_imp_m_s == 12.0)
      at_12[t.id.substr(std::string("twist.").size())] = &std::get<CollideRequest>(t.request);
  ASSERT_EQ(at_12.size(), 4u);
  int collisions = 0;
  for (const auto& t : narrow_plan) {
    if (t.stage != Stage::Collide) continue;
    const auto& r = std::get<CollideRequest>(t.request);
    const CollideRequest& w = *at_12.at(t.id.substr(std::string("twist_fast.").size()));
    EXPECT_EQ(r.cfg.seed, w.cfg.seed) << t.id;
    EXPECT_EQ(fs::path(r.a).filename(), fs::path(w.a).filename()) << t.id;
    ++collisions;
  }
  EXPECT_EQ(collisions, 4);
}
