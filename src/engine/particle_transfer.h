#pragma once
// A particle as it travels between ranks or to rank 0: one fixed-size record of bytes holding
// every field of the store (for_each_field of model/particle_store.h), then the side walls'
// per-particle fields (zeros where the walls are not in use, and for a ghost), then where the
// neighbour grid places it. The fields are listed once, there; all ranks run the same binary.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/communicator.h"
#include "engine/contact_forces.h"
#include "model/particle_store.h"

namespace gouge {

// Bytes of one record.
std::size_t particle_record_bytes();
// Appends the record of `slot`; `walls` null (or not in use) gives zero wall fields.
void append_particle_record(Bytes& out, const ParticleStore& particles, const SideWalls* walls,
                            std::size_t slot, const Vec3& bin_position_m);
// Appends the particle of the record at `at`, and its wall history to `walls` when given and
// in use (a ghost has no wall contacts here: null); returns where the grid places it.
Vec3 append_from_record(const std::byte* at, ParticleStore& particles, WallHistory* walls);
// The record's role, id and position, without unpacking it.
Role record_role(const std::byte* at);
std::int64_t record_id(const std::byte* at);
Vec3 record_position(const std::byte* at);

// Whether the walls keep a history for every particle of the store.
bool walls_in_use(const ParticleStore& particles, const SideWalls& walls);
// Keeps the first `count` slots of the particle arrays (drops the ghosts).
void truncate_particles(ParticleStore& particles, SideWalls& walls, std::size_t count);
// Re-orders (and drops) local slots: slot k of the result is old slot order[k]; `walls` get
// the same order when they are given and their arrays have one entry a particle.
void reorder_particles(ParticleStore& particles, WallHistory* walls, const std::vector<std::size_t>& order);
void reorder_particles(ParticleStore& particles, SideWalls& walls, const std::vector<std::size_t>& order);

}  // namespace gouge
