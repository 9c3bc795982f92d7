// The phase summary of a collision (docs/physics.md 8.6) on a synthetic series: contact at t = 1,
// maximum compression at t = 2, maximum pull-back K at t = 3, return at t = 4, end at t = 5, with
// energies chosen so that every ratio and fraction has a value worked out by hand.
#include <gtest/gtest.h>

#include "dustagg/collide/run_summary.hpp"

using namespace dustagg;

namespace {
SeriesRow row(double t, double delta, double ddelta, double K_agg, double U, double edis_slide, double edis_roll, int64_t ncb) {
  SeriesRow r{};
  r[col::T] = t; r[col::DELTA] = delta; r[col::DDELTA] = ddelta; r[col::KAGG] = K_agg; r[col::UN] = U;
  r[col::EDS] = edis_slide; r[col::EDR] = edis_roll; r[col::EDIS] = edis_slide + edis_roll;
  r[col::NCB] = static_cast<double>(ncb);
  return r;
}
}  // namespace

TEST(RunSummary, RatiosAndFractionsOfASyntheticSeries) {
  // K_ini = 10; U0 = -1. Delta U_max = 2 - (-1) = 3 (at t = 2); K_pull max 1.5 (t = 3); dissipation
  // 0 at contact, 1 at mc (slide), 1.5 at K (slide 1.2, roll 0.3), 2.4 at return and at the end.
  const std::vector<SeriesRow> rows{row(0, -1, 1, 10, -1, 0, 0, 0), row(1, 0, 1, 8, -1, 0, 0, 5),
                                    row(2, 1, -0.5, 0, 2, 1, 0, 40), row(3, 0.5, -1, 1.5, 0, 1.2, 0.3, 30),
                                    row(4, 0.2, 0.1, 0.5, -0.5, 1.8, 0.6, 20), row(5, 0.3, 0.1, 0.2, -0.6, 1.8, 0.6, 20)};
  PhaseTracker tr;
  for (const auto& r : rows) tr.feed(r[col::T], r[col::DELTA], r[col::DDELTA], r[col::KAGG], static_cast<int64_t>(r[col::NCB]));
  ASSERT_EQ(tr.t_contact(), 1);
  ASSERT_EQ(tr.t_mc(), 2);
  ASSERT_EQ(tr.t_K(), 3);
  ASSERT_EQ(tr.t_ret(), 4);
  PhaseSummaryInput in;
  in.K_ini = 10; in.U0 = -1; in.E_break = 0.25; in.t_now = 5; in.E_unit_J = 2; in.t_c_s = 1e-9;
  const PhaseSummary s = phase_summary(rows, tr, in);
  EXPECT_DOUBLE_EQ(s.ratios["compression_efficiency"].get<double>(), 0.3);         // 3 / 10
  EXPECT_DOUBLE_EQ(s.ratios["transition_efficiency"].get<double>(), 0.5);          // 1.5 / 3
  EXPECT_NEAR(s.ratios["stretching_dissipation_ratio"].get<double>(), 1.4 / 3, 1e-15);  // (2.4 - 1) / 3
  EXPECT_DOUBLE_EQ(s.ratios["Delta_U_max_J"].get<double>(), 6.0);                  // 3 x 2 J
  EXPECT_DOUBLE_EQ(s.ratios["U_bind_at_max_compression_J"].get<double>(), 20.0);   // 40 x 0.25 x 2 J
  EXPECT_EQ(s.ratios["contacts_between_at_max_compression"].get<int64_t>(), 40);
  EXPECT_NEAR(s.fractions["compression"]["total"].get<double>(), 0.1, 1e-15);        // (1 - 0) / 10
  EXPECT_NEAR(s.fractions["transition"]["slide"].get<double>(), 0.02, 1e-15);        // (1.2 - 1) / 10
  EXPECT_NEAR(s.fractions["transition"]["roll"].get<double>(), 0.03, 1e-15);
  EXPECT_NEAR(s.fractions["stretching"]["total"].get<double>(), 0.09, 1e-15);        // (2.4 - 1.5) / 10
  EXPECT_NEAR(s.fractions["whole_run"]["total"].get<double>(), 0.24, 1e-15);
  EXPECT_DOUBLE_EQ(s.phases["t_return_s"].get<double>(), 4e-9);
  EXPECT_DOUBLE_EQ(s.phases["t_end_s"].get<double>(), 5e-9);
}

TEST(RunSummary, NoContactGivesEmptyBlocks) {
  const std::vector<SeriesRow> rows{row(0, -1, 1, 10, 0, 0, 0, 0), row(1, -0.5, 1, 10, 0, 0, 0, 0)};
  PhaseTracker tr;
  for (const auto& r : rows) tr.feed(r[col::T], r[col::DELTA], r[col::DDELTA], r[col::KAGG], 0);
  const PhaseSummary s = phase_summary(rows, tr, {});
  EXPECT_TRUE(s.phases.empty() && s.ratios.empty() && s.fractions.empty());
}
