#include "dustagg/io/legacy_checkpoint.hpp"

#include <fmt/format.h>

#include <array>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "dustagg/io/input_error.hpp"

namespace dustagg {

namespace {

// The arrays are copied element for element into today's types, which must still have the old
// element layout (plain doubles and int32s, no padding).
static_assert(sizeof(Vec3) == 24 && sizeof(ContactState) == 80 && sizeof(ChannelEnergy) == 40 &&
              sizeof(ImageShift) == 12 && sizeof(std::array<int32_t, 2>) == 8);

class Cursor {
 public:
  Cursor(const std::string& path, const std::string& bytes) : path_(path), b_(bytes) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_, "old-format collision checkpoint (before named fields): " + what);
  }
  void need(std::size_t n, const char* what) const {
    if (n > b_.size() - at_) fail(fmt::format("truncated in {} (at byte {} of {})", what, at_, b_.size()));
  }
  template <class T>
  T get(const char* what) {
    static_assert(std::is_arithmetic_v<T>);
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  bool flag(const char* what) {
    const auto v = get<uint8_t>(what);
    if (v > 1) fail(fmt::format("{} is not a bool (byte {})", what, v));
    return v == 1;
  }
  std::string_view take(std::size_t n, const char* what) {
    need(n, what);
    const std::string_view s(b_.data() + at_, n);
    at_ += n;
    return s;
  }
  void skip(std::size_t n, const char* what) { (void)take(n, what); }
  // A u64 count and that many raw elements; the count is checked against the bytes left before
  // anything is allocated.
  template <class T, class Alloc>
  void array(std::vector<T, Alloc>& v, const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = get<uint64_t>(what);
    if (n > (b_.size() - at_) / sizeof(T))
      fail(fmt::format("{} claims {} elements; the file has {} bytes left", what, n, b_.size() - at_));
    v.resize(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), take(n * sizeof(T), what).data(), n * sizeof(T));
  }
  std::size_t left() const { return b_.size() - at_; }

 private:
  const std::string& path_;
  const std::string& b_;
  std::size_t at_ = 0;
};

// ContactParams as d9820ef wrote its memory image: 11 doubles in declaration order, then the two
// bools, padded to 96 bytes.
ContactParams read_params(Cursor& c) {
  ContactParams p;
  for (double* f : {&p.r1, &p.R, &p.I1, &p.k_s, &p.k_r, &p.k_t, &p.xi_s_crit, &p.xi_crit, &p.phi_crit, &p.delta_break,
                    &p.damping})
    *f = c.get<double>("contact parameters");
  p.slip_books_work = c.flag("slip_books_work");
  p.creation_books_potential = c.flag("creation_books_potential");
  c.skip(6, "contact parameters' padding");
  return p;
}

// Box: a bool padded to 8 bytes, L, Ldot.
Box read_box_image(Cursor& c) {
  Box b;
  b.periodic = c.flag("box periodic flag");
  c.skip(7, "box padding");
  b.L = c.get<double>("box side");
  b.Ldot = c.get<double>("box rate");
  return b;
}

ChannelEnergy read_channels(Cursor& c, const char* what) {
  ChannelEnergy e;
  for (double* f : {&e.normal, &e.slide, &e.roll, &e.twist, &e.damp}) *f = c.get<double>(what);
  return e;
}

}  // namespace

bool is_legacy_collision_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(kLegacyCollisionMagic.size(), '\0');
  return in && in.read(head.data(), static_cast<std::streamsize>(head.size())) && head == kLegacyCollisionMagic;
}

Checkpoint read_legacy_collision_checkpoint(const std::string& path,
                                            const std::function<void(const RecordReader&)>& read_extra) {
  const std::string bytes = read_whole_file(path);
  Cursor c(path, bytes);
  if (c.take(std::min(kLegacyCollisionMagic.size(), c.left()), "magic") != kLegacyCollisionMagic) c.fail("bad magic");
  const auto len = c.get<uint64_t>("header length");
  if (len > c.left()) c.fail(fmt::format("header claims {} bytes; the file has {} left", len, c.left()));
  const std::string_view text = c.take(static_cast<std::size_t>(len), "header");
  nlohmann::json run = nlohmann::json::parse(text.begin(), text.end(), nullptr, false);
  if (run.is_discarded() || !run.is_object() || !run.contains("identity")) c.fail("header is not a JSON object with an identity");
  const nlohmann::json identity = run["identity"];
  run.erase("identity");

  if (c.take(8, "engine state magic") != "DUSTSTAT") c.fail("the engine state has a bad magic");
  const auto version = c.get<uint32_t>("engine state version");
  if (version < 1 || version > 2) c.fail(fmt::format("engine state version {} (this reader knows 1 and 2)", version));
  const ContactParams params = read_params(c);
  const double dt = c.get<double>("dt");
  const Box box = read_box_image(c);
  const double time = c.get<double>("time");
  const auto step = c.get<int64_t>("step");
  const ChannelEnergy broken = read_channels(c, "broken books");
  const double created = c.get<double>("created energy");
  System sys(params, dt, box);
  Particles& p = sys.particles();
  c.array(p.x, "x"); c.array(p.v, "v"); c.array(p.omega, "omega"); c.array(p.force, "force"); c.array(p.torque, "torque");
  c.array(p.id, "id"); c.array(p.body, "body");
  ContactTable& ct = sys.contacts();
  c.array(ct.pair, "contact pairs"); c.array(ct.state, "contact states"); c.array(ct.shift, "contact shifts");
  c.array(ct.dissipated, "contact books");
  if (version == 1) {  // the contacts' latest loads, which nothing reads
    std::vector<std::array<double, 9>> loads;
    c.array(loads, "contact loads");
  }
  c.array(sys.particle_books(), "monomer books");
  std::vector<Vec3> x0;
  std::vector<ChannelEnergy> at_contact, at_mc, at_K;
  c.array(x0, "x0"); c.array(at_contact, "at_contact"); c.array(at_mc, "at_mc"); c.array(at_K, "at_K");
  if (c.left() != 0) c.fail(fmt::format("{} trailing bytes", c.left()));

  // One length per table before today's record is built from them (it takes each array's rows
  // from the first).
  const std::size_t n = p.x.size(), nc = ct.pair.size();
  for (const std::size_t k : {p.v.size(), p.omega.size(), p.force.size(), p.torque.size(), p.id.size(), p.body.size(),
                              sys.particle_books().size()})
    if (k != n) c.fail(fmt::format("monomer arrays of {} and {} elements", n, k));
  for (const std::size_t k : {ct.state.size(), ct.shift.size(), ct.dissipated.size()})
    if (k != nc) c.fail(fmt::format("contact arrays of {} and {} elements", nc, k));
  sys.restore_clock(time, step);
  sys.restore_books(broken, created);
  return checkpoint_in_memory(path, "collide", identity, run, sys,
                              {{"x0", "<f8", x0.size(), 3, x0.data()},
                               {"at_contact", "<f8", at_contact.size(), 5, at_contact.data()},
                               {"at_mc", "<f8", at_mc.size(), 5, at_mc.data()},
                               {"at_K", "<f8", at_K.size(), 5, at_K.data()}},
                              read_extra);
}

}  // namespace dustagg
