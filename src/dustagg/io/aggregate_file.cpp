#include "dustagg/io/aggregate_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"

namespace dustagg {

namespace {

static_assert(sizeof(ContactState) == 10 * sizeof(double));
static_assert(sizeof(ChannelEnergy) == 5 * sizeof(double));
static_assert(sizeof(Vec3) == 3 * sizeof(double));

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

template <class T, class Alloc>
bool all_finite(const std::vector<T, Alloc>& v) {
  const auto* d = reinterpret_cast<const double*>(v.data());
  const std::size_t m = v.size() * sizeof(T) / sizeof(double);
  for (std::size_t k = 0; k < m; ++k)
    if (!std::isfinite(d[k])) return false;
  return true;
}

Material read_material(const RecordReader& r, const nlohmann::json& m) {
  Material mat;
  const auto& name = r.field(m, "name", "material");
  if (!name.is_string()) r.fail("material name is not a string");
  mat.name = name.get<std::string>();
  auto positive = [&](const char* key) {
    const double v = r.number(m, key, "material");
    if (!(v > 0) || !std::isfinite(v)) r.fail(fmt::format("material {} = {} must be positive", key, v));
    return v;
  };
  mat.r1_m = positive("r1_m");
  mat.rho_kg_m3 = positive("rho_kg_m3");
  mat.gamma_J_m2 = positive("gamma_J_m2");
  mat.young_Pa = positive("young_Pa");
  mat.xi_crit_m = positive("xi_crit_m");
  mat.poisson = r.number(m, "poisson", "material");
  if (!(mat.poisson > -1 && mat.poisson < 0.5)) r.fail(fmt::format("material poisson = {} outside (-1, 0.5)", mat.poisson));
  const auto& tw = r.field(m, "twist_stiffness", "material");
  const std::string t = tw.is_string() ? tw.get<std::string>() : tw.dump();
  if (t == "two_body") mat.twist = TwistStiffness::TwoBody;
  else if (t == "material_shear") mat.twist = TwistStiffness::MaterialShear;
  else if (t == "seizinger") mat.twist = TwistStiffness::Seizinger;
  else r.fail("material twist_stiffness '" + t + "' is unknown (two_body, material_shear, seizinger)");
  const MaterialConstants c = derive_constants(mat);
  for (double v : {c.t_c_s, c.delta_c_m, c.F_c_N, c.r1, c.k_s, c.k_r, c.k_t, c.xi_s_crit, c.xi_crit, c.phi_crit, c.I1})
    if (!(v > 0) || !std::isfinite(v)) r.fail("material gives non-finite or non-positive derived constants");
  return mat;
}

}  // namespace

void add_provenance(AggregateFile& f, const std::string& step, const nlohmann::json& parameters) {
  f.provenance.push_back({{"step", step}, {"parameters", parameters}, {"command", command_line()},
                          {"code", code_json()}, {"utc", utc_now()}});
}

std::vector<ArrayOut> particle_contact_arrays(const Particles& p, const ContactTable& c) {
  const std::size_t n = p.size(), nc = c.size();
  return {{"x", "<f8", n, 3, p.x.data()},
          {"v", "<f8", n, 3, p.v.data()},
          {"omega", "<f8", n, 3, p.omega.data()},
          {"force", "<f8", n, 3, p.force.data()},
          {"torque", "<f8", n, 3, p.torque.data()},
          {"id", "<i4", n, 1, p.id.data()},
          {"body", "|u1", n, 1, p.body.data()},
          {"contact_pair", "<i4", nc, 2, c.pair.data()},
          // ContactState is {n1, n2, nc_prev, phi}: 10 doubles per contact.
          {"contact_state", "<f8", nc, 10, c.state.data()},
          {"contact_shift", "<i4", nc, 3, c.shift.data()},
          {"contact_dissipated", "<f8", nc, 5, c.dissipated.data()}};
}

void read_particle_contact_arrays(const RecordReader& r, std::size_t n, std::size_t nc, const Box& box, Particles& p,
                                  ContactTable& c) {
  r.read("x", "<f8", n, 3, p.x);
  r.read("v", "<f8", n, 3, p.v);
  r.read("omega", "<f8", n, 3, p.omega);
  r.read("force", "<f8", n, 3, p.force);
  r.read("torque", "<f8", n, 3, p.torque);
  r.read("id", "<i4", n, 1, p.id);
  r.read("body", "|u1", n, 1, p.body);
  r.read("contact_pair", "<i4", nc, 2, c.pair);
  r.read("contact_state", "<f8", nc, 10, c.state);
  r.read("contact_shift", "<i4", nc, 3, c.shift);
  r.read("contact_dissipated", "<f8", nc, 5, c.dissipated);
  for (const char* name : {"x", "v", "omega", "force", "torque"}) {
    const auto& v = name[0] == 'x' ? p.x : name[0] == 'v' ? p.v : name[0] == 'o' ? p.omega : name[0] == 'f' ? p.force : p.torque;
    if (!all_finite(v)) r.fail(std::string("array '") + name + "' holds a non-finite value");
  }
  if (box.periodic)
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 3; ++k)
        if (p.x[i][k] < -box.L || p.x[i][k] > 2 * box.L)
          r.fail(fmt::format("monomer {} lies far outside the periodic cell [0, {})", i, box.L));
  if (!all_finite(c.state)) r.fail("array 'contact_state' holds a non-finite value");
  if (!all_finite(c.dissipated)) r.fail("array 'contact_dissipated' holds a non-finite value");
  std::vector<std::pair<int32_t, int32_t>> keys;
  keys.reserve(nc);
  for (std::size_t k = 0; k < nc; ++k) {
    const auto& pr = c.pair[k];
    if (pr[0] < 0 || pr[1] < 0 || static_cast<std::size_t>(pr[0]) >= n || static_cast<std::size_t>(pr[1]) >= n)
      r.fail(fmt::format("contact {} refers to a monomer that does not exist ({}, {})", k, pr[0], pr[1]));
    if (pr[0] == pr[1]) r.fail(fmt::format("contact {} joins monomer {} to itself", k, pr[0]));
    if (!box.periodic && (c.shift[k][0] != 0 || c.shift[k][1] != 0 || c.shift[k][2] != 0))
      r.fail(fmt::format("contact {} has a periodic image shift in an open box", k));
    keys.push_back(pair_order_key(pr));
  }
  std::sort(keys.begin(), keys.end());
  const auto dup = std::adjacent_find(keys.begin(), keys.end());
  if (dup != keys.end()) r.fail(fmt::format("monomers {} and {} are in contact twice", dup->first, dup->second));
}

