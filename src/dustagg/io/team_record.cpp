#include "dustagg/io/team_record.hpp"

#include "dustagg/engine/thread_budget.hpp"

namespace dustagg {

nlohmann::json team_json(const TeamStats& t) {
  return {{"policy", team_policy_description()},
          {"reduced_s", t.reduced_s},
          {"trials", t.trials},
          {"reductions", t.reductions},
          {"probes", t.probes},
          {"last_run_queue_wait", t.last_wait},
          {"largest_team", t.largest_team}};
}

TeamStats team_from_json(const nlohmann::json& j) {
  TeamStats t;
  if (!j.is_object()) return t;
  t.reduced_s = j.value("reduced_s", 0.0);
  t.trials = j.value("trials", 0L);
  t.reductions = j.value("reductions", 0L);
  t.probes = j.value("probes", 0L);
  t.last_wait = j.value("last_run_queue_wait", 0.0);
  t.largest_team = j.value("largest_team", 0);
  return t;
}

}  // namespace dustagg
