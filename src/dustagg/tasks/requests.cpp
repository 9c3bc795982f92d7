#include "dustagg/tasks/requests.hpp"

#include <fmt/format.h>

#include <type_traits>

#include "dustagg/io/material_file.hpp"

namespace dustagg {

Material MaterialSource::resolve() const {
  if (!file.empty()) return read_material_file(file);
  return material_preset(preset);
}

RelaxOptions RelaxChoice::resolve() const {
  RelaxOptions o = fast ? RelaxOptions::fast() : RelaxOptions{};
  if (stable >= 0) o.stable_time = stable;
  if (min >= 0) o.min_time = min;
  if (max >= 0) o.max_time = max;
  if (ke >= 0) o.ke_per_monomer = ke;
  if (damping >= 0) o.damping = damping;
  return o;
}

namespace {

nlohmann::json to_json(const BccaRequest& r) {
  return {{"command", "bcca"}, {"material_preset", r.material.preset}, {"material_file", r.material.file},
          {"monomers", r.monomers}, {"seed", r.seed}, {"output", r.output}};
}

nlohmann::json to_json(const CompressRequest& r) {
  nlohmann::json j = {{"command", "compress"}, {"input", r.input}, {"targets", r.targets}, {"strain_rate_per_tc", r.strain_rate},
          {"damping_kn", r.damping}, {"dt_tc", r.dt}, {"log_every_tc", r.log_every}, {"hold_tc", r.hold},
          {"checkpoint_every_min", r.checkpoint_min}, {"no_fast_approach", r.no_fast_approach}, {"force", r.force},
          {"output_prefix", r.output_prefix}};
  if (r.device != "cpu") j["device"] = r.device;
  return j;
}

nlohmann::json to_json(const SphereRequest& r) {
  const RelaxChoice& x = r.relax;
  nlohmann::json j = {{"command", "sphere"}, {"cell", r.cell}, {"radius_r1", r.radius_r1}, {"seed", r.seed},
          {"max_radius_cells", r.max_radius_cells},
          {"relax", {{"fast", x.fast}, {"stable_tc", x.stable}, {"min_tc", x.min}, {"max_tc", x.max},
                     {"ke_per_monomer", x.ke}, {"damping_kn", x.damping}}},
          {"no_relax", r.no_relax}, {"force", r.force}, {"output", r.output}};
  if (r.device != "cpu") j["device"] = r.device;
  return j;
}

nlohmann::json to_json(const CollideRequest& r) {
  const CollisionConfig& c = r.cfg;
  nlohmann::json j = {{"command", "collide"}, {"a", r.a}, {"b", r.b}, {"output", r.output},
          {"v_imp_m_s", c.v_imp_m_s}, {"seed", c.seed}, {"dt_tc", c.dt}, {"end_coefficient", c.end_coefficient},
          {"footnote_factor", c.footnote_factor}, {"impact_parameter_r1", c.impact_parameter_r1}, {"gap_r1", c.gap_r1},
          {"radius_r1", c.radius_r1}, {"sample_every", c.sample_every}, {"snapshot_every", c.snapshot_every},
          {"snapshots", c.snapshots}, {"checkpoint_every_s", c.checkpoint_every_s}, {"early_end", to_string(c.early_end)}, {"progress", c.progress},
          {"force", r.force}};
  if (r.device != "cpu") j["device"] = r.device;
  return j;
}

// Numbers as the planner always wrote them: the shortest text that reads back to the same value.
std::string num(double x) { return fmt::format("{}", x); }
template <class I> std::string whole(I x) { return std::to_string(x); }

struct Args {
  std::vector<std::string> v;
  void add(std::initializer_list<std::string> a) { v.insert(v.end(), a); }
  void option(const char* name, const std::string& value) { v.push_back(name); v.push_back(value); }
  template <class T> void option_if(const char* name, T value, T fallback) {
    if (value == fallback) return;
    if constexpr (std::is_same_v<T, std::string>) option(name, value);
    else if constexpr (std::is_floating_point_v<T>) option(name, num(value));
    else option(name, whole(value));
  }
  void flag_if(const char* name, bool on) { if (on) v.push_back(name); }
};

std::vector<std::string> args_of(const BccaRequest& r) {
  Args a;
  a.add({"bcca"});
  if (!r.material.file.empty()) a.option("--file", r.material.file);
  else a.option_if("--preset", r.material.preset, MaterialSource{}.preset);
  a.option("--monomers", whole(r.monomers));
  a.option("--seed", whole(r.seed));
  a.option("-o", r.output);
  return a.v;
}

std::vector<std::string> args_of(const CompressRequest& r) {
  const CompressRequest d;
  Args a;
  std::string phis;
  for (double phi : r.targets) {
    if (!phis.empty()) phis += ',';
    phis += num(phi);
  }
  a.add({"compress", r.input, "--phi", phis, "--strain-rate", num(r.strain_rate), "-o", r.output_prefix});
  a.option_if("--damping", r.damping, d.damping);
  a.option_if("--dt", r.dt, d.dt);
  a.option_if("--log-every", r.log_every, d.log_every);
  a.option_if("--hold", r.hold, d.hold);
  a.option_if("--checkpoint-every", r.checkpoint_min, d.checkpoint_min);
  a.flag_if("--no-fast-approach", r.no_fast_approach);
  a.flag_if("--force", r.force);
  a.option_if("--device", r.device, std::string("cpu"));
  return a.v;
}

std::vector<std::string> args_of(const SphereRequest& r) {
  Args a;
  a.add({"sphere", r.cell, "--radius", num(r.radius_r1), "--seed", whole(r.seed), "-o", r.output});
  a.option_if("--max-radius-cells", r.max_radius_cells, SphereRequest{}.max_radius_cells);
  a.flag_if("--no-relax", r.no_relax);
  a.flag_if("--relax-fast", r.relax.fast);
  const double unset = -1;
  a.option_if("--relax-ke", r.relax.ke, unset);
  a.option_if("--relax-stable", r.relax.stable, unset);
  a.option_if("--relax-min", r.relax.min, unset);
  a.option_if("--relax-max", r.relax.max, unset);
  a.option_if("--relax-damping", r.relax.damping, unset);
  a.flag_if("--force", r.force);
  a.option_if("--device", r.device, std::string("cpu"));
  return a.v;
}

std::vector<std::string> args_of(const CollideRequest& r) {
  const CollisionConfig& c = r.cfg;
  const CollisionConfig d;
  Args a;
  a.add({"collide", r.a});
  if (!r.b.empty()) a.add({r.b});
  a.add({"--velocity", num(c.v_imp_m_s), "--seed", whole(c.seed), "--dt", num(c.dt), "--end-coefficient",
         num(c.end_coefficient), "--early-end", to_string(c.early_end)});
  a.flag_if("-q", !c.progress);
  a.option("-o", r.output);
  a.option_if("--snapshot-every", c.snapshot_every, d.snapshot_every);
  a.option_if("--impact-parameter", c.impact_parameter_r1, d.impact_parameter_r1);
  a.option_if("--gap", c.gap_r1, d.gap_r1);
  a.option_if("--radius", c.radius_r1, d.radius_r1);
  a.option_if("--sample-every", c.sample_every, d.sample_every);
  a.option_if("--checkpoint-every", c.checkpoint_every_s, d.checkpoint_every_s);
  // The command's default is a movie (kCollideSnapshots), the request's none: say it when they differ.
  if (c.snapshot_every == 0) a.option_if("--snapshots", c.snapshots, kCollideSnapshots);
  a.flag_if("--force", r.force);
  a.option_if("--device", r.device, std::string("cpu"));
  return a.v;
}

}  // namespace

void set_device(StageRequest& r, const std::string& device) {
  std::visit([&](auto& q) {
    if constexpr (!std::is_same_v<std::decay_t<decltype(q)>, BccaRequest>) q.device = device;
  }, r);
}

namespace {

// Plain words pass as they are; anything a shell would split or expand goes in single quotes.
std::string quoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=.,/:@%") ==
                        std::string::npos)
    return s;
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

}  // namespace

nlohmann::json request_json(const StageRequest& r) {
  return std::visit([](const auto& x) { return to_json(x); }, r);
}

std::vector<std::string> request_args(const StageRequest& r) {
  return std::visit([](const auto& x) { return args_of(x); }, r);
}

std::string shell_command(const std::string& program, const std::vector<std::string>& args) {
  std::string s = quoted(program);
  for (const auto& a : args) {
    s += ' ';
    s += quoted(a);
  }
  return s;
}

}  // namespace dustagg
