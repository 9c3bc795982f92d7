#pragma once
// The provenance block every output carries: code version, material and its derived constants,
// the command line, references of the models used.
#include <string>

#include <nlohmann/json.hpp>

#include "dustagg/physics/material.hpp"

namespace dustagg {

nlohmann::json material_json(const Material& m);
nlohmann::json constants_json(const MaterialConstants& c);  // SI, keys with units
nlohmann::json code_json();
nlohmann::json references_json();
std::string command_line();  // as recorded by the CLI at start-up
void set_command_line(int argc, char** argv);

}  // namespace dustagg
