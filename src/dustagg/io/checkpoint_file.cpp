#include "dustagg/io/checkpoint_file.hpp"

#include <fmt/format.h>
#include <xxhash.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/legacy_checkpoint.hpp"
#include "dustagg/io/manifest.hpp"

namespace fs = std::filesystem;

namespace dustagg {

namespace {

// JSON has no infinities (a frictionless or unbreakable law uses them): those travel as strings.
nlohmann::json real(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
}
double real_from(const RecordReader& r, const nlohmann::json& obj, const std::string& key, const std::string& where) {
  const auto& v = r.field(obj, key, where);
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s == "inf") return INFINITY;
    if (s == "-inf") return -INFINITY;
    if (s == "nan") return NAN;
  }
  return r.number(obj, key, where);
}
bool flag_from(const RecordReader& r, const nlohmann::json& obj, const std::string& key, const std::string& where) {
  const auto& v = r.field(obj, key, where);
  if (!v.is_boolean()) r.fail("header field '" + key + "' of " + where + " is not true or false");
  return v.get<bool>();
}

// Every field of ContactParams by name: the one list that writes and reads them.
template <class P, class F>
void params_fields(P& p, F&& f) {
  f("r1", p.r1); f("R", p.R); f("I1", p.I1); f("k_s", p.k_s); f("k_r", p.k_r); f("k_t", p.k_t);
  f("xi_s_crit", p.xi_s_crit); f("xi_crit", p.xi_crit); f("phi_crit", p.phi_crit);
  f("delta_break", p.delta_break); f("damping", p.damping);
}
template <class C, class F>
void channel_fields(C& c, F&& f) {
  f("normal", c.normal); f("slide", c.slide); f("roll", c.roll); f("twist", c.twist); f("damp", c.damp);
}

nlohmann::json engine_json(const Stepper& sys) {
  nlohmann::json params, broken;
  params_fields(sys.params(), [&](const char* k, double v) { params[k] = real(v); });
  params["slip_books_work"] = sys.params().slip_books_work;
  params["creation_books_potential"] = sys.params().creation_books_potential;
  channel_fields(sys.broken_books(), [&](const char* k, double v) { broken[k] = real(v); });
  return {{"params", params}, {"dt", sys.dt()}, {"box", box_json(sys.box())}, {"time", sys.time()},
          {"step", sys.step_count()}, {"broken_books", broken}, {"created", real(sys.created_energy())},
          {"monomers", sys.particles().size()}, {"contacts", sys.contacts().size()}};
}

System engine_from(const RecordReader& r) {
  const auto& e = r.field(r.header(), "engine");
  const auto& pj = r.field(e, "params", "engine");
  ContactParams params;
  params_fields(params, [&](const char* k, double& v) { v = real_from(r, pj, k, "engine params"); });
  params.slip_books_work = flag_from(r, pj, "slip_books_work", "engine params");
  params.creation_books_potential = flag_from(r, pj, "creation_books_potential", "engine params");
  const double dt = r.number(e, "dt", "engine");
  if (!(dt > 0)) r.fail("engine dt must be positive");
  const Box box = read_box(r, r.field(e, "box", "engine"));
  System sys(params, dt, box);
  ChannelEnergy broken;
  channel_fields(broken, [&](const char* k, double& v) { v = real_from(r, r.field(e, "broken_books", "engine"), k, "broken_books"); });
  sys.restore_clock(r.number(e, "time", "engine"), r.integer(e, "step", 0, INT64_MAX, "engine"));
  sys.restore_books(broken, real_from(r, e, "created", "engine"));
  const std::size_t n = read_count(r, e, "monomers"), nc = read_count(r, e, "contacts");
  read_particle_contact_arrays(r, n, nc, box, sys.particles(), sys.contacts());
  r.read("particle_books", "<f8", n, 5, sys.particle_books());
  sys.resume();
  return sys;
}

Checkpoint read_one(const RecordReader& r, const std::string& driver, const std::function<void(const RecordReader&)>& extra,
                    nlohmann::json& identity_out) {
  const auto& d = r.field(r.header(), "driver");
  if (!d.is_string() || d.get<std::string>() != driver) r.fail("is a checkpoint of `" + d.dump() + "`, not of `" + driver + "`");
  Checkpoint ck;
  ck.driver = driver;
  ck.identity = r.field(r.header(), "identity");
  identity_out = ck.identity;
  ck.run = r.field(r.header(), "run");
  if (!ck.run.is_object()) r.fail("run fields are not an object");
  ck.sys = engine_from(r);
  if (extra) extra(r);
  return ck;
}

