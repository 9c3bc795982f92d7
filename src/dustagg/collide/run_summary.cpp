#include "dustagg/collide/run_summary.hpp"

namespace dustagg {

std::size_t row_at(const std::vector<SeriesRow>& rows, double t) {
  for (std::size_t k = 0; k < rows.size(); ++k) if (rows[k][col::T] >= t) return k;
  return rows.empty() ? 0 : rows.size() - 1;
}

PhaseSummary phase_summary(const std::vector<SeriesRow>& rows, const PhaseTracker& tr, const PhaseSummaryInput& in) {
  using namespace col;
  PhaseSummary out;
  if (!tr.contacted() || rows.empty()) return out;
  const double E = in.E_unit_J, ts = in.t_c_s, K = in.K_ini;
  const double t_K = tr.t_K_ >= 0 ? tr.t_K_ : tr.t_mc_;
  const double t_ret = tr.t_ret_ >= 0 ? tr.t_ret_ : in.t_now;
  const SeriesRow& r_contact = rows[row_at(rows, tr.t_contact_)];
  const SeriesRow& r_mc = rows[row_at(rows, tr.t_mc_)];
  const SeriesRow& r_K = rows[row_at(rows, t_K)];
  const SeriesRow& r_ret = rows[row_at(rows, t_ret)];
  const SeriesRow& r_end = rows.back();
  out.phases = {{"t_contact_s", tr.t_contact_ * ts}, {"t_max_compression_s", tr.t_mc_ * ts},
                {"t_max_K_after_s", tr.t_K_ >= 0 ? nlohmann::json(tr.t_K_ * ts) : nlohmann::json(nullptr)},
                {"t_return_s", tr.t_ret_ >= 0 ? nlohmann::json(tr.t_ret_ * ts) : nlohmann::json(nullptr)},
                {"t_end_s", in.t_now * ts}};
  const double dU_max = r_mc[UN] - in.U0;
  out.ratios = {{"Delta_U_max_J", dU_max * E},
                {"K_pull_max_J", tr.K_max_ >= 0 ? tr.K_max_ * E : 0.0},
                {"compression_efficiency", dU_max / K},
                {"transition_efficiency", tr.K_max_ >= 0 && dU_max != 0 ? tr.K_max_ / dU_max : 0.0},
                {"stretching_dissipation_ratio", dU_max != 0 ? (r_ret[EDIS] - r_mc[EDIS]) / dU_max : 0.0},
                {"U_bind_at_max_compression_J", r_mc[NCB] * in.E_break * E},
                {"contacts_between_at_max_compression", static_cast<int64_t>(r_mc[NCB])}};
  auto fracs = [&](const SeriesRow& a, const SeriesRow& b) {
    return nlohmann::json{{"normal", (b[EDN] - a[EDN]) / K}, {"slide", (b[EDS] - a[EDS]) / K},
                          {"roll", (b[EDR] - a[EDR]) / K},   {"twist", (b[EDT] - a[EDT]) / K},
                          {"total", (b[EDIS] - a[EDIS]) / K}};
  };
  out.fractions = {{"compression", fracs(r_contact, r_mc)}, {"transition", fracs(r_mc, r_K)},
                   {"stretching", fracs(r_K, r_end)}, {"whole_run", fracs(rows.front(), r_end)}};
  return out;
}

}  // namespace dustagg