std::size_t read_count(const RecordReader& r, const nlohmann::json& obj, const std::string& key) {
  return static_cast<std::size_t>(r.integer(obj, key, 0, std::numeric_limits<int32_t>::max()));
}

Box read_box(const RecordReader& r, const nlohmann::json& j) {
  Box b;
  const auto& per = r.field(j, "periodic", "box");
  if (!per.is_boolean()) r.fail("box periodic is not true or false");
  b.periodic = per.get<bool>();
  b.L = r.number(j, "L", "box");
  b.Ldot = r.number(j, "Ldot", "box");
  if (b.periodic && !(b.L > 0)) r.fail("periodic cell with a non-positive side");
  if (!(b.L >= 0)) r.fail("box side is negative");
  return b;
}

nlohmann::json box_json(const Box& b) { return {{"periodic", b.periodic}, {"L", b.L}, {"Ldot", b.Ldot}}; }

void write_aggregate_file(const std::string& path, const AggregateFile& f) {
  const MaterialConstants c = derive_constants(f.material);
  nlohmann::json h = {{"kind", f.kind},
                      {"monomers", f.agg.size()},
                      {"contacts", f.agg.contacts.size()},
                      {"box", box_json(f.agg.box)},
                      {"units", {{"length_m", c.delta_c_m}, {"time_s", c.t_c_s}, {"mass_kg", c.m1_kg},
                                 {"energy_J", c.E_unit_J}, {"note", "code units: F_c = delta_c = m1 = t_c = 1"}}},
                      {"material", material_json(f.material)},
                      {"properties", f.properties},
                      {"provenance", f.provenance},
                      {"code", code_json()}};
  write_record(path, kAggregateRecord, std::move(h), particle_contact_arrays(f.agg.particles, f.agg.contacts));
}

AggregateFile read_aggregate_file(const std::string& path) {
  const RecordReader r(path, kAggregateRecord);
  const auto& h = r.header();
  AggregateFile f;
  const auto& kind = r.field(h, "kind");
  f.kind = kind.is_string() ? kind.get<std::string>() : kind.dump();
  if (f.kind != "aggregate" && f.kind != "periodic_cell") r.fail("kind '" + f.kind + "' is unknown (aggregate, periodic_cell)");
  f.material = read_material(r, r.field(h, "material"));
  f.agg.box = read_box(r, r.field(h, "box"));
  if (f.agg.box.periodic != (f.kind == "periodic_cell"))
    r.fail("kind '" + f.kind + "' does not match the box (periodic " + (f.agg.box.periodic ? "true" : "false") + ")");
  f.provenance = h.value("provenance", nlohmann::json::array());
  f.properties = h.value("properties", nlohmann::json::object());
  if (!f.provenance.is_array() || !f.properties.is_object()) r.fail("provenance is not a list or properties not an object");
  const std::size_t n = read_count(r, h, "monomers"), nc = read_count(r, h, "contacts");
  read_particle_contact_arrays(r, n, nc, f.agg.box, f.agg.particles, f.agg.contacts);
  return f;
}

}  // namespace dustagg
