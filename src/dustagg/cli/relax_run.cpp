#include "dustagg/cli/relax_run.hpp"

#include <fmt/core.h>

#include "dustagg/cli/common.hpp"

namespace dustagg::cli {

RelaxReport run_relaxation(Aggregate& agg, const MaterialConstants& c, const RelaxOptions& opt, const std::string& name) {
  ProgressLine line(name + " relax");
  const double n = static_cast<double>(agg.size());
  const RelaxReport r = relax_aggregate(agg, ContactParams::from(c), opt, [&](const RelaxProgress& p) {
    // The stop needs at least max(min_time, stable_time) and at most max_time.
    const double done = line.elapsed_s(), rate = done / std::max(p.time, 1.0);
    const double left_min = std::max(opt.min_time - p.time, opt.stable_time - p.stable_for);
    line.update(fmt::format("t {:.3g} t_c, contacts {}, KE/N {:.2e}, stable {:.3g} t_c, >= {} left (cap {}), {:.2e} monomer-steps/s",
                            p.time, p.contacts, p.ke_per_monomer, p.stable_for, format_duration(std::max(0.0, left_min) * rate),
                            format_duration(std::max(0.0, opt.max_time - p.time) * rate), n * p.time / opt.dt / std::max(done, 1e-9)));
  });
  line.finish();
  fmt::print(stderr, "{} relax: {:.4g} t_c, {} (contacts {} -> {}, monomers {} -> {}), {:.1f} s\n", name, r.time,
             r.converged ? "converged" : "stopped at the cap", r.contacts_before, r.contacts_after, r.monomers_before,
             r.monomers_after, line.elapsed_s());
  fmt::print(stderr, "{}\n", timing_breakdown(r.timers));
  return r;
}

}  // namespace dustagg::cli
