#include "dustagg/collide/run_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/vtk_reader.hpp"

namespace dustagg {

using namespace col;

std::vector<ChannelEnergy> difference(const std::vector<ChannelEnergy>& a, const std::vector<ChannelEnergy>& b) {
  std::vector<ChannelEnergy> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    d[i] = a[i];
    if (i < b.size()) d[i] += b[i].scaled(-1.0);
  }
  return d;
}

// Per-monomer arrays of a phase map: the three friction channels and the dominant one (1 slide,
// 2 roll, 3 twist; 0 where nothing was dissipated).
void add_phase_arrays(std::vector<ScalarArray>& out, const std::string& phase, const std::vector<ChannelEnergy>& d,
                      double unit) {
  ScalarArray s{"dis_" + phase + "_slide_J", {}}, r{"dis_" + phase + "_roll_J", {}}, t{"dis_" + phase + "_twist_J", {}},
      n{"dis_" + phase + "_normal_J", {}}, dom{"dominant_" + phase, {}};
  for (const ChannelEnergy& e : d) {
    s.values.push_back(e.slide * unit); r.values.push_back(e.roll * unit); t.values.push_back(e.twist * unit);
    n.values.push_back(e.normal * unit);
    int k = 0;
    double best = 0;
    if (e.slide > best) { best = e.slide; k = 1; }
    if (e.roll > best) { best = e.roll; k = 2; }
    if (e.twist > best) { k = 3; }
    dom.values.push_back(k);
  }
  out.push_back(n); out.push_back(s); out.push_back(r); out.push_back(t); out.push_back(dom);
}

void add_dissipation_arrays(std::vector<ScalarArray>& out, const std::vector<ChannelEnergy>& d, double unit) {
  ScalarArray n{"dis_normal_J", {}}, s{"dis_slide_J", {}}, r{"dis_roll_J", {}}, t{"dis_twist_J", {}}, all{"dis_total_J", {}};
  for (const ChannelEnergy& e : d) {
    n.values.push_back(e.normal * unit); s.values.push_back(e.slide * unit); r.values.push_back(e.roll * unit);
    t.values.push_back(e.twist * unit); all.values.push_back(e.total() * unit);
  }
  out.push_back(n); out.push_back(s); out.push_back(r); out.push_back(t); out.push_back(all);
}

void write_snapshot(const std::string& path, const Aggregate& state, double t_s, int64_t step,
                    const std::vector<ChannelEnergy>& dissipated, const MaterialConstants& mc, const ContactPairs* initial,
                    const std::vector<ScalarArray>& extra) {
  std::vector<ScalarArray> arrays;
  add_dissipation_arrays(arrays, dissipated, mc.E_unit_J);
  arrays.insert(arrays.end(), extra.begin(), extra.end());
  ViewFrame f = view_of(state, mc, arrays, initial);
  f.time_s = t_s;
  f.step = step;
  write_vtp(path, f);
}

