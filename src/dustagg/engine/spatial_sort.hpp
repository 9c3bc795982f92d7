#pragma once
// Spatial (Morton, Z-order) sorting of particles, for memory locality in the contact loop and the
// neighbour search: monomers close in space get close indices, and the contact table, renumbered,
// is put in ascending order of its first particle. Deterministic (a pure function of the
// positions; ties by index). Apply it to a state before a System is made from it (particle indices
// change; Particles::id keeps each monomer's identity).
#include <cstdint>
#include <span>
#include <vector>

#include "dustagg/engine/contact_table.hpp"
#include "dustagg/engine/particles.hpp"

namespace dustagg {

// order[k] = index of the particle that goes to position k. Positions are binned on cubes of side
// `cell` (e.g. 2 r1) and the bins visited in Morton order.
std::vector<uint32_t> morton_order(std::span<const Vec3> x, double cell);

// Permutes every particle array by `order` (as returned by morton_order), renumbers the contacts
// accordingly and sorts them by (first, second) particle, keeping each contact's state, shift,
// books and load and its orientation (which particle is 1). Per-particle books (optional) travel too.
void reorder_particles(Particles& p, ContactTable& c, const std::vector<uint32_t>& order,
                       std::vector<ChannelEnergy>* particle_books = nullptr);

// Both in one: Morton order on cubes of side `cell`.
void sort_spatially(Particles& p, ContactTable& c, double cell);

}  // namespace dustagg
