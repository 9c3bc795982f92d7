#include "dustagg/collide/run_checkpoint.hpp"

#include <fmt/format.h>

#include <limits>
#include <utility>

#include "dustagg/collide/collision_run.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/legacy_checkpoint.hpp"

namespace dustagg {

namespace {

nlohmann::json record_json(const std::optional<SettleRecord>& r) {
  if (!r) return nullptr;
  return {r->t, r->f_gro, r->step, r->outcome};
}
std::optional<SettleRecord> record_from(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return SettleRecord{j[0].get<double>(), j[1].get<double>(), j[2].get<int64_t>(), j[3].get<std::string>()};
}

nlohmann::json tracker_json(const PhaseTracker& p) {
  return {p.t_contact_, p.t_mc_, p.t_K_, p.t_ret_, p.delta_max_, p.K_max_};
}
PhaseTracker tracker_from(const nlohmann::json& j) {
  PhaseTracker p;
  p.t_contact_ = j[0]; p.t_mc_ = j[1]; p.t_K_ = j[2]; p.t_ret_ = j[3]; p.delta_max_ = j[4]; p.K_max_ = j[5];
  return p;
}

// The driver's arrays of a checkpoint record (today's, or an old one brought to today's layout).
void read_run_arrays(const RecordReader& r, RunState& st) {
  const std::size_t n = r.header()["engine"]["monomers"].get<std::size_t>();
  r.read("x0", "<f8", n, 3, st.x0);
  for (auto [name, v] : {std::pair{"at_contact", &st.at_contact}, {"at_mc", &st.at_mc}, {"at_K", &st.at_K}})
    r.read(name, "<f8", r.rows(name) == 0 ? 0 : n, 5, *v);  // empty until the phase is reached
}

// A collision checkpoint of dustagg before named fields (d9820ef or earlier, io/legacy_checkpoint):
// the same run when its identity, with `stop_when_separated: false` read as today's `early_end:
// "off"`, is this run's (the engine's bits have not changed since, so it continues bit for bit).
// Its series rows lack f_gro, which needs the cluster analysis of states that are gone: NaN for
// those samples. The settle rules start from their initial state (they decide nothing with
// early ends off); `t_last_between` is no longer used. docs/reliability.md.
void read_legacy_checkpoint(const std::string& path, const nlohmann::json& identity, RunState& st, System& sys) {
  Checkpoint ck = read_legacy_collision_checkpoint(path, [&](const RecordReader& r) { read_run_arrays(r, st); });
  nlohmann::json as_today = ck.identity;
  const bool ran_to_t_end = as_today.value("stop_when_separated", true) == false;
  as_today.erase("stop_when_separated");
  as_today["early_end"] = to_string(EarlyEnd::Off);
  if (!ran_to_t_end || !same_run(as_today, identity))
    throw InputError(path, "is a collision checkpoint of dustagg before named fields (d9820ef or earlier) of a different "
                           "run (other inputs or options; such a run continues only with --early-end off); use --force "
                           "to start over");
  try {
    const auto& j = ck.run;
    st.t_end = j.at("t_end"); st.t_footnote = j.at("t_footnote"); st.n_steps = j.at("n_steps");
    st.sample_every = j.at("sample_every"); st.K_ini = j.at("K_ini"); st.U0 = j.at("U0"); st.E0 = j.at("E0");
    for (const auto& old_row : j.at("rows")) {
      SeriesRow r;
      if (old_row.size() != col::FGRO) throw InputError(path, fmt::format("a series row has {} columns, not {}", old_row.size(), +col::FGRO));
      for (std::size_t k = 0; k < col::FGRO; ++k) r[k] = old_row[k].get<double>();
      r[col::FGRO] = std::numeric_limits<double>::quiet_NaN();
      st.rows.push_back(r);
    }
    st.tracker = tracker_from(j.at("tracker"));
    st.footnote_done = j.at("footnote_done"); st.f_gro_footnote = j.at("f_gro_footnote");
    st.n_largest_footnote = j.at("n_largest_footnote");
    st.wall_s = j.at("wall_s");
    for (const auto& e : j.at("snapshots")) st.snapshots.push_back({e[0].get<double>(), e[1].get<std::string>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("old-format collision checkpoint: run fields: ") + e.what());
  }
  if (st.sample_every < 1 || st.n_steps < ck.sys.step_count() || st.x0.size() != ck.sys.particles().size())
    throw InputError(path, "old-format collision checkpoint: run fields do not fit its engine state");
  sys = std::move(ck.sys);
  fmt::print(stderr, "dustagg: warning: {}: a checkpoint of dustagg before named fields; continuing it (f_gro of the {} "
                     "samples before it is unknown: NaN in timeseries.csv)\n", path, st.rows.size());
}

}  // namespace

// The run's own fields and arrays beside the engine state in its checkpoint (io/checkpoint_file.hpp).
void write_run_checkpoint(const std::string& path, const nlohmann::json& identity, const RunState& st, const Stepper& sys) {
  nlohmann::json j = {{"t_end", st.t_end},
                      {"t_footnote", st.t_footnote}, {"n_steps", st.n_steps},
                      {"sample_every", st.sample_every}, {"K_ini", st.K_ini},
                      {"U0", st.U0},                {"E0", st.E0},
                      {"rows", st.rows},            {"tracker", tracker_json(st.tracker)},
                      {"footnote_done", st.footnote_done}, {"f_gro_footnote", st.f_gro_footnote},
                      {"n_largest_footnote", st.n_largest_footnote}, {"rules", st.rules.state()},
                      {"stick_at", record_json(st.stick_at)}, {"bounce_at", record_json(st.bounce_at)},
                      {"bound_at", record_json(st.bound_at)},
                      {"wall_s", st.wall_s}};
  nlohmann::json snaps = nlohmann::json::array();
  for (const auto& e : st.snapshots) snaps.push_back({e.time_s, e.file});
  j["snapshots"] = snaps;
  dustagg::write_checkpoint(path, "collide", identity, j, sys,
                            {{"x0", "<f8", st.x0.size(), 3, st.x0.data()},
                             {"at_contact", "<f8", st.at_contact.size(), 5, st.at_contact.data()},
                             {"at_mc", "<f8", st.at_mc.size(), 5, st.at_mc.data()},
                             {"at_K", "<f8", st.at_K.size(), 5, st.at_K.data()}});
}

bool read_run_checkpoint(const std::string& path, const nlohmann::json& identity, RunState& st, System& sys) {
  if (is_legacy_collision_checkpoint(path)) {
    read_legacy_checkpoint(path, identity, st, sys);
    return true;
  }
  const auto ck = find_checkpoint(path, "collide", identity, [&](const RecordReader& r) {
    read_run_arrays(r, st);
    try {
      const auto& j = r.header()["run"];
      st.t_end = j.at("t_end"); st.t_footnote = j.at("t_footnote"); st.n_steps = j.at("n_steps");
      st.sample_every = j.at("sample_every"); st.K_ini = j.at("K_ini"); st.U0 = j.at("U0"); st.E0 = j.at("E0");
      st.rows = j.at("rows").get<std::vector<SeriesRow>>();
      st.tracker = tracker_from(j.at("tracker"));
      st.footnote_done = j.at("footnote_done"); st.f_gro_footnote = j.at("f_gro_footnote");
      st.n_largest_footnote = j.at("n_largest_footnote");
      st.rules.restore(j.at("rules"));
      st.stick_at = record_from(j.at("stick_at")); st.bounce_at = record_from(j.at("bounce_at"));
      st.bound_at = j.contains("bound_at") ? record_from(j.at("bound_at")) : std::nullopt;  // before the third rule
      st.wall_s = j.at("wall_s");
      for (const auto& e : j.at("snapshots")) st.snapshots.push_back({e[0].get<double>(), e[1].get<std::string>()});
    } catch (const nlohmann::json::exception& e) {
      r.fail(std::string("run fields: ") + e.what());
    }
  });
  if (!ck) return false;
  sys = std::move(ck->sys);
  return true;
}

}  // namespace dustagg
