#include <fmt/core.h>

#include <memory>

#include "dustagg/cli/commands.hpp"
#include "dustagg/cli/common.hpp"
#include "dustagg/io/manifest.hpp"

namespace dustagg::cli {

void add_material_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("material", "print a material and its derived constants (SI)");
  auto choice = std::make_shared<MaterialChoice>();
  auto json = std::make_shared<bool>(false);
  choice->add_to(*cmd);
  cmd->add_flag("--json", *json, "print one JSON object");
  cmd->callback([choice, json] {
    const Material m = choice->resolve();
    const MaterialConstants c = derive_constants(m);
    nlohmann::json out = constants_json(c);
    if (*json) {
      out["material"] = material_json(m);
      out["code"] = code_json();
      fmt::print("{}\n", out.dump(2));
      return;
    }
    fmt::print("material {}\n", m.name);
    for (const auto& [k, v] : out.items()) fmt::print("  {:<26} {:.6e}\n", k, v.get<double>());
  });
}

}  // namespace dustagg::cli
