#include "dustagg/study/tasks.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace dustagg {

const char* to_string(Stage s) {
  switch (s) {
    case Stage::Bcca: return "bcca";
    case Stage::Compress: return "compress";
    case Stage::Sphere: return "sphere";
    case Stage::Collide: return "collide";
  }
  return "?";
}

Stage stage_from_string(const std::string& s) {
  for (Stage st : {Stage::Bcca, Stage::Compress, Stage::Sphere, Stage::Collide})
    if (s == to_string(st)) return st;
  throw std::invalid_argument("unknown stage '" + s + "' (bcca, compress, sphere, collide)");
}

std::string phi_tag(double phi) { return fmt::format("{}", phi); }
std::string material_path(const std::string& dir) { return (fs::path(dir) / "material.toml").string(); }

namespace {
// Seeds derived from the study seed and the grid coordinates, so that a task's randomness does
// not depend on which other tasks exist (growing a grid keeps the finished runs valid).
uint64_t mix(uint64_t a, uint64_t b) {
  uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (z ^ (z >> 31)) & 0x7FFFFFFFFFFFull;
}
}  // namespace

std::vector<StudyTask> plan_study(const StudySpec& s, const std::string& dir) {
  const fs::path d(dir);
  const std::string mat = material_path(dir);
  std::vector<StudyTask> t;
  std::vector<std::size_t> bcca_of(s.samples + 1), compress_of(s.samples + 1);
  std::string phis;
  for (double phi : s.filling_factors) phis += (phis.empty() ? "" : ",") + phi_tag(phi);
  for (int k = 1; k <= s.samples; ++k) {
    StudyTask b;
    b.id = fmt::format("bcca_s{}", k);
    b.stage = Stage::Bcca;
    b.sample = k;
    b.done_file = (d / "prep" / fmt::format("bcca_s{}.agg", k)).string();
    b.args = {"bcca", "--file", mat, "--monomers", std::to_string(s.bcca_monomers), "--seed",
              std::to_string(mix(s.seed, 1000 + k)), "-o", b.done_file};
    bcca_of[k] = t.size();
    t.push_back(b);
  }
  for (int k = 1; k <= s.samples; ++k) {
    StudyTask c;
    c.id = fmt::format("compress_s{}", k);
    c.stage = Stage::Compress;
    c.sample = k;
    const std::string prefix = (d / "prep" / fmt::format("cell_s{}", k)).string();
    // The last (largest) target is written last, so its existence means the pass finished.
    c.done_file = fmt::format("{}_phi{}.agg", prefix, phi_tag(s.filling_factors.back()));
    c.args = {"compress", t[bcca_of[k]].done_file, "--phi", phis, "--strain-rate", fmt::format("{}", s.strain_rate),
              "-o", prefix};
    c.deps = {bcca_of[k]};
    compress_of[k] = t.size();
    t.push_back(c);
  }
  std::vector<std::size_t> sphere_index;
  for (double phi : s.filling_factors)
    for (double R : s.radii_r1.at(phi))
      for (int k = 1; k <= s.samples; ++k) {
        StudyTask sp;
        sp.id = fmt::format("sphere_phi{}_R{}_s{}", phi_tag(phi), R, k);
        sp.stage = Stage::Sphere;
        sp.phi = phi; sp.radius_r1 = R; sp.sample = k;
        sp.done_file = (d / "prep" / (sp.id + ".agg")).string();
        const std::string cell = (d / "prep" / fmt::format("cell_s{}_phi{}.agg", k, phi_tag(phi))).string();
        sp.args = {"sphere", cell, "--radius", fmt::format("{}", R), "--seed",
                   std::to_string(mix(s.seed, static_cast<uint64_t>(phi * 1e4) * 100000 + static_cast<uint64_t>(R * 10) * 10 + k)),
                   "-o", sp.done_file};
        if (s.relax_fast) sp.args.push_back("--relax-fast");
        sp.deps = {compress_of[k]};
        sphere_index.push_back(t.size());
        t.push_back(sp);
      }
  for (std::size_t si : sphere_index) {
    const StudyTask sp = t[si];
    for (double v : s.velocities_m_s) {
      StudyTask c;
      c.id = fmt::format("collide_phi{}_R{}_s{}_v{:.3f}", phi_tag(sp.phi), sp.radius_r1, sp.sample, v);
      c.stage = Stage::Collide;
      c.phi = sp.phi; c.radius_r1 = sp.radius_r1; c.sample = sp.sample; c.v_m_s = v;
      const std::string run = (d / "runs" / c.id.substr(8)).string();
      c.done_file = (fs::path(run) / "summary.json").string();
      // The orientation seed is per (phi, R, sample) and shared by all velocities (PHYSICS.md 7).
      c.args = {"collide", sp.done_file, "--velocity", fmt::format("{}", v), "--seed",
                std::to_string(mix(s.seed, 7 + static_cast<uint64_t>(sp.phi * 1e4) * 1000 + static_cast<uint64_t>(sp.radius_r1) * 10 + sp.sample)),
                "--dt", fmt::format("{}", s.dt), "--end-coefficient", fmt::format("{}", s.end_coefficient), "-q", "-o", run};
      if (s.stop_when_separated) c.args.push_back("--stop-when-separated");
      if (s.snapshot_every > 0) { c.args.push_back("--snapshot-every"); c.args.push_back(std::to_string(s.snapshot_every)); }
      c.deps = {si};
      t.push_back(c);
    }
  }
  return t;
}

bool task_done(const StudyTask& t) { return fs::exists(t.done_file); }

std::vector<std::size_t> tasks_of_stage(const std::vector<StudyTask>& tasks, Stage s) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < tasks.size(); ++i) if (tasks[i].stage == s) out.push_back(i);
  return out;
}

}  // namespace dustagg
