#pragma once
// The contact network of one snapshot as the analysis sees it (docs/analysis.md): gouge
// particles are nodes, gouge-gouge contacts are edges, contacts with a top/bottom plate particle
// or wall are boundary contacts (flags, not nodes). Side walls and other walls are ignored.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/snapshot.h"

namespace gouge::analysis {

// The second end of a boundary contact: not a node index.
inline constexpr std::uint32_t top_boundary = std::numeric_limits<std::uint32_t>::max();
inline constexpr std::uint32_t bottom_boundary = top_boundary - 1;

inline bool is_boundary_end(std::uint32_t b) { return b >= bottom_boundary; }

// Which force a contact's magnitude F is: |f_n + f_t| (the total contact force, gouge's default
// and the paper's), or |f_n| (the normal force alone, as in much of the force-chain literature
// and in codes that dump only normal forces).
enum class ForceMeasure { total, normal };

// "total" / "normal"; nothing for another name.
const char* force_measure_name(ForceMeasure m);

// "Force contacts": the contacts that count in F_mean and F_max and can enter the network.
struct ContactGraph {
  std::uint32_t n_nodes = 0;                    // gouge particles
  std::vector<std::uint32_t> particle_of_node;  // node -> index into Snapshot::particles
  std::vector<std::int32_t> node_of_particle;   // particle index -> node, -1 for plate particles

  // One entry per force contact, in snapshot order.
  std::vector<std::uint32_t> contact_index;  // -> index into Snapshot::contacts
  std::vector<double> force_n;               // F = |f_n + f_t| (or |f_n|: ForceMeasure)
  std::vector<std::uint32_t> node_a;         // a gouge node
  std::vector<std::uint32_t> node_b;         // a gouge node, or top_boundary / bottom_boundary
  std::vector<Vec3> branch_m;                // from a to b (for boundary: to the wall mirror or plate particle)
  std::vector<Vec3> force_vector_n;          // f_n + f_t (or f_n) on the particle of the snapshot's id_i

  std::size_t n_contacts_total = 0;  // every contact of the snapshot
  std::size_t n_edges = 0, n_top = 0, n_bottom = 0, n_ignored = 0;
  std::size_t size() const { return force_n.size(); }
};

// Throws gouge::Error for a contact naming an unknown particle id, a particle in contact with
// itself, a duplicate particle id or a negative force magnitude (NaN).
ContactGraph build_contact_graph(const Snapshot& snapshot, ForceMeasure measure = ForceMeasure::total);

}  // namespace gouge::analysis
