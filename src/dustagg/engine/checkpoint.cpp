#include "dustagg/engine/checkpoint.hpp"

#include <cstring>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace dustagg {

namespace {
constexpr char kMagic[8] = {'D', 'U', 'S', 'T', 'S', 'T', 'A', 'T'};

template <class T>
void put(std::ostream& o, const T& v) { o.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
template <class T>
void put_vec(std::ostream& o, const std::vector<T>& v) {
  put<uint64_t>(o, v.size());
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
T get(std::istream& i, const char* what) {
  T v;
  if (!i.read(reinterpret_cast<char*>(&v), sizeof(T))) throw std::runtime_error(std::string("truncated state at ") + what);
  return v;
}
template <class T>
void get_vec(std::istream& i, std::vector<T>& v, const char* what, uint64_t max_count = (1ull << 34)) {
  const uint64_t n = get<uint64_t>(i, what);
  if (n > max_count) throw std::runtime_error(std::string("implausible length of ") + what);
  v.resize(n);
  if (!i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
    throw std::runtime_error(std::string("truncated state in ") + what);
}
}  // namespace

void write_state(std::ostream& out, const System& sys) {
  out.write(kMagic, sizeof kMagic);
  put(out, kStateFormatVersion);
  put(out, sys.params());
  put(out, sys.dt());
  put(out, sys.box());
  put(out, sys.time());
  put(out, sys.step_count());
  put(out, sys.broken_books());
  put(out, sys.created_energy());
  const Particles& p = sys.particles();
  put_vec(out, p.x); put_vec(out, p.v); put_vec(out, p.omega); put_vec(out, p.force); put_vec(out, p.torque);
  put_vec(out, p.id); put_vec(out, p.body);
  const ContactTable& c = sys.contacts();
  put_vec(out, c.pair); put_vec(out, c.state); put_vec(out, c.shift); put_vec(out, c.dissipated);
  put_vec(out, sys.particle_books());
}

System read_state(std::istream& in) {
  char magic[8];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw std::runtime_error("not a dustagg state (bad magic)");
  const auto version = get<uint32_t>(in, "version");
  if (version > kStateFormatVersion)
    throw std::runtime_error("state format version " + std::to_string(version) + " is newer than this program (" +
                             std::to_string(kStateFormatVersion) + ")");
  const auto params = get<ContactParams>(in, "params");
  const auto dt = get<double>(in, "dt");
  const auto box = get<Box>(in, "box");
  System sys(params, dt, box);
  const auto t = get<double>(in, "time");
  const auto step = get<int64_t>(in, "step");
  const auto broken = get<ChannelEnergy>(in, "books");
  const auto created = get<double>(in, "created");
  sys.restore_clock(t, step);
  sys.restore_books(broken, created);
  Particles& p = sys.particles();
  get_vec(in, p.x, "x"); get_vec(in, p.v, "v"); get_vec(in, p.omega, "omega");
  get_vec(in, p.force, "force"); get_vec(in, p.torque, "torque");
  get_vec(in, p.id, "id"); get_vec(in, p.body, "body");
  const std::size_t n = p.x.size();
  if (p.v.size() != n || p.omega.size() != n || p.force.size() != n || p.torque.size() != n || p.id.size() != n ||
      p.body.size() != n)
    throw std::runtime_error("inconsistent particle arrays in state");
  ContactTable& c = sys.contacts();
  get_vec(in, c.pair, "contacts"); get_vec(in, c.state, "contact state"); get_vec(in, c.shift, "contact shift");
  get_vec(in, c.dissipated, "contact books");
  if (version < 2) {  // version 1 stored the contacts' latest loads, which nothing reads
    std::vector<ContactLoad> unused;
    get_vec(in, unused, "contact loads");
  }
  get_vec(in, sys.particle_books(), "monomer books");
  const std::size_t nc = c.pair.size();
  if (c.state.size() != nc || c.shift.size() != nc || c.dissipated.size() != nc)
    throw std::runtime_error("inconsistent contact arrays in state");
  for (const auto& pr : c.pair)
    if (pr[0] < 0 || pr[1] < 0 || static_cast<std::size_t>(pr[0]) >= n || static_cast<std::size_t>(pr[1]) >= n)
      throw std::runtime_error("contact refers to a monomer that does not exist");
  sys.resume();
  return sys;
}

}  // namespace dustagg
