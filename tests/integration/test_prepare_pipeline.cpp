// The preparation pipeline at CI size (oracles 16 and 17 of docs/physics.md Section 10): a BCCA of
// 1024 monomers compressed to phi = 0.5 at the fast rate 1e-4 / t_c, a sphere cut from the
// tiled cell and relaxed in the fast mode. About a minute on two cores.
#include <gtest/gtest.h>

#include <cmath>

#include "dustagg/prepare/aggregate_stats.hpp"
#include "dustagg/prepare/bcca.hpp"
#include "dustagg/prepare/cpe.hpp"
#include "dustagg/prepare/compress.hpp"
#include "dustagg/prepare/relax.hpp"
#include "dustagg/prepare/sphere_cut.hpp"
#include "dustagg/engine/reference_stepper.hpp"
#include "dustagg/physics/material.hpp"

#include "../physics/bitwise.hpp"

#include <random>

using namespace dustagg;

namespace {

TEST(PreparePipeline, CompressCutAndRelax) {
  const MaterialConstants mc = derive_constants(Material::ice());
  const double r1 = mc.r1;
  const BccaResult b = build_bcca({1024, 7}, r1);
  Aggregate cell0 = make_initial_cell(b.agg, r1);
  // 6.1: the initial box holds the aggregate without any non-bonded touching pair.
  EXPECT_EQ(new_touching_pairs(cell0, cell0.box.L, r1), 0u);
  EXPECT_GT(new_touching_pairs(cell0, first_image_contact_side(cell0, r1) * 0.999, r1), 0u);

  CompressOptions opt;
  opt.targets = {0.5};
  opt.strain_rate = 1e-4;
  CompressCallbacks cb;
  double p_sum = 0, z_end = 0;
  int p_rows = 0;
  Aggregate cell;
  cb.log = [&](const CompressRow& r) {
    if (r.phi > 0.49) { p_sum += r.pressure; ++p_rows; }
  };
  cb.snapshot = [&](double, const Stepper& sys) {
    cell = extract_aggregate(sys);
    z_end = 2.0 * sys.contacts().size() / sys.particles().size();
  };
  compress_cell(cell0, ContactParams::from(mc), opt, cb);
  ASSERT_TRUE(cell.box.periodic);
  // Oracle 16: phi(L) exact, the cell side of 6.5 scaled to 1024 monomers, coordination
  // within 0.3 of Arakawa et al. (2019), pressure within a factor 2 of P_comp.
  EXPECT_NEAR(cell_filling_factor(cell.size(), cell.box.L, r1), 0.5, 1e-12);
  EXPECT_NEAR(cell.box.L / r1, 51.58 * std::cbrt(1024.0 / 16384.0), 0.01);
  EXPECT_NEAR(z_end, arakawa_coordination(0.5), 0.3);
  ASSERT_GT(p_rows, 0);
  const double p = p_sum / p_rows * mc.stress_unit_Pa, pc = compressive_strength(0.5, mc.E_roll_J, r1 * mc.delta_c_m);
  EXPECT_GT(p, pc / 2);
  EXPECT_LT(p, pc * 2);
  // Compression pushes the aggregate into itself through the periodic faces: no part of it comes
  // off (contacts that break under the damping are remade by the squeeze), so the cell is still one
  // connected network, as the BCCA was.
  std::size_t ncomp = 0;
  component_labels(cell.size(), cell.contacts, &ncomp);
  EXPECT_EQ(ncomp, 1u) << "the compressed cell fell apart into " << ncomp << " pieces";
  RecordProperty("cell_mean_coordination", std::to_string(z_end));
  RecordProperty("cell_pressure_over_pcomp", std::to_string(p / pc));

  // Oracle 17: the cut sphere holds phi (R/r1)^3 monomers within 3%.
  SphereCutOptions so;
  so.radius_r1 = 15;
  so.seed = 1;
  SphereCutResult cut = cut_sphere(cell, so, r1);
  const double nominal = 0.5 * std::pow(so.radius_r1, 3);
  EXPECT_NEAR(cut.agg.size() / nominal, 1.0, 0.03) << cut.agg.size() << " monomers, nominal " << nominal;
  const AggregateStats before = compute_stats(cut.agg, r1);
  EXPECT_EQ(before.components, 1u);
  EXPECT_NEAR(before.filling_factor, 0.5, 0.05);  // R_c = sqrt(5/3) R_g recovers the cut radius

  // Relaxation ends with a constant contact count and keeps the mass. The cut releases the
  // cell's confining pressure (~P_comp): the sphere springs back by ~2.3% in R_g at every radius
  // we measured (R = 10, 15, 20 r1; docs/preparation.md) and loses ~13% of its contacts, which is
  // more than "negligible" (docs/physics.md 6.6). The bound below pins that measured behaviour.
  Aggregate sphere = cut.agg;
  const RelaxReport rep = relax_aggregate(sphere, ContactParams::from(mc), RelaxOptions::fast());
  const AggregateStats after = compute_stats(sphere, r1);
  EXPECT_TRUE(rep.converged);
  EXPECT_GE(static_cast<double>(rep.monomers_after), 0.99 * static_cast<double>(rep.monomers_before));
  EXPECT_NEAR(after.radius_gyration / before.radius_gyration, 1.0, 0.05);
  EXPECT_LT(after.mean_coordination, before.mean_coordination);  // contacts separate (6.6)
  EXPECT_EQ(after.components, 1u);
  RecordProperty("relax_rg_change", std::to_string(after.radius_gyration / before.radius_gyration - 1));
  RecordProperty("relax_outer_radius_change", std::to_string(after.radius_outer / before.radius_outer - 1));
  // Rigid motion removed.
  Vec3 p_tot, l_tot;
  const Vec3 c = center_of_mass(sphere.particles);
  for (std::size_t i = 0; i < sphere.size(); ++i) {
    p_tot += sphere.particles.v[i];
    l_tot += cross(sphere.particles.x[i] - c, sphere.particles.v[i]) + mc.I1 * sphere.particles.omega[i];
  }
  EXPECT_LT(norm(p_tot), 1e-9 * sphere.size());
  EXPECT_LT(norm(l_tot), 1e-6 * sphere.size() * r1);
}

// The relaxation on the backend seam (issue 14): stepped by the reference stepper, a relaxation
// (damping, contacts breaking as the sphere springs back, the stop criterion, fragments dropped)
// ends where the CPU engine's ends, bit for bit, with its checkpoints offered the same states.
TEST(PreparePipeline, RelaxationOnTheReferenceStepperIsTheEngines) {
  const MaterialConstants mc = derive_constants(Material::ice());
  CpeOptions co;
  co.radius_r1 = 5;
  co.phi = 0.5;
  co.seed = 3;
  Aggregate start = build_cpe(co, mc);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> kick(0.0, 1.5);  // enough to break a contact on the way (183 -> 182)
  for (auto& v : start.particles.v) v = {kick(rng), kick(rng), kick(rng)};
  auto relax_on = [&](const StepperFactory& backend, std::vector<int64_t>& offered) {
    Aggregate a = start;
    RelaxHooks hooks;
    hooks.backend = backend;
    hooks.checkpoint = [&](const Stepper& s, const RelaxCursor&, bool) { offered.push_back(s.step_count()); };
    const RelaxReport r = relax_aggregate(a, ContactParams::from(mc), RelaxOptions::fast(), {}, &hooks);
    return std::pair{a, r};
  };
  std::vector<int64_t> offered_cpu, offered_ref;
  const auto [cpu, rc] = relax_on({}, offered_cpu);
  const auto [ref, rr] = relax_on([](System&& s) { return std::make_unique<ReferenceStepper>(s); }, offered_ref);
  ASSERT_GT(rc.contacts_before, 0u);
  EXPECT_NE(rc.contacts_after, rc.contacts_before) << "no contact broke or formed: the kick is too weak to test events";
  EXPECT_GT(offered_cpu.size(), 10u);
  EXPECT_EQ(offered_cpu, offered_ref);
  EXPECT_EQ(rc.converged, rr.converged);
  EXPECT_TRUE(tsupport::same_bits(rc.time, rr.time));
  EXPECT_TRUE(tsupport::same_bits(rc.ke_per_monomer, rr.ke_per_monomer));
  EXPECT_EQ(rc.contacts_after, rr.contacts_after);
  ASSERT_EQ(cpu.size(), ref.size());
  EXPECT_TRUE(tsupport::same_bits(cpu.particles.x, ref.particles.x));
  EXPECT_TRUE(tsupport::same_bits(cpu.particles.v, ref.particles.v));
  EXPECT_TRUE(tsupport::same_bits(cpu.particles.omega, ref.particles.omega));
  EXPECT_EQ(cpu.contacts.pair, ref.contacts.pair);
}

// The compression on the backend seam (issue 14): stepped by the reference stepper through
// Stepper::run_with_box (the box moved before every step, a hold at the first target, damping),
// the cells at both targets and every log row equal the CPU engine's, bit for bit.
TEST(PreparePipeline, CompressionOnTheReferenceStepperIsTheEngines) {
  const MaterialConstants mc = derive_constants(Material::ice());
  const BccaResult b = build_bcca({128, 9}, mc.r1);
  const Aggregate cell0 = make_initial_cell(b.agg, mc.r1);
  CompressOptions opt;
  opt.targets = {0.1, 0.2};
  opt.strain_rate = 1e-3;
  opt.hold_time = 200;
  opt.log_every = 50;
  struct Result {
    std::vector<Aggregate> cells;
    std::vector<CompressRow> rows;
  };
  auto compress_on = [&](const StepperFactory& backend) {
    Result r;
    CompressCallbacks cb;
    cb.backend = backend;
    cb.log = [&](const CompressRow& row) { r.rows.push_back(row); };
    cb.snapshot = [&](double, const Stepper& sys) { r.cells.push_back(extract_aggregate(sys)); };
    compress_cell(cell0, ContactParams::from(mc), opt, cb);
    return r;
  };
  const Result cpu = compress_on({});
  const Result ref = compress_on([](System&& s) { return std::make_unique<ReferenceStepper>(s); });
  ASSERT_EQ(cpu.cells.size(), 2u);
  ASSERT_EQ(ref.cells.size(), 2u);
  ASSERT_GT(cpu.cells.back().contacts.size(), cell0.contacts.size()) << "no contact made: the compression tests nothing";
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_TRUE(tsupport::same_bits(cpu.cells[k].box.L, ref.cells[k].box.L)) << "target " << k;
    EXPECT_TRUE(tsupport::same_bits(cpu.cells[k].particles.x, ref.cells[k].particles.x)) << "target " << k;
    EXPECT_TRUE(tsupport::same_bits(cpu.cells[k].particles.v, ref.cells[k].particles.v)) << "target " << k;
    EXPECT_EQ(cpu.cells[k].contacts.pair, ref.cells[k].contacts.pair) << "target " << k;
  }
  ASSERT_EQ(cpu.rows.size(), ref.rows.size());
  for (std::size_t k = 0; k < cpu.rows.size(); ++k) {
    EXPECT_EQ(cpu.rows[k].step, ref.rows[k].step) << "row " << k;
    EXPECT_TRUE(tsupport::same_bits(cpu.rows[k].pressure, ref.rows[k].pressure)) << "row " << k;
    EXPECT_TRUE(tsupport::same_bits(cpu.rows[k].dissipated_total, ref.rows[k].dissipated_total)) << "row " << k;
  }
}

}  // namespace
