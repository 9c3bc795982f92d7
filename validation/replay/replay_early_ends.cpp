// Replays the early-end rules (collide/settle_rules.hpp, the code the runs use) over the series
// that shadow-mode runs recorded: for each run directory given, the rules are fed its
// timeseries.csv sample by sample (the samples they were fed in the run; SI units throughout, the
// rules being unit-consistent) and the first rule to fire is printed with the outcome at t_end.
// Used to measure a rule on a finished campaign without running it again
// (validation/replay/replay_early_ends.sh).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/collide/settle_rules.hpp"
#include "dustagg/physics/material.hpp"

using namespace dustagg;

int main(int argc, char** argv) {
  double total_end = 0, total_early = 0;
  int runs = 0, changed = 0;
  for (int a = 1; a < argc; ++a) {
    const std::string dir = argv[a];
    std::ifstream sj(dir + "/summary.json");
    if (!sj) continue;
    const auto s = nlohmann::json::parse(sj);
    if (s["early_end"]["mode"] != "shadow") continue;
    const MaterialConstants mc = derive_constants(Material::ice());  // r1 in metres below
    SettleConfig cfg;
    cfg.r1 = mc.r1 * mc.delta_c_m;
    const double t_end = s["t_end_s"].get<double>();
    cfg.bound_hold = 0.1 * t_end;
    SettleRules rules(cfg);
    std::ifstream ts(dir + "/timeseries.csv");
    std::string line;
    std::getline(ts, line);
    while (std::getline(ts, line)) {
      std::vector<double> v;
      std::stringstream row(line);
      for (std::string f; std::getline(row, f, ',');) v.push_back(f == "nan" ? NAN : std::stod(f));
      // t_s, ..., ddelta 2, K_agg 3, ..., contacts_between 16, U_bind 17, f_gro 18
      rules.feed({v[0], v[2], v[18], v[3], v[17], static_cast<int64_t>(v[16])});
    }
    const auto first = rules.first();
    const std::string at_end = s["early_end"]["outcome_at_t_end"];
    const double ps_end = s["early_end"]["particle_steps_at_t_end"].get<double>();
    const double frac = first ? first->t / t_end : 1.0;
    const bool differs = first && (first->sticks() != (at_end == "stick"));
    changed += differs;
    ++runs;
    total_end += ps_end;
    total_early += ps_end * std::min(1.0, frac);
    std::printf("%s %s %.3f %s%s\n", dir.c_str(), first ? to_string(first->rule) : "-", frac, at_end.c_str(),
                differs ? " CHANGED" : "");
  }
  std::printf("runs %d, outcomes changed %d, particle-steps to t_end %.4g, with early ends %.4g: %.2fx fewer\n", runs,
              changed, total_end, total_early, total_early > 0 ? total_end / total_early : 0.0);
  return changed ? 1 : 0;
}
