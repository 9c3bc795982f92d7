#pragma once
// An aggregate or periodic cell as the builders hand it around: monomers, contacts with their full
// state, and the box (open for aggregates, periodic for compressed cells). Code units.
#include <string>
#include <vector>

#include "dustagg/engine/box.hpp"
#include "dustagg/engine/contact_table.hpp"
#include "dustagg/engine/particles.hpp"
#include "dustagg/engine/system.hpp"

namespace dustagg {

struct Aggregate {
  Particles particles;
  ContactTable contacts;
  Box box;  // periodic for a compressed cell, open otherwise
  std::size_t size() const { return particles.size(); }
};

// Moves the aggregate into a fresh System (contacts kept with their state) and evaluates forces.
System make_system(Aggregate agg, const ContactParams& params, double dt);
// Copies any stepper's current state back out (for writing).
Aggregate extract_aggregate(const Stepper& sys);

Vec3 center_of_mass(const Particles& p);
// Rigid rotation about the centre of mass by a rotation vector: positions, velocities, spins and
// all lab-frame contact pointers turn together (docs/physics.md 2.4, A26).
void rotate_rigidly(Aggregate& agg, const Vec3& rotation);
void translate(Aggregate& agg, const Vec3& offset);
// Puts the monomers in Morton order (bins of 2 r1) and the contacts in ascending order of their
// first monomer, so that each thread's contacts touch mostly its own monomers (few border loads,
// engine/system.cpp) and gathers hit the cache. Cut spheres come out in tile-copy order, where a
// monomer's neighbours are scattered over the whole index range: two threads then ran the
// relaxation three times slower than one. Ids travel with the monomers.
void sort_for_locality(Aggregate& agg, double r1);
// Largest connected component by union-find over contacts; returns the indices kept.
std::vector<std::size_t> component_labels(std::size_t n, const ContactTable& contacts, std::size_t* count = nullptr);
void keep_largest_component(Aggregate& agg);
// Keeps only the listed particles (ascending) and the contacts among them.
void keep_particles(Aggregate& agg, const std::vector<std::size_t>& keep);

}  // namespace dustagg
