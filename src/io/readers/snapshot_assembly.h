#pragma once
// Particles + contacts of one frame of a foreign code -> a complete gouge::Snapshot: roles from
// the boundary options, minimum-image branch vectors, overlaps from positions and radii, the
// normal/tangential split of total forces, one entry per touching pair.
#include <cstddef>

#include "core/snapshot.h"
#include "io/readers/boundary_spec.h"
#include "io/readers/foreign_contacts.h"
#include "io/readers/foreign_particles.h"

namespace gouge::readers {

// What became of every row of a contact frame: each row is either a contact of the snapshot or
// counted under exactly one reason (rows == kept + the others).
struct AssemblyReport {
  std::size_t rows = 0;               // contact rows read
  std::size_t kept = 0;               // contacts in the snapshot
  std::size_t duplicates = 0;         // the same pair a second time (MercuryDPM lists both sides)
  std::size_t boundary_boundary = 0;  // pairs of two boundary particles: never contacts
  std::size_t zero_force = 0;         // field-saver rows with no force: listed pairs that do not touch
  std::size_t not_touching = 0;       // distance > r_i + r_j (beyond rounding), no force
  // distance > r_i + r_j but a nonzero force: the geometry is not the one the forces came from.
  // An error unless AssemblyOptions::drop_untouching_forces.
  std::size_t not_touching_with_force = 0;
  bool flipped_orientation = false;  // by_repulsion files whose forces were on j

  std::size_t accounted() const {
    return kept + duplicates + boundary_boundary + zero_force + not_touching + not_touching_with_force;
  }
  AssemblyReport& operator+=(const AssemblyReport& o);
};

// Roles of the particles from the boundary options (throws on a contradiction).
std::vector<Role> assign_roles(const ForeignParticles& particles, const AssemblyOptions& options);

Snapshot assemble_snapshot(const ForeignParticles& particles, const RawContacts& contacts,
                           const AssemblyOptions& options, AssemblyReport* report = nullptr);

}  // namespace gouge::readers
