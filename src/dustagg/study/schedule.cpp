#include "dustagg/study/schedule.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <variant>

#include "dustagg/prepare/relax.hpp"

namespace dustagg {

namespace {
// Monomers of a sphere of radius R (r1) cut from a cell of filling factor phi.
double sphere_monomers(double phi, double R) { return phi * R * R * R; }
constexpr double kTouchFillingFactor = 0.005;
// t_end = C_end (R / r1) (v / 1 m/s)^-1 t_c (docs/physics.md A2), two bodies.
double collision_work(double phi, double R, const CollisionConfig& cfg) {
  const double t_end = cfg.end_coefficient * R / cfg.v_imp_m_s;
  return 2 * sphere_monomers(phi, R) * t_end / cfg.dt;
}
// A search's rungs that may follow this collision's cell: one sample's collision at each (the
// samples run side by side, the rungs one after another).
double search_work_after(const StudyTask& t) {
  const auto* c = std::get_if<CollideRequest>(&t.request);
  if (!c) return 0;
  double w = 0;
  for (double R : t.search_rungs_after) w += collision_work(t.phi, R, c->cfg);
  return w;
}
}  // namespace

double estimated_work(const StudyTask& t, const std::vector<StudyTask>& tasks) {
  return std::visit(
      [&](const auto& r) -> double {
        using R = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<R, BccaRequest>) {
          return static_cast<double>(r.monomers);
        } else if constexpr (std::is_same_v<R, CompressRequest>) {
          double monomers = 0;
          for (std::size_t d : t.deps)
            if (const auto* b = std::get_if<BccaRequest>(&tasks[d].request)) monomers += static_cast<double>(b->monomers);
          const double phi_max = r.targets.empty() ? 0.5 : *std::max_element(r.targets.begin(), r.targets.end());
          const double time = std::log(std::max(phi_max, 2 * kTouchFillingFactor) / kTouchFillingFactor) / r.strain_rate;
          return monomers * time / r.dt;
        } else if constexpr (std::is_same_v<R, SphereRequest>) {
          if (r.no_relax) return sphere_monomers(t.phi, t.radius_r1);
          const RelaxOptions o = r.relax.resolve();
          return sphere_monomers(t.phi, t.radius_r1) * std::min(o.min_time + o.stable_time, o.max_time) / o.dt;
        } else {
          return collision_work(t.phi, t.radius_r1, r.cfg);
        }
      },
      t.request);
}

std::vector<double> critical_path_work(const std::vector<StudyTask>& tasks) {
  const std::size_t n = tasks.size();
  std::vector<std::vector<std::size_t>> waiting(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d : tasks[i].deps) {
      if (d >= i) throw std::logic_error("study plan lists task " + tasks[i].id + " before a task it waits for");
      waiting[d].push_back(i);
    }
  // Plans list a task after its dependencies (study/tasks.cpp), so one pass from the end suffices.
  std::vector<double> path(n, 0);
  for (std::size_t i = n; i-- > 0;) {
    double after = search_work_after(tasks[i]);
    for (std::size_t w : waiting[i]) after = std::max(after, path[w]);
    path[i] = estimated_work(tasks[i], tasks) + after;
  }
  return path;
}

std::vector<int> granted_teams(int pool, int base, const std::vector<double>& work, bool task_waiting) {
  const std::size_t n = work.size();
  std::vector<int> team(n, base);
  const int spare = pool - base * static_cast<int>(n);
  if (task_waiting || n == 0 || spare <= 0) return team;
  for (auto& t : team) t += spare / static_cast<int>(n);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
  for (int k = 0; k < spare % static_cast<int>(n); ++k) ++team[order[static_cast<std::size_t>(k)]];
  return team;
}

double study_eta_s(const std::vector<EtaTask>& tasks, int slots) {
  constexpr std::size_t kStages = 4;
  const auto stage_index = [](Stage st) { return static_cast<std::size_t>(st); };
  std::array<double, kStages> stage_s{}, stage_work{};
  double steps_s = 0, steps_work = 0;  // the stages whose work is in particle-steps
  for (const EtaTask& t : tasks) {
    if (t.state != EtaState::Finished || !(t.work > 0)) continue;
    stage_s[stage_index(t.stage)] += t.seconds;
    stage_work[stage_index(t.stage)] += t.work;
    if (t.stage != Stage::Bcca) { steps_s += t.seconds; steps_work += t.work; }
  }
  const auto pace = [&](Stage st) {
    const std::size_t k = stage_index(st);
    if (stage_work[k] > 0) return stage_s[k] / stage_work[k];
    if (st != Stage::Bcca && steps_work > 0) return steps_s / steps_work;
    return std::numeric_limits<double>::quiet_NaN();
  };
  const std::size_t n = tasks.size();
  std::vector<double> left(n, 0);
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const EtaTask& t = tasks[i];
    if (t.state != EtaState::Waiting && t.state != EtaState::Running) continue;
    left[i] = t.work * pace(t.stage);
    if (t.state == EtaState::Running) left[i] = std::max(0.0, left[i] - t.seconds);
    total += left[i];
  }
  if (!std::isfinite(total)) return std::numeric_limits<double>::quiet_NaN();
  // The longest chain left: from the end of the plan back (dependencies are listed first).
  std::vector<double> chain(left);
  double longest = 0;
  for (std::size_t i = n; i-- > 0;) {
    longest = std::max(longest, chain[i]);
    for (std::size_t d : tasks[i].deps)
      if (d < i) chain[d] = std::max(chain[d], left[d] + chain[i]);
  }
  return std::max(total / std::max(1, slots), longest);
}

}  // namespace dustagg
