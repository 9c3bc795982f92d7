#include "dustagg/tasks/relax_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <optional>

#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/progress_line.hpp"
#include "dustagg/tasks/console.hpp"

namespace dustagg {

RelaxReport run_relaxation(Aggregate& agg, const MaterialConstants& c, const RelaxOptions& opt, const std::string& name,
                           const RelaxCheckpointing* ckp, const StepperFactory& backend) {
  ProgressLine line(name + " relax");
  const double n = static_cast<double>(agg.size());
  RelaxHooks hooks;
  hooks.backend = backend;
  std::optional<Checkpoint> ck;
  auto last = std::chrono::steady_clock::now();
  if (ckp) {
    if (ckp->force) remove_checkpoint(ckp->path);
    ck = find_checkpoint(ckp->path, "relax", ckp->identity);
    if (ck) {
      hooks.resume = &ck->sys;
      hooks.cursor = {ck->run.at("last_count").get<int64_t>(), ck->run.at("last_change").get<double>()};
      fmt::print(stderr, "{}\n", resuming_message("the relaxation", ckp->path,
                                                  fmt::format("t = {:.6g} t_c (step {})", ck->sys.time(), ck->sys.step_count())));
    }
    hooks.stop = [stop = ckp->stop] { return stop && stop->load(); };
    hooks.checkpoint = [&](const Stepper& sys, const RelaxCursor& cur, bool stopping) {
      const auto now = std::chrono::steady_clock::now();
      if (!stopping && std::chrono::duration<double>(now - last).count() < ckp->every_s) return;
      last = now;
      write_checkpoint(ckp->path, "relax", ckp->identity, {{"last_count", cur.last_count}, {"last_change", cur.last_change}}, sys);
    };
  }
  const RelaxReport r = relax_aggregate(agg, ContactParams::from(c), opt, [&](const RelaxProgress& p) {
    // The stop needs at least max(min_time, stable_time) and at most max_time.
    const double done = line.elapsed_s(), rate = done / std::max(p.time, 1.0);
    const double left_min = std::max(opt.min_time - p.time, opt.stable_time - p.stable_for);
    line.update(fmt::format("t {:.3g} t_c, contacts {}, KE/N {:.2e}, stable {:.3g} t_c, >= {} left (cap {}), {:.2e} monomer-steps/s",
                            p.time, p.contacts, p.ke_per_monomer, p.stable_for, format_duration(std::max(0.0, left_min) * rate),
                            format_duration(std::max(0.0, opt.max_time - p.time) * rate), n * p.time / opt.dt / std::max(done, 1e-9)));
  }, &hooks);
  line.finish();
  if (r.interrupted) {
    report_interrupted(fmt::format("{} relax step", name));
    return r;
  }
  if (ckp) remove_checkpoint(ckp->path);
  fmt::print(stderr, "{} relax: {:.4g} t_c, {} (contacts {} -> {}, monomers {} -> {}), {:.1f} s\n", name, r.time,
             r.converged ? "converged" : "stopped at the cap", r.contacts_before, r.contacts_after, r.monomers_before,
             r.monomers_after, line.elapsed_s());
  fmt::print(stderr, "{}\n", timing_breakdown(r.timers));
  return r;
}

nlohmann::json relax_options_json(const RelaxOptions& o) {
  return {{"damping_kn", o.damping}, {"dt_tc", o.dt}, {"sample_every_tc", o.sample_every},
          {"stable_time_tc", o.stable_time}, {"ke_per_monomer", o.ke_per_monomer},
          {"min_time_tc", o.min_time}, {"max_time_tc", o.max_time}};
}

nlohmann::json relax_report_json(const RelaxReport& r) {
  return {{"time_tc", r.time}, {"converged", r.converged}, {"monomers_before", r.monomers_before},
          {"monomers_after", r.monomers_after}, {"contacts_before", r.contacts_before},
          {"contacts_after", r.contacts_after}, {"ke_per_monomer_at_stop", r.ke_per_monomer}};
}

}  // namespace dustagg