nlohmann::json checkpoint_header(const std::string& driver, const nlohmann::json& identity, const nlohmann::json& run,
                                 const Stepper& sys) {
  return {{"driver", driver}, {"identity", identity}, {"run", run}, {"engine", engine_json(sys)}, {"code", code_json()}};
}
std::vector<ArrayOut> checkpoint_arrays(const Stepper& sys, const std::vector<ArrayOut>& extra) {
  auto arrays = particle_contact_arrays(sys.particles(), sys.contacts());
  arrays.push_back({"particle_books", "<f8", sys.particle_books().size(), 5, sys.particle_books().data()});
  arrays.insert(arrays.end(), extra.begin(), extra.end());
  return arrays;
}

}  // namespace

void write_checkpoint(const std::string& path, const std::string& driver, const nlohmann::json& identity,
                      const nlohmann::json& run, const Stepper& sys, const std::vector<ArrayOut>& extra) {
  std::error_code ec;
  if (fs::exists(path, ec)) fs::rename(path, path + ".prev", ec);
  write_record(path, kCheckpointRecord, checkpoint_header(driver, identity, run, sys), checkpoint_arrays(sys, extra));
}

Checkpoint checkpoint_in_memory(const std::string& path, const std::string& driver, const nlohmann::json& identity,
                                const nlohmann::json& run, const Stepper& sys, const std::vector<ArrayOut>& extra,
                                const std::function<void(const RecordReader&)>& read_extra) {
  nlohmann::json unused;
  return read_one(RecordReader(path, kCheckpointRecord,
                               encode_record(kCheckpointRecord, checkpoint_header(driver, identity, run, sys),
                                             checkpoint_arrays(sys, extra))),
                  driver, read_extra, unused);
}

namespace {
// An identity without the paths of its checksummed inputs (same_run).
nlohmann::json without_input_paths(nlohmann::json j) {
  if (!j.is_object()) return j;
  for (const char* sum : {"fnv64", "xxh64"})
    if (j.contains(sum)) j.erase("path");
  std::vector<std::string> paths;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (j.contains(it.key() + "_xxh64")) paths.push_back(it.key());
    else *it = without_input_paths(*it);
  }
  for (const auto& k : paths) j.erase(k);
  return j;
}
}  // namespace

bool same_run(const nlohmann::json& a, const nlohmann::json& b) { return without_input_paths(a) == without_input_paths(b); }

std::optional<Checkpoint> find_checkpoint(const std::string& path, const std::string& driver, const nlohmann::json& identity,
                                          const std::function<void(const RecordReader&)>& extra) {
  std::string damaged;
  for (const std::string& p : {path, path + ".prev"}) {
    std::error_code ec;
    if (!fs::exists(p, ec)) continue;
    // Not damage: the run is the user's to finish with the version that wrote it, so the file is
    // left as it is (a run that started over would overwrite it).
    if (is_legacy_collision_checkpoint(p))
      throw InputError(p, "is a collision checkpoint of dustagg before named fields (d9820ef or earlier), which this "
                          "version does not resume: finish the run with that version, or use --force to start over");
    nlohmann::json found_identity;
    try {
      Checkpoint ck = read_one(RecordReader(p, kCheckpointRecord), driver, extra, found_identity);
      if (!same_run(ck.identity, identity))
        throw InputError(p, "is a checkpoint of a different run (other inputs or options); use --force to start over");
      if (!damaged.empty()) fmt::print(stderr, "dustagg: warning: {}; continuing from the previous checkpoint {}\n", damaged, p);
      return ck;
    } catch (const InputError& e) {
      // Another run's checkpoint is the user's to remove; damage is ours to step over.
      if (!found_identity.is_null() && !same_run(found_identity, identity)) throw;
      if (damaged.empty()) damaged = std::string(e.what()) + " (checkpoint not used)";
      else damaged += std::string("; ") + e.what();
    }
  }
  if (!damaged.empty()) fmt::print(stderr, "dustagg: warning: {}; starting over\n", damaged);
  return std::nullopt;
}

void remove_checkpoint(const std::string& path) {
  std::remove(path.c_str());
  std::remove((path + ".prev").c_str());
}

std::string file_xxh64(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open (missing file?)");
  const std::unique_ptr<XXH64_state_t, decltype(&XXH64_freeState)> st(XXH64_createState(), &XXH64_freeState);
  XXH64_reset(st.get(), 0);
  std::vector<char> buf(1 << 20);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0)
    XXH64_update(st.get(), buf.data(), static_cast<std::size_t>(in.gcount()));
  return fmt::format("{:016x}", XXH64_digest(st.get()));
}

std::string resuming_message(const std::string& what, const std::string& path, const std::string& where) {
  return fmt::format("resuming {} from {} at {}", what, path, where);
}

}  // namespace dustagg