std::optional<ContactPairs> initial_contacts(const std::string& dir, bool resumed, const Aggregate& start) {
  if (!resumed) return sorted_pairs(start.contacts);
  try {
    const ViewFrame f = read_vtp((std::filesystem::path(dir) / "snapshots" / "initial.vtp").string());
    ContactPairs out;
    for (const auto& c : f.contacts) out.push_back(pair_order_key(c));
    std::sort(out.begin(), out.end());
    return out;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void write_timeseries(const std::string& path, const RunState& st, const MaterialConstants& c) {
  const double E = c.E_unit_J, Lm = c.delta_c_m, V = c.v_unit_m_s, ts = c.t_c_s;
  const bool have_mc = st.tracker.contacted();
  const double edis_mc = have_mc ? st.rows[row_at(st.rows, st.tracker.t_mc_)][EDIS] : 0;
  std::ostringstream o;
  o << "t_s,delta_agg_m,ddelta_agg_m_per_s,K_agg_J,Delta_U_J,E_kin_J,E_elastic_J,E_dis_J,E_dis_normal_J,E_dis_slide_J,"
       "E_dis_roll_J,E_dis_twist_J,E_dis_pull_J,E_create_J,E_total_J,contacts,contacts_between,U_bind_J,f_gro\n";
  for (const auto& r : st.rows) {
    const double pull = (have_mc && r[T] >= st.tracker.t_mc_) ? (r[EDIS] - edis_mc) * E : 0.0;
    o << fmt::format("{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{},{},{:.9e},{:.6g}\n",
                     r[T] * ts, r[DELTA] * Lm, r[DDELTA] * V, r[KAGG] * E, (r[UN] - st.U0) * E, r[EKIN] * E, r[EEL] * E,
                     r[EDIS] * E, r[EDN] * E, r[EDS] * E, r[EDR] * E, r[EDT] * E, pull, r[ECREATE] * E, r[ETOT] * E,
                     static_cast<int64_t>(r[NC]), static_cast<int64_t>(r[NCB]), r[NCB] * c.E_break * E, r[FGRO]);
  }
  write_text_atomically(path, o.str());
}

// monomer_dissipation.csv: each monomer's initial position and its dissipation per channel in the
// compression and the stretching phase (docs/physics.md 8.6).
void write_monomer_dissipation(const std::string& path, const RunState& st, const Particles& p,
                               const std::vector<ChannelEnergy>& final_dis, const MaterialConstants& mc) {
  std::ostringstream o;
  o << "id,body,x0_m,y0_m,z0_m";
  for (const char* ph : {"compression", "stretching"})
    for (const char* ch : {"normal", "slide", "roll", "twist"}) o << ",dis_" << ph << "_" << ch << "_J";
  o << "\n";
  const auto comp = difference(st.at_mc, st.at_contact);
  const auto str = difference(final_dis, st.at_K.empty() ? st.at_mc : st.at_K);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x = st.x0[i] * mc.delta_c_m;
    o << fmt::format("{},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n", p.id[i],
                     static_cast<int>(p.body[i]), x.x, x.y, x.z, comp[i].normal * mc.E_unit_J,
                     comp[i].slide * mc.E_unit_J, comp[i].roll * mc.E_unit_J, comp[i].twist * mc.E_unit_J,
                     str[i].normal * mc.E_unit_J, str[i].slide * mc.E_unit_J, str[i].roll * mc.E_unit_J,
                     str[i].twist * mc.E_unit_J);
  }
  write_text_atomically(path, o.str());
}

// summary.json's early_end block: the rule that stopped the run (on) or would have (shadow), where
// and with what outcome; in shadow mode also the outcome at t_end and each rule's own firing.
nlohmann::json early_end_json(EarlyEnd mode, const RunState& st, const Outcome& at_end, int64_t steps, std::size_t n,
                              double t_c_s) {
  nlohmann::json j = {{"mode", to_string(mode)}, {"rule", nullptr}, {"t_stop_s", nullptr},
                      {"outcome_at_stop", nullptr}, {"f_gro_at_stop", nullptr}};
  if (mode == EarlyEnd::Off) return j;
  const std::optional<SettleDecision> first = st.rules.first();
  auto record_of = [&](SettleRule r) -> const std::optional<SettleRecord>& {
    return r == SettleRule::TurnedBackJoined ? st.stick_at : (r == SettleRule::ApartReceding ? st.bounce_at : st.bound_at);
  };
  const std::optional<SettleRecord> rec = first ? record_of(first->rule) : std::nullopt;
  if (rec) {
    j["rule"] = to_string(first->rule);
    j["t_stop_s"] = rec->t * t_c_s;
    j["outcome_at_stop"] = rec->outcome;
    j["f_gro_at_stop"] = rec->f_gro;
    j["steps_at_stop"] = rec->step;
    j["particle_steps_at_stop"] = static_cast<double>(n) * static_cast<double>(rec->step);
  }
  if (mode == EarlyEnd::Shadow) {
    j["t_end_s"] = st.t_end * t_c_s;
    j["outcome_at_t_end"] = at_end.kind;
    j["f_gro_at_t_end"] = at_end.f_gro;
    j["fraction_of_t_end"] = rec ? nlohmann::json(rec->t / st.t_end) : nlohmann::json(1.0);
    j["particle_steps_at_t_end"] = static_cast<double>(n) * static_cast<double>(steps);
    auto one = [&](const std::optional<SettleRecord>& r) {
      if (!r) return nlohmann::json(nullptr);
      return nlohmann::json{{"t_s", r->t * t_c_s}, {"outcome", r->outcome}, {"f_gro", r->f_gro}, {"step", r->step}};
    };
    j["rules"] = {{to_string(SettleRule::TurnedBackJoined), one(st.stick_at)},
                  {to_string(SettleRule::ApartReceding), one(st.bounce_at)},
                  {to_string(SettleRule::BoundJoined), one(st.bound_at)}};
  }
  return j;
}

}  // namespace dustagg
