#pragma once
// What a rank exchanges with the ranks of the neighbouring bricks. At a neighbour-list build:
// particles that left the brick move to their new owner with their springs (migrate), then
// copies of the neighbours' particles within the ghost reach of the brick are appended after
// the local ones (ghosts), in two stages, x then y, the y stage passing on x ghosts so that
// the diagonal bricks are covered. Every step in between, the ghosts' positions and velocities
// come from their owners along the same routes (forward). A rank evaluates every pair that has
// one of its particles, also those with a ghost, so no force travels back (no reverse pass).
#include <cstdint>
#include <vector>

#include "engine/brick_grid.h"
#include "engine/communicator.h"
#include "engine/contact_forces.h"
#include "engine/contact_history.h"
#include "model/shear_cell.h"

namespace gouge {

class Halo {
 public:
  Halo(const BrickGrid& grid, Communicator& comm) : m_grid(grid), m_comm(&comm) {}

  const BrickGrid& grid() const { return m_grid; }
  // New brick faces (the load balance), taking effect at the next migrate.
  void set_grid(const BrickGrid& grid) { m_grid = grid; }
  bool decomposed() const { return m_grid.bricks() > 1; }
  // Keeps this rank's particles of a whole cell (every rank builds the same one).
  void keep_own(ShearCell& cell, SideWalls& walls) const;
  // Ghosts dropped, particles that left the brick sent to their owners with the springs that
  // involve them, the local slots re-packed as gouge | bottom plate | top plate.
  void migrate(ShearCell& cell, SideWalls& walls, std::vector<SpringRecord>& springs);
  // Appends the ghosts: every particle of another brick within `reach_m` of this one. Called
  // right after keep_own or migrate (no ghosts present).
  void build_ghosts(ShearCell& cell, double reach_m);
  // Positions and velocities of the ghosts from their owners (the particle count is unchanged),
  // and their orientations when set_forward_orientation (bonds read them; a run of spheres
  // integrates none).
  void forward(ParticleStore& particles);
  void set_forward_orientation(bool on) { m_forward_orientation = on; }
  // Where the neighbour grid places each slot (a ghost across the periodic x boundary sits
  // beside the brick, not at its wrapped position); empty when nothing is decomposed.
  const std::vector<Vec3>& bin_positions() const { return m_bin; }
  std::size_t local_count() const { return m_local_count; }

 private:
  struct Route {
    int to = -1, from = -1;
    std::vector<std::int32_t> send_slots;
    std::size_t receive_begin = 0, receive_end = 0;
  };
  BrickGrid m_grid;
  Communicator* m_comm;
  std::vector<Route> m_routes;
  // forward's messages, kept from step to step so that a step allocates nothing
  std::vector<Communicator::Exchange> m_exchanges;
  std::vector<Bytes> m_received;
  std::vector<Vec3> m_bin;
  std::size_t m_local_count = 0;
  bool m_forward_orientation = false;
};

}  // namespace gouge
