#include "analysis/bond_edges.h"

#include <cmath>
#include <string>

#include "analysis/particle_index.h"
#include "core/error.h"

namespace gouge::analysis {

BondedParticleNetwork with_bonds_as_contacts(const Snapshot& s) {
  BondedParticleNetwork out;
  out.snapshot = s;
  Snapshot& t = out.snapshot;
  t.bonds = {};
  const auto& b = s.bonds;
  if (b.size() == 0) return out;
  if (b.force_on_i_n.size() != b.size())
    throw Error("snapshot step " + std::to_string(s.step) + ": its " + std::to_string(b.size()) +
                " bonds come without their forces (bonds/force_on_i has " +
                std::to_string(b.force_on_i_n.size()) +
                " rows): the particle level with bonds needs them");
  const auto& p = s.particles;
  const ParticleIndex index(p.id, s.step);
  auto& c = t.contacts;
  const bool points = c.contact_point_m.size() == c.size();
  const bool overlaps = c.overlap_m.size() == c.size();
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto [i, j] = bond_ends(index, s, k);
    if (p.role[std::size_t(i)] != Role::gouge || p.role[std::size_t(j)] != Role::gouge) continue;
    const Vec3 xi = p.position_m[std::size_t(i)];
    const Vec3 branch = minimum_image(s.box, xi, p.position_m[std::size_t(j)]);
    const double length = norm(branch);
    const Vec3 f = b.force_on_i_n[k];
    if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.z))
      throw Error("snapshot step " + std::to_string(s.step) + ": bond " + std::to_string(k) +
                  " has no force (not a number; bonds read from another code's files carry none): "
                  "the particle level with bonds needs the bonds' forces; --network-level fragments "
                  "does not");
    // The axial part; a bond of zero length (never in a real aggregate) is all axial.
    const Vec3 axial = length > 0 ? dot(f, branch / length) * (branch / length) : f;
    c.id_i.push_back(b.id_i[k]);
    c.id_j.push_back(b.id_j[k]);
    c.force_normal_n.push_back(axial);
    c.force_tangential_n.push_back(f - axial);
    c.branch_m.push_back(branch);
    if (points) {
      const double ri = p.radius_m[std::size_t(i)], rj = p.radius_m[std::size_t(j)];
      c.contact_point_m.push_back(xi + branch * (ri + rj > 0 ? ri / (ri + rj) : 0.5));
    }
    if (overlaps) c.overlap_m.push_back(0.0);
    ++out.bond_edges;
  }
  return out;
}

}  // namespace gouge::analysis
