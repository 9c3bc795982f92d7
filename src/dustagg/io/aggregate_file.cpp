#include "dustagg/io/aggregate_file.hpp"

#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>

#include "dustagg/io/atomic_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"

namespace dustagg {

namespace {

struct ArraySpec {
  std::string name, dtype;
  std::size_t rows, cols, elem;
  const void* data;
  void* out;
};

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// The array table, in file order. Vec3 and ChannelEnergy are plain structs of doubles.
std::vector<ArraySpec> arrays_of(const Aggregate& a, Aggregate* out) {
  const std::size_t n = a.particles.size(), nc = a.contacts.size();
  auto V = [&](const char* name, const std::vector<Vec3>& src, std::vector<Vec3>* dst) {
    return ArraySpec{name, "<f8", n, 3, 8, src.data(), dst ? dst->data() : nullptr};
  };
  std::vector<ArraySpec> s;
  s.push_back(V("x", a.particles.x, out ? &out->particles.x : nullptr));
  s.push_back(V("v", a.particles.v, out ? &out->particles.v : nullptr));
  s.push_back(V("omega", a.particles.omega, out ? &out->particles.omega : nullptr));
  s.push_back(V("force", a.particles.force, out ? &out->particles.force : nullptr));
  s.push_back(V("torque", a.particles.torque, out ? &out->particles.torque : nullptr));
  s.push_back({"id", "<i4", n, 1, 4, a.particles.id.data(), out ? out->particles.id.data() : nullptr});
  s.push_back({"body", "|u1", n, 1, 1, a.particles.body.data(), out ? out->particles.body.data() : nullptr});
  s.push_back({"contact_pair", "<i4", nc, 2, 4, a.contacts.pair.data(), out ? out->contacts.pair.data() : nullptr});
  // ContactState is {n1, n2, nc_prev, phi}: 10 doubles per contact.
  s.push_back({"contact_state", "<f8", nc, 10, 8, a.contacts.state.data(), out ? out->contacts.state.data() : nullptr});
  s.push_back({"contact_shift", "<i4", nc, 3, 4, a.contacts.shift.data(), out ? out->contacts.shift.data() : nullptr});
  s.push_back({"contact_dissipated", "<f8", nc, 5, 8, a.contacts.dissipated.data(),
               out ? out->contacts.dissipated.data() : nullptr});
  return s;
}
static_assert(sizeof(ContactState) == 10 * sizeof(double));
static_assert(sizeof(ChannelEnergy) == 5 * sizeof(double));
static_assert(sizeof(Vec3) == 3 * sizeof(double));

}  // namespace

void add_provenance(AggregateFile& f, const std::string& step, const nlohmann::json& parameters) {
  f.provenance.push_back({{"step", step}, {"parameters", parameters}, {"command", command_line()},
                          {"code", code_json()}, {"utc", utc_now()}});
}

void write_aggregate_file(const std::string& path, const AggregateFile& f) {
  const MaterialConstants c = derive_constants(f.material);
  const auto arrays = arrays_of(f.agg, nullptr);
  nlohmann::json table = nlohmann::json::array();
  std::size_t offset = 0;
  for (const auto& a : arrays) {
    table.push_back({{"name", a.name}, {"dtype", a.dtype}, {"shape", {a.rows, a.cols}}, {"offset", offset}});
    offset += a.rows * a.cols * a.elem;
  }
  nlohmann::json h = {{"format", "dustagg-aggregate"},
                      {"format_version", kAggregateFormatVersion},
                      {"kind", f.kind},
                      {"monomers", f.agg.size()},
                      {"contacts", f.agg.contacts.size()},
                      {"box", {{"periodic", f.agg.box.periodic}, {"L", f.agg.box.L}, {"Ldot", f.agg.box.Ldot}}},
                      {"units", {{"length_m", c.delta_c_m}, {"time_s", c.t_c_s}, {"mass_kg", c.m1_kg},
                                 {"energy_J", c.E_unit_J}, {"note", "code units: F_c = delta_c = m1 = t_c = 1"}}},
                      {"material", material_json(f.material)},
                      {"properties", f.properties},
                      {"provenance", f.provenance},
                      {"code", code_json()},
                      {"arrays", table},
                      {"data_bytes", offset}};
  const std::string header = h.dump();
  write_atomically(path, [&](std::ostream& o) {
    o << kAggregateMagic;
    const uint64_t len = header.size();
    o.write(reinterpret_cast<const char*>(&len), 8);
    o << header;
    for (const auto& a : arrays)
      o.write(static_cast<const char*>(a.data), static_cast<std::streamsize>(a.rows * a.cols * a.elem));
  }, true);
}

AggregateFile read_aggregate_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open (missing file?)");
  const std::size_t mlen = std::strlen(kAggregateMagic);
  std::string magic(mlen, '\0');
  if (!in.read(magic.data(), static_cast<std::streamsize>(mlen)) || magic != kAggregateMagic)
    throw InputError(path, "not a dustagg aggregate file (bad magic)");
  uint64_t len = 0;
  if (!in.read(reinterpret_cast<char*>(&len), 8) || len > (1u << 30)) throw InputError(path, "truncated header");
  std::string header(len, '\0');
  if (!in.read(header.data(), static_cast<std::streamsize>(len))) throw InputError(path, "truncated header");
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(header);
  } catch (const std::exception&) {
    throw InputError(path, "corrupt header (not JSON)");
  }
  AggregateFile f;
  try {
    const int version = h.at("format_version").get<int>();
    if (version > kAggregateFormatVersion)
      throw InputError(path, "format version " + std::to_string(version) + " is newer than this program supports (" +
                                 std::to_string(kAggregateFormatVersion) + "); upgrade dustagg");
    f.kind = h.at("kind").get<std::string>();
    const auto& m = h.at("material");
    f.material.name = m.at("name").get<std::string>();
    f.material.r1_m = m.at("r1_m").get<double>();
    f.material.rho_kg_m3 = m.at("rho_kg_m3").get<double>();
    f.material.gamma_J_m2 = m.at("gamma_J_m2").get<double>();
    f.material.poisson = m.at("poisson").get<double>();
    f.material.young_Pa = m.at("young_Pa").get<double>();
    f.material.xi_crit_m = m.at("xi_crit_m").get<double>();
    const std::string tw = m.at("twist_stiffness").get<std::string>();
    f.material.twist = tw == "material_shear" ? TwistStiffness::MaterialShear
                       : tw == "seizinger"    ? TwistStiffness::Seizinger
                                              : TwistStiffness::TwoBody;
    f.agg.box.periodic = h.at("box").at("periodic").get<bool>();
    f.agg.box.L = h.at("box").at("L").get<double>();
    f.agg.box.Ldot = h.at("box").at("Ldot").get<double>();
    f.provenance = h.value("provenance", nlohmann::json::array());
    f.properties = h.value("properties", nlohmann::json::object());
    const std::size_t n = h.at("monomers").get<std::size_t>(), nc = h.at("contacts").get<std::size_t>();
    f.agg.particles.resize(n);
    f.agg.contacts.pair.resize(nc); f.agg.contacts.state.resize(nc); f.agg.contacts.shift.resize(nc);
    f.agg.contacts.dissipated.resize(nc);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(path, std::string("header lacks a required field: ") + e.what());
  }
  for (const auto& a : arrays_of(f.agg, &f.agg)) {
    const std::size_t bytes = a.rows * a.cols * a.elem;
    if (!in.read(static_cast<char*>(a.out), static_cast<std::streamsize>(bytes)))
      throw InputError(path, "truncated in array '" + a.name + "'");
  }
  const std::size_t n = f.agg.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = f.agg.particles.x[i];
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      throw InputError(path, "monomer " + std::to_string(i) + " has a non-finite position");
    if (!std::isfinite(norm2(f.agg.particles.v[i])) || !std::isfinite(norm2(f.agg.particles.omega[i])))
      throw InputError(path, "monomer " + std::to_string(i) + " has a non-finite velocity or spin");
  }
  for (const auto& p : f.agg.contacts.pair)
    if (p[0] < 0 || p[1] < 0 || static_cast<std::size_t>(p[0]) >= n || static_cast<std::size_t>(p[1]) >= n || p[0] == p[1])
      throw InputError(path, "a contact refers to a monomer that does not exist");
  if (f.agg.box.periodic && !(f.agg.box.L > 0)) throw InputError(path, "periodic cell with a non-positive side");
  return f;
}

}  // namespace dustagg
