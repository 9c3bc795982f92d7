#include "dustagg/io/material_file.hpp"

#include <cmath>
#include <map>
#include <optional>

#include "dustagg/io/input_error.hpp"

namespace dustagg {

namespace {
struct Quantity {
  const char* base;
  std::map<std::string, double> units;  // unit suffix -> factor to SI
  double Material::*field;
};

const std::vector<Quantity>& quantities() {
  static const std::vector<Quantity> q = {
      {"r1", {{"m", 1.0}, {"cm", 1e-2}, {"um", 1e-6}, {"nm", 1e-9}}, &Material::r1_m},
      {"rho", {{"kg_m3", 1.0}, {"g_cm3", 1e3}}, &Material::rho_kg_m3},
      {"gamma", {{"J_m2", 1.0}, {"mJ_m2", 1e-3}, {"erg_cm2", 1e-3}}, &Material::gamma_J_m2},
      {"young", {{"Pa", 1.0}, {"GPa", 1e9}, {"dyn_cm2", 0.1}}, &Material::young_Pa},
      {"xi_crit", {{"m", 1.0}, {"cm", 1e-2}, {"nm", 1e-9}, {"A", 1e-10}}, &Material::xi_crit_m},
  };
  return q;
}

std::string known_units(const Quantity& q) {
  std::string s;
  for (const auto& [u, f] : q.units) s += (s.empty() ? "" : ", ") + std::string(q.base) + "_" + u;
  return s;
}
}  // namespace

Material material_preset(const std::string& name) {
  if (name == "ice") return Material::ice();
  throw InputError("--preset", "unknown material preset '" + name + "' (known: ice)");
}

Material parse_material(const toml::table& t, const std::string& where) {
  Material m;
  m.name = "custom";
  std::map<std::string, bool> seen;
  bool poisson_seen = false;
  for (const auto& [k, node] : t) {
    const std::string key(k.str());
    const std::string at = where + ": field '" + key + "'";
    if (key == "name") {
      if (!node.is_string()) throw InputError(at, "must be a string");
      m.name = *node.value<std::string>();
      continue;
    }
    if (key == "twist_stiffness") {
      const auto v = node.value<std::string>();
      if (!v) throw InputError(at, "must be a string");
      if (*v == "two_body") m.twist = TwistStiffness::TwoBody;
      else if (*v == "material_shear") m.twist = TwistStiffness::MaterialShear;
      else if (*v == "seizinger") m.twist = TwistStiffness::Seizinger;
      else throw InputError(at, "unknown value '" + *v + "' (two_body, material_shear, seizinger)");
      continue;
    }
    auto number = [&, &node = node]() {  // a named capture: clang 14 cannot capture a structured binding
      if (!node.is_number()) throw InputError(at, "must be a number");
      const double v = *node.value<double>();
      if (!std::isfinite(v)) throw InputError(at, "must be finite");
      return v;
    };
    if (key == "poisson") {
      const double v = number();
      if (!(v > -1 && v < 0.5)) throw InputError(at, "Poisson's ratio must lie in (-1, 0.5)");
      m.poisson = v;
      poisson_seen = true;
      continue;
    }
    const Quantity* match = nullptr;
    std::string unit;
    for (const Quantity& q : quantities()) {
      const std::string b = std::string(q.base) + "_";
      if (key.rfind(b, 0) == 0 && (!match || b.size() > std::string(match->base).size() + 1)) {
        // `xi_crit_A` also starts with neither `r1_` nor `rho_`; longest base wins.
        match = &q;
        unit = key.substr(b.size());
      }
    }
    if (!match) throw InputError(at, "unknown key (known: name, r1_*, rho_*, gamma_*, poisson, young_*, xi_crit_*, twist_stiffness)");
    auto it = match->units.find(unit);
    if (it == match->units.end()) throw InputError(at, "unknown unit '" + unit + "' (use one of " + known_units(*match) + ")");
    if (seen[match->base]) throw InputError(at, std::string("'") + match->base + "' given twice");
    seen[match->base] = true;
    const double v = number();
    if (!(v > 0)) throw InputError(at, "must be positive");
    m.*(match->field) = v * it->second;
  }
  for (const Quantity& q : quantities())
    if (!seen[q.base]) throw InputError(where, std::string("missing field '") + q.base + "_<unit>' (" + known_units(q) + ")");
  if (!poisson_seen) throw InputError(where, "missing field 'poisson'");
  return m;
}

Material read_material_file(const std::string& path) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError(path + ":" + std::to_string(src.begin.line), std::string("not valid TOML: ") + std::string(e.description()));
  }
  if (const auto* sub = t["material"].as_table()) {
    for (const auto& [k, node] : t) {
      (void)node;
      if (k.str() != "material") throw InputError(path + ": field '" + std::string(k.str()) + "'", "unknown key (a material file holds one [material] table)");
    }
    return parse_material(*sub, path + ": [material]");
  }
  return parse_material(t, path);
}

}  // namespace dustagg
