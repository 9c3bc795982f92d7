#include "dustagg/cli/relax_run.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <optional>

#include "dustagg/cli/common.hpp"
#include "dustagg/io/checkpoint_file.hpp"

namespace dustagg::cli {

RelaxReport run_relaxation(Aggregate& agg, const MaterialConstants& c, const RelaxOptions& opt, const std::string& name,
                           const RelaxCheckpointing* ckp) {
  ProgressLine line(name + " relax");
  const double n = static_cast<double>(agg.size());
  RelaxHooks hooks;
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
    const std::atomic<bool>& stop = stop_on_signals();
    hooks.stop = [&stop] { return stop.load(); };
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
  }, ckp ? &hooks : nullptr);
  line.finish();
  if (r.interrupted) {
    report_interrupted(fmt::format("{} relax step", name));
    std::exit(kInterruptedExit);
  }
  if (ckp) remove_checkpoint(ckp->path);
  fmt::print(stderr, "{} relax: {:.4g} t_c, {} (contacts {} -> {}, monomers {} -> {}), {:.1f} s\n", name, r.time,
             r.converged ? "converged" : "stopped at the cap", r.contacts_before, r.contacts_after, r.monomers_before,
             r.monomers_after, line.elapsed_s());
  fmt::print(stderr, "{}\n", timing_breakdown(r.timers));
  return r;
}

}  // namespace dustagg::cli
