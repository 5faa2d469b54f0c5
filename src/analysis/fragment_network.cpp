#include "analysis/fragment_network.h"

#include <algorithm>
#include <string>

#include "analysis/particle_index.h"
#include "core/error.h"
#include "core/large_buffer.h"

namespace gouge::analysis {

namespace {

// One contact seen from the body with the smaller code (fragments, then plate particles, then
// walls), its forces turned to act on that body.
struct Entry {
  std::uint64_t a, b;
  std::uint32_t contact;
  bool flipped;
};

}  // namespace

FragmentNetwork fragment_network(const Snapshot& s, const FragmentSet& set) {
  const auto& p = s.particles;
  const auto& c = s.contacts;
  const std::size_t n = p.size();
  if (set.fragment_of_particle.size() != n)
    throw Error("snapshot step " + std::to_string(s.step) +
                ": the fragments were found in another snapshot (" +
                std::to_string(set.fragment_of_particle.size()) + " particles, not " +
                std::to_string(n) + ")");
  const std::uint64_t fragments = set.fragments.size();
  const ParticleIndex index(p.id, s.step);
  // A body's code: fragment f -> f; plate particle k -> fragments + k; wall w -> after them.
  const auto code = [&](std::int64_t id, std::size_t contact) -> std::uint64_t {
    if (is_wall(id)) return fragments + n + std::uint64_t(-id);
    const std::int64_t k = index.find(id);
    if (k < 0)
      throw Error("snapshot step " + std::to_string(s.step) + ": contact " + std::to_string(contact) +
                  " names particle id " + std::to_string(id) + ", which is not in the particle list");
    const std::uint32_t f = set.fragment_of_particle[std::size_t(k)];
    return f != no_fragment ? f : fragments + std::uint64_t(k);
  };

  FragmentNetwork out;
  std::vector<Entry> entries;
  reserve_large(entries, c.size());
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::uint64_t i = code(c.id_i[k], k), j = code(c.id_j[k], k);
    if (i == j && i < fragments) {
      ++out.internal_contacts;
      continue;
    }
    entries.push_back(i <= j ? Entry{i, j, std::uint32_t(k), false} : Entry{j, i, std::uint32_t(k), true});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.contact < y.contact;
  });
  out.summed_contacts = entries.size();

  Snapshot& t = out.snapshot;
  t.step = s.step;
  t.time_s = s.time_s;
  t.shear_strain = s.shear_strain;
  t.box = s.box;
  t.shear_axis = s.shear_axis;
  t.normal_axis = s.normal_axis;
  t.source = s.source;
  auto& q = t.particles;
  const bool velocities = p.velocity_m_per_s.size() == n;
  const bool spins = p.angular_velocity_rad_per_s.size() == n;
  const auto add_body = [&](std::int64_t id, double radius, Vec3 position, Role role) {
    q.id.push_back(id);
    q.radius_m.push_back(radius);
    q.position_m.push_back(position);
    q.role.push_back(role);
    if (velocities) q.velocity_m_per_s.push_back({});
    if (spins) q.angular_velocity_rad_per_s.push_back({});
  };
  for (const Fragment& f : set.fragments) add_body(f.first_id, 0.5 * f.diameter_m, f.centre_m, Role::gouge);
  for (std::size_t k = 0; k < n; ++k)
    if (set.fragment_of_particle[k] == no_fragment) add_body(p.id[k], p.radius_m[k], p.position_m[k], p.role[k]);

  // Where each body is and what names it, by code.
  const auto id_of = [&](std::uint64_t body) -> std::int64_t {
    if (body < fragments) return set.fragments[body].first_id;
    if (body < fragments + n) return p.id[body - fragments];
    return -std::int64_t(body - fragments - n);
  };
  const auto position_of = [&](std::uint64_t body) {
    return body < fragments ? set.fragments[body].centre_m : p.position_m[body - fragments];
  };
  // The centre of the particle of a contact's end that belongs to body `a`.
  const auto particle_position = [&](const Entry& e) {
    const std::int64_t id = e.flipped ? c.id_j[e.contact] : c.id_i[e.contact];
    return p.position_m[std::size_t(index.find(id))];
  };

  auto& d = t.contacts;
  const bool points = c.contact_point_m.size() == c.size();
  const bool overlaps = c.overlap_m.size() == c.size();
  for (std::size_t first = 0; first < entries.size();) {
    std::size_t last = first;
    const std::uint64_t a = entries[first].a, b = entries[first].b;
    while (last < entries.size() && entries[last].a == a && entries[last].b == b) ++last;
    Vec3 fn, ft, wall_branch, point_offset;
    double overlap = 0.0;
    const Vec3 first_point = points ? c.contact_point_m[entries[first].contact] : Vec3{};
    for (std::size_t k = first; k < last; ++k) {
      const Entry& e = entries[k];
      const double sign = e.flipped ? -1.0 : 1.0;
      fn += sign * c.force_normal_n[e.contact];
      ft += sign * c.force_tangential_n[e.contact];
      if (points) point_offset += minimum_image(s.box, first_point, c.contact_point_m[e.contact]);
      if (overlaps) overlap = std::max(overlap, c.overlap_m[e.contact]);
      // For a wall: the contact's branch to the wall mirror of its particle, moved to the body's
      // centre (it doubles the way from the centre to the contact point).
      if (b >= fragments + n)
        wall_branch += sign * c.branch_m[e.contact] +
                       2.0 * minimum_image(s.box, position_of(a), particle_position(e));
    }
    const double count = double(last - first);
    d.id_i.push_back(id_of(a));
    d.id_j.push_back(id_of(b));
    d.force_normal_n.push_back(fn);
    d.force_tangential_n.push_back(ft);
    d.branch_m.push_back(b >= fragments + n ? wall_branch / count
                                            : minimum_image(s.box, position_of(a), position_of(b)));
    if (points) d.contact_point_m.push_back(first_point + point_offset / count);
    if (overlaps) d.overlap_m.push_back(overlap);
    first = last;
  }
  return out;
}

}  // namespace gouge::analysis
