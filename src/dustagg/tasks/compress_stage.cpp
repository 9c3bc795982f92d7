// The compress stage: squeeze an aggregate by its own periodic images (docs/physics.md 6), writing the
// cell at each requested filling factor, a CSV log, a progress line, and checkpoints to resume.
#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "dustagg/prepare/aggregate_stats.hpp"
#include "dustagg/prepare/compress.hpp"
#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/progress_line.hpp"
#include "dustagg/tasks/console.hpp"
#include "dustagg/tasks/run_stage.hpp"

namespace fs = std::filesystem;

namespace dustagg {

namespace {

constexpr const char* kCsvHeader =
    "step,t_tc,t_s,phi,L_r1,L_m,pressure_Pa,pressure_contacts_Pa,P_comp_Pa,mean_coordination,contacts,"
    "E_kin_J,E_elastic_J,E_dis_damp_J,E_dis_total_J,wall_s";

std::string csv_row(const CompressRow& r, const MaterialConstants& c, double wall_s) {
  const double pcomp = compressive_strength(r.phi, c.E_roll_J, c.r1 * c.delta_c_m);
  return fmt::format("{},{:.6f},{:.6e},{:.8f},{:.6f},{:.6e},{:.6e},{:.6e},{:.6e},{:.5f},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.1f}",
                     r.step, r.time, r.time * c.t_c_s, r.phi, r.L / c.r1, r.L * c.delta_c_m,
                     r.pressure * c.stress_unit_Pa, r.pressure_contacts * c.stress_unit_Pa, pcomp,
                     r.mean_coordination, r.contacts, r.kinetic * c.E_unit_J, r.elastic * c.E_unit_J,
                     r.dissipated_damp * c.E_unit_J, r.dissipated_total * c.E_unit_J, wall_s);
}

// "0.4" -> "PREFIX_phi0.4.agg": the shortest name that round-trips the requested value.
std::string snapshot_name(const std::string& prefix, double phi) { return fmt::format("{}_phi{}.agg", prefix, phi); }

// On resume keeps the log rows before the checkpoint's time (later ones are recomputed).
void truncate_log(const std::string& path, double t_max) {
  std::ifstream in(path);
  if (!in) return;
  std::string line, kept;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    std::string step, t;
    std::getline(ss, step, ',');
    std::getline(ss, t, ',');
    char* end = nullptr;
    const double tv = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || tv < t_max - 1e-6) kept += line + "\n";  // the resumed run re-emits t_max
  }
  in.close();
  std::ofstream(path, std::ios::trunc) << kept;
}

}  // namespace

