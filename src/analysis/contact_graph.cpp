#include "analysis/contact_graph.h"

#include <cmath>
#include <string>

#include "analysis/particle_index.h"
#include "core/error.h"
#include "core/large_buffer.h"

namespace gouge::analysis {

namespace {

enum class End : std::uint8_t { gouge, top, bottom, ignored };

}  // namespace

const char* force_measure_name(ForceMeasure m) {
  return m == ForceMeasure::normal ? "normal" : "total";
}

ContactGraph build_contact_graph(const Snapshot& s, ForceMeasure measure) {
  const auto& p = s.particles;
  const auto& c = s.contacts;
  ContactGraph g;
  const ParticleIndex index(p.id, s.step);
  g.node_of_particle.assign(p.size(), -1);
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.role[k] == Role::gouge) {
      g.node_of_particle[k] = std::int32_t(g.n_nodes++);
      g.particle_of_node.push_back(std::uint32_t(k));
    }
  }
  g.n_contacts_total = c.size();
  reserve_large(g.contact_index, c.size());
  reserve_large(g.force_n, c.size());
  reserve_large(g.node_a, c.size());
  reserve_large(g.node_b, c.size());
  reserve_large(g.branch_m, c.size());
  reserve_large(g.force_vector_n, c.size());

  auto resolve = [&](std::int64_t id, std::size_t contact, std::uint32_t& node) -> End {
    if (is_wall(id)) {
      if (id == wall_id::top) return End::top;
      if (id == wall_id::bottom) return End::bottom;
      return End::ignored;
    }
    const std::int64_t k = index.find(id);
    if (k < 0)
      throw Error("snapshot step " + std::to_string(s.step) + ": contact " +
                  std::to_string(contact) + " names particle id " + std::to_string(id) +
                  ", which is not in the particle list");
    switch (p.role[std::size_t(k)]) {
      case Role::gouge: node = std::uint32_t(g.node_of_particle[std::size_t(k)]); return End::gouge;
      case Role::top: return End::top;
      case Role::bottom: return End::bottom;
    }
    return End::ignored;
  };

  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.id_i[k] == c.id_j[k])
      throw Error("snapshot step " + std::to_string(s.step) + ": contact " + std::to_string(k) +
                  " joins particle " + std::to_string(c.id_i[k]) + " with itself");
    std::uint32_t ni = 0, nj = 0;
    const End ei = resolve(c.id_i[k], k, ni);
    const End ej = resolve(c.id_j[k], k, nj);
    const Vec3 f = measure == ForceMeasure::normal ? c.force_normal_n[k]
                                                   : c.force_normal_n[k] + c.force_tangential_n[k];
    const double magnitude = norm(f);
    if (!std::isfinite(magnitude))
      throw Error("snapshot step " + std::to_string(s.step) + ": contact " + std::to_string(k) +
                  " has a force that is not a finite number");
    std::uint32_t a = 0, b = 0;
    Vec3 branch = c.branch_m[k];
    if (ei == End::gouge && ej == End::gouge) {
      a = ni;
      b = nj;
      ++g.n_edges;
    } else if (ei == End::gouge && (ej == End::top || ej == End::bottom)) {
      a = ni;
      b = ej == End::top ? top_boundary : bottom_boundary;
    } else if (ej == End::gouge && (ei == End::top || ei == End::bottom)) {
      a = nj;
      b = ei == End::top ? top_boundary : bottom_boundary;
      branch = -branch;
    } else {
      ++g.n_ignored;  // side walls, other walls, plate-plate, plate-wall
      continue;
    }
    if (b == top_boundary) ++g.n_top;
    if (b == bottom_boundary) ++g.n_bottom;
    g.contact_index.push_back(std::uint32_t(k));
    g.force_n.push_back(magnitude);
    g.node_a.push_back(a);
    g.node_b.push_back(b);
    g.branch_m.push_back(branch);
    g.force_vector_n.push_back(f);
  }
  return g;
}

}  // namespace gouge::analysis
