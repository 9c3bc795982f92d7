#pragma once
// Materials from TOML with the unit in each key (SI or cgs), e.g. `r1_um = 0.1`, `rho_g_cm3 = 1`.
// See docs/materials.md. Every problem is an InputError naming the file and the key.
#include <string>

#include <toml++/toml.h>

#include "dustagg/physics/material.hpp"

namespace dustagg {

Material read_material_file(const std::string& path);
// Parses a [material] table (or the root of a material file); `where` prefixes errors.
Material parse_material(const toml::table& t, const std::string& where);
Material material_preset(const std::string& name);

}  // namespace dustagg