RunStatus run_compress(const CompressRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend) {
  std::vector<double> targets = req.targets;
  std::sort(targets.begin(), targets.end());
  AggregateFile f = read_aggregate_file(req.input);
  const MaterialConstants c = derive_constants(f.material);
  const std::size_t n = f.agg.size();
  if (n < 2) throw InputError(req.input, "needs at least two monomers to compress");

  double t0 = 0, wall0 = 0;  // clock and wall time of the run a checkpoint continues
  int64_t step0 = 0;
  // A cell written by an older dustagg's periodic checkpoint (PREFIX_checkpoint.agg) or any
  // cell continues from its own state (not bit for bit); an open aggregate starts a run that
  // checkpoints to PREFIX.checkpoint and resumes from it bit for bit.
  const bool from_cell = f.agg.box.periodic;
  const std::string ckpt = req.output_prefix + ".checkpoint";
  const std::string log_path = req.output_prefix + ".csv", part = log_path + ".part";
  if (req.force) remove_checkpoint(ckpt);
  const nlohmann::json identity = {{"input", req.input}, {"input_xxh64", file_xxh64(req.input)}, {"targets", targets},
                                   {"strain_rate_per_tc", req.strain_rate}, {"damping_kn", req.damping}, {"dt_tc", req.dt},
                                   {"log_every_tc", req.log_every}, {"hold_tc", req.hold}, {"no_fast_approach", req.no_fast_approach}};
  std::optional<Checkpoint> ck;
  if (!from_cell) ck = find_checkpoint(ckpt, "compress", identity);
  if (ck) {
    const auto bytes = ck->run.value("log_bytes", uint64_t{0});
    std::error_code ec;
    if (!fs::exists(part, ec) || fs::file_size(part, ec) < bytes) {
      fmt::print(stderr, "dustagg: warning: {}: shorter than its checkpoint {} expects; starting over\n", part, ckpt);
      ck.reset();
    } else {
      fs::resize_file(part, bytes);  // rows after the checkpoint are written again
    }
  }
  Aggregate cell;
  if (from_cell) {
    t0 = f.properties.value("time_tc", 0.0);
    step0 = f.properties.value("step", int64_t{0});
    wall0 = f.properties.value("wall_s", 0.0);
    cell = std::move(f.agg);
  } else if (!ck) {
    cell = make_initial_cell(f.agg, c.r1);
  }
  nlohmann::json params;
  if (ck) {
    params = ck->run.at("parameters");
    wall0 = ck->run.value("wall_s", 0.0);
  } else {
    const double phi_now = cell_filling_factor(n, cell.box.L, c.r1);
    // A checkpoint continues the same run: the targets it has already passed were written then.
    if (from_cell && f.properties.value("checkpoint", false))
      std::erase_if(targets, [&](double p) { return p <= phi_now * (1 + 1e-12); });
    if (targets.empty()) throw InputError("--phi", "every target lies below the checkpoint's filling factor");
    for (double p : targets)
      if (!(p > phi_now))
        throw InputError("--phi", fmt::format("target {} is not above the input's filling factor {:.4g}", p, phi_now));
    params = {{"targets", targets}, {"strain_rate_per_tc", req.strain_rate}, {"damping_kn", req.damping},
              {"dt_tc", req.dt}, {"hold_tc", req.hold}, {"fast_approach", !from_cell && !req.no_fast_approach},
              {"L0_r1", cell.box.L / c.r1}, {"phi0", phi_now}, {"input", req.input}};
  }

  CompressOptions opt;
  opt.targets = targets;
  opt.strain_rate = req.strain_rate;
  opt.damping = req.damping;
  opt.dt = req.dt;
  opt.fast_approach = !from_cell && !req.no_fast_approach;
  opt.log_every = req.log_every;
  opt.hold_time = req.hold;
  if (from_cell) truncate_log(part, t0);
  const bool fresh_log = !(from_cell || ck) || !std::ifstream(part).good();
  std::ofstream log(part, fresh_log ? std::ios::trunc : std::ios::app);
  if (!log) throw InputError(part, "cannot open the log for writing");
  if (fresh_log) log << kCsvHeader << "\n";

  ProgressLine line("compress");
  auto last_ckpt = std::chrono::steady_clock::now();
  auto cell_file = [&](const Stepper& sys, double phi) {
    AggregateFile out;
    out.agg = extract_aggregate(sys);
    out.material = f.material;
    out.kind = "periodic_cell";
    out.provenance = f.provenance;
    add_provenance(out, "compress", params);
    const double P = virial_pressure(sys) * c.stress_unit_Pa;
    out.properties = {{"builder", "compress"}, {"phi", phi}, {"L_r1", sys.box().L / c.r1}, {"time_tc", sys.time()},
                      {"step", sys.step_count()}, {"wall_s", wall0 + line.elapsed_s()}, {"strain_rate_per_tc", req.strain_rate}, {"pressure_Pa", P},
                      {"P_comp_Pa", compressive_strength(phi, c.E_roll_J, c.r1 * c.delta_c_m)},
                      {"mean_coordination", 2.0 * sys.contacts().size() / static_cast<double>(n)},
                      {"source", f.properties}};
    return out;
  };
  CompressCallbacks cb;
  cb.backend = backend;
  cb.log = [&](const CompressRow& r) { log << csv_row(r, c, wall0 + line.elapsed_s()) << "\n"; };
  cb.progress = [&](const CompressProgress& p) {
    const double wall = line.elapsed_s();
    const double eta = p.time_done > 0 ? p.remaining_time * wall / p.time_done : -1;
    line.update(fmt::format("phi {:.4f} -> {}, L {:.2f} r1, t {:.4g} t_c, {} elapsed, ETA {}", p.phi, targets.back(),
                            p.L / c.r1, p.time, format_duration(wall), format_duration(eta)));
  };
  cb.stop = [&] { return stop.load(); };
  double t_stop = 0;
  cb.checkpoint = [&](const Stepper& sys, const CompressCursor& cur, bool stopping) {
    const auto now = std::chrono::steady_clock::now();
    if (!stopping && (!(req.checkpoint_min > 0) || std::chrono::duration<double>(now - last_ckpt).count() < 60 * req.checkpoint_min))
      return;
    last_ckpt = now;
    log.flush();
    if (!log) throw InputError(part, "write failed (disk full?)");
    const nlohmann::json run = {{"next", cur.next}, {"L_start", cur.L_start}, {"k", cur.k}, {"held", cur.held},
                                {"wall_s", wall0 + line.elapsed_s()}, {"log_bytes", fs::file_size(part)},
                                {"parameters", params}};
    write_checkpoint(ckpt, "compress", identity, run, sys);
    if (stopping) t_stop = sys.time();
  };
  double t_end = t0;
  cb.snapshot = [&](double phi, const Stepper& sys) {
    t_end = sys.time();
    const std::string path = snapshot_name(req.output_prefix, phi);
    write_aggregate_file(path, cell_file(sys, phi));
    line.update(fmt::format("phi {} reached at t {:.4g} t_c: {} contacts, mean coordination {:.3f} (Arakawa {:.3f}) -> {}",
                            phi, sys.time(), sys.contacts().size(), 2.0 * sys.contacts().size() / n,
                            arakawa_coordination(phi), path), true);
    line.finish();
  };
  StepTimers timers;
  bool interrupted = false;
  if (ck) {
    System& sys = ck->sys;
    const CompressCursor cur{ck->run.at("next").get<std::size_t>(), ck->run.at("L_start").get<double>(),
                             ck->run.at("k").get<int64_t>(), ck->run.at("held").get<int64_t>()};
    fmt::print(stderr, "{}\n", resuming_message("the compression", ckpt, fmt::format("t = {:.6g} t_c (step {}, phi {:.4f})",
                                sys.time(), sys.step_count(), cell_filling_factor(n, sys.box().L, c.r1))));
    t_end = sys.time();
    timers = continue_compression(sys, opt, cb, cur, &interrupted);
  } else {
    timers = compress_cell(std::move(cell), ContactParams::from(c), opt, cb, t0, step0, &interrupted);
  }
  line.finish();
  log.close();
  if (!log) throw InputError(part, "write failed (disk full?)");
  if (interrupted) {
    report_interrupted(fmt::format("t = {:.6g} t_c", t_stop));
    return RunStatus::Interrupted;
  }
  if (std::rename(part.c_str(), log_path.c_str()) != 0) throw InputError(log_path, "cannot rename the finished log into place");
  remove_checkpoint(ckpt);
  std::remove((req.output_prefix + "_checkpoint.agg").c_str());
  fmt::print("compress: {} monomers to phi {} in {:.4g} t_c ({}); log {}\n", n, fmt::join(targets, ","),
             t_end, format_duration(line.elapsed_s()), log_path);
  fmt::print(stderr, "{}\n", timing_breakdown(timers));
  return RunStatus::Finished;
}

}  // namespace dustagg
