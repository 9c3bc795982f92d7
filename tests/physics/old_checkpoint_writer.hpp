#pragma once
// The collision checkpoint writer of dustagg commit d9820ef (before named fields), reproduced
// from that commit's engine/checkpoint.cpp write_state and collide/collision_run.cpp
// write_checkpoint, for the tests that the old files are still read (io/legacy_checkpoint.hpp).
#include <cstdint>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/engine/stepper.hpp"

namespace dustagg::tsupport {

// d9820ef's engine/checkpoint.cpp write_state, as it was (version 2; version 1 also stored the
// contacts' loads before the monomers' books).
template <class T>
inline void put(std::ostream& o, const T& v) { o.write(reinterpret_cast<const char*>(&v), sizeof(T)); }
template <class T, class Alloc>
inline void put_vec(std::ostream& o, const std::vector<T, Alloc>& v) {
  put<uint64_t>(o, v.size());
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
inline void old_write_state(std::ostream& out, const Stepper& sys, uint32_t version) {
  const char magic[8] = {'D', 'U', 'S', 'T', 'S', 'T', 'A', 'T'};
  out.write(magic, sizeof magic);
  put(out, version);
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
  if (version == 1) put_vec(out, std::vector<ContactLoad>(c.size()));
  put_vec(out, sys.particle_books());
}

struct OldRun {
  nlohmann::json header;
  std::vector<Vec3> x0;
  std::vector<ChannelEnergy> at_contact, at_mc, at_K;
};

// d9820ef's collide/collision_run.cpp write_checkpoint: magic, header length and JSON, state, arrays.
inline std::string old_checkpoint(const Stepper& sys, const OldRun& r, uint32_t version = 2) {
  std::ostringstream o;
  o << "DUSTAGG-COLLISION-CHECKPOINT-1\n";
  const std::string h = r.header.dump();
  put<uint64_t>(o, h.size());
  o << h;
  old_write_state(o, sys, version);
  put_vec(o, r.x0); put_vec(o, r.at_contact); put_vec(o, r.at_mc); put_vec(o, r.at_K);
  return o.str();
}

}  // namespace dustagg::tsupport
