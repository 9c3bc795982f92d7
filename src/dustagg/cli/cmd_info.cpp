// `dustagg info`: what an aggregate or periodic cell file holds (size, radius, filling factor,
// coordination, components), as text or JSON.
#include <fmt/core.h>

#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/prepare_common.hpp"

namespace dustagg::cli {

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "summarise an aggregate or periodic cell file");
  struct Args { std::string file; bool json = false; };
  auto a = std::make_shared<Args>();
  cmd->add_option("file", a->file, "aggregate file (.agg)")->required();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] {
    const AggregateFile f = read_input(a->file);
    const MaterialConstants c = derive_constants(f.material);
    const AggregateStats s = compute_stats(f.agg, c.r1);
    nlohmann::json j = stats_json(s, c);
    j["kind"] = f.kind;
    j["material"] = f.material.name;
    j["properties"] = f.properties;
    j["history"] = nlohmann::json::array();
    for (const auto& p : f.provenance) j["history"].push_back(p.value("step", "?"));
    if (a->json) { fmt::print("{}\n", j.dump(2)); return; }
    fmt::print("{}: {} ({}), material {}\n", a->file, f.kind, j["history"].dump(), f.material.name);
    fmt::print("  monomers            {}\n  contacts            {}\n  components          {} (largest {})\n",
               s.monomers, s.contacts, s.components, s.largest_component);
    if (s.periodic) {
      fmt::print("  cell side           {:.4f} r1 ({:.4e} m)\n", s.cell_side / c.r1, s.cell_side * c.delta_c_m);
    } else {
      fmt::print("  radius              {:.4f} r1 ({:.4e} m; max |x - x_cm| + r1)\n", s.radius_outer / c.r1,
                 s.radius_outer * c.delta_c_m);
      fmt::print("  radius of gyration  {:.4f} r1 (R_c = sqrt(5/3) R_g = {:.4f} r1)\n", s.radius_gyration / c.r1,
                 s.radius_characteristic / c.r1);
    }
    fmt::print("  filling factor      {:.5f} ({})\n", s.filling_factor, j["filling_factor_definition"].get<std::string>());
    if (!s.periodic) fmt::print("                      {:.5f} (N (r1/R)^3 with the outer radius)\n", s.filling_factor_outer);
    fmt::print("  mean coordination   {:.4f}\n  coordination        ", s.mean_coordination);
    for (std::size_t z = 0; z < s.coordination_histogram.size(); ++z)
      if (s.coordination_histogram[z]) fmt::print("{}:{} ", z, s.coordination_histogram[z]);
    fmt::print("\n");
  });
}

}  // namespace dustagg::cli
