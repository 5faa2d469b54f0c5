#include "io/readers/snapshot_assembly.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <set>
#include <unordered_set>

#include "core/error.h"

namespace gouge::readers {
namespace {

bool in_ranges(const std::vector<IdRange>& ranges, std::int64_t id) {
  for (const IdRange& r : ranges) {
    if (r.contains(id)) return true;
  }
  return false;
}

struct PairHash {
  std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& p) const {
    return std::hash<std::int64_t>()(p.first) * 1000003u ^ std::hash<std::int64_t>()(p.second);
  }
};

Box resolve_box(const ForeignParticles& particles, const RawContacts& contacts,
                const AssemblyOptions& options) {
  Box box;
  bool known = true;
  if (options.box) box = *options.box;
  else if (contacts.box) box = *contacts.box;
  else if (particles.box) box = *particles.box;
  else {
    known = false;
    // No file says: the extent of the particles.
    Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
            std::numeric_limits<double>::max()};
    Vec3 hi = -lo;
    for (std::size_t k = 0; k < particles.size(); ++k) {
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], particles.position_m[k][a] - particles.radius_m[k]);
        hi[a] = std::max(hi[a], particles.position_m[k][a] + particles.radius_m[k]);
      }
    }
    box.lo = lo;
    box.hi = hi;
    box.periodic = {false, false, false};
  }
  if (options.periodic) box.periodic = *options.periodic;
  if (!known) {
    for (int a = 0; a < 3; ++a) {
      if (box.periodic[a]) {
        throw Error(fmt::format("{}: axis {} is periodic but no file gives the box: state it with "
                                "--box xlo xhi ylo yhi zlo zhi",
                                particles.file, "xyz"[a]));
      }
    }
  }
  return box;
}

// The row's force as normal and tangential parts (normal: unit, i towards j or the wall).
template <class Fail>
void split_force(const RawContact& c, const Vec3& normal, Vec3& fn, Vec3& ft, const Fail& fail) {
  if (c.force_normal && c.force_tangential) {
    fn = *c.force_normal;
    ft = *c.force_tangential;
  } else if (c.force_total) {
    // Only the total force: its normal part is its projection on the centre-centre line.
    fn = c.force_normal ? *c.force_normal : normal * dot(*c.force_total, normal);
    ft = *c.force_total - fn;
  } else if (c.force_normal) {
    fn = *c.force_normal;
    ft = c.force_tangential ? *c.force_tangential : Vec3{};
  } else if (c.normal_force_magnitude) {
    fn = normal * (-std::fabs(*c.normal_force_magnitude));  // repulsive: on i, away from j
    ft = c.force_tangential ? *c.force_tangential : Vec3{};
  } else {
    fail(c, "the row has no force (expected total, normal or tangential force columns)");
  }
}

bool row_force_is_zero(const RawContact& c) {
  const auto zero = [](const std::optional<Vec3>& f) { return !f || norm2(*f) == 0.0; };
  return zero(c.force_total) && zero(c.force_normal) && zero(c.force_tangential) &&
         (!c.normal_force_magnitude || *c.normal_force_magnitude == 0.0);
}

// Why a pair that carries a force but does not touch is refused, and what to do about it.
std::string untouching_force_message(const Box& box, const ForeignParticles& p, std::size_t i, std::size_t j,
                                     double force_n) {
  const Vec3 branch = minimum_image(box, p.position_m[i], p.position_m[j]);
  const double gap = norm(branch) - p.radius_m[i] - p.radius_m[j];
  std::string hint;
  for (int a = 0; a < 3; ++a) {
    if (box.periodic[a]) continue;
    Box trial = box;
    trial.periodic[a] = true;
    // The box may be only the particles' extent here: "near" rather than "touching".
    if (norm(minimum_image(trial, p.position_m[i], p.position_m[j])) <= 2.0 * (p.radius_m[i] + p.radius_m[j])) {
      hint = fmt::format(" They would be neighbours across a periodic boundary along {}: if the cell is periodic "
                         "there, say so (--periodic, --box, or for ESyS-Particle the checkpoint's master file "
                         "<prefix>_t=<step>_0.txt, which holds both).", "xyz"[a]);
      break;
    }
  }
  return fmt::format("particles {} and {} carry a force of {:.6g} N but do not touch (gap {:.6g} m between their "
                     "surfaces): the particle positions are not those the forces came from.{} If that is "
                     "expected (particles of another step), --drop-untouching-forces drops such rows and "
                     "counts them; the network then lacks those forces.",
                     p.id[i], p.id[j], force_n, gap, hint);
}

}  // namespace

AssemblyReport& AssemblyReport::operator+=(const AssemblyReport& o) {
  rows += o.rows;
  kept += o.kept;
  duplicates += o.duplicates;
  boundary_boundary += o.boundary_boundary;
  zero_force += o.zero_force;
  not_touching += o.not_touching;
  not_touching_with_force += o.not_touching_with_force;
  flipped_orientation = flipped_orientation || o.flipped_orientation;
  return *this;
}

namespace {

const char* axis_name(int a) { return a == 0 ? "x" : a == 1 ? "y" : "z"; }

// The share of `plates` in the middle third of their range along `axis`: about 0 for two plates
// across that axis, about a third when the axis runs along them.
double middle_share(const ForeignParticles& particles, const std::vector<std::size_t>& plates, int axis) {
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (std::size_t k : plates) {
    lo = std::min(lo, particles.position_m[k][axis]);
    hi = std::max(hi, particles.position_m[k][axis]);
  }
  if (!(hi > lo)) return 1.0;
  std::size_t middle = 0;
  for (std::size_t k : plates) {
    const double u = (particles.position_m[k][axis] - lo) / (hi - lo);
    middle += u > 1.0 / 3.0 && u < 2.0 / 3.0;
  }
  return static_cast<double>(middle) / static_cast<double>(plates.size());
}

// Plate particles split at the middle of their range along the normal axis are two plates only
// if they lie in two layers across it; along a wrong axis the split gives plausible wrong
// numbers. Refused when another axis shows the two layers.
void refuse_plates_not_layered(const ForeignParticles& particles, const std::vector<std::size_t>& plates,
                               int normal_axis) {
  constexpr double kLayered = 0.02;  // (a few plate particles of a rough plate may stick out)
  const double along_normal = middle_share(particles, plates, normal_axis);
  if (along_normal <= kLayered) return;
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == normal_axis || middle_share(particles, plates, axis) > kLayered) continue;
    throw Error(fmt::format(
        "{}: the plate particles do not lie in two layers across {} (the normal axis: {:.0f} % of them are in "
        "the middle third of their {} range), but they do across {}: give the layer's normal axis "
        "(--normal-axis {}, or normal_axis=\"{}\" in Python)",
        particles.file, axis_name(normal_axis), 100.0 * along_normal, axis_name(normal_axis), axis_name(axis),
        axis_name(axis), axis_name(axis)));
  }
}

// A boundary type that no particle has is a slip (a type count from 0, another file), not a
// cell without that boundary.
void refuse_missing_boundary_types(const ForeignParticles& particles, const BoundarySpec& b) {
  std::set<int> present(particles.type.begin(), particles.type.end());
  for (const auto* types : {&b.plate_types, &b.top_types, &b.bottom_types}) {
    for (const int t : *types) {
      if (present.count(t)) continue;
      std::string listed;
      for (const int p : present) listed += (listed.empty() ? "" : ", ") + std::to_string(p);
      throw Error(fmt::format("{}: no particle has type {}, named a boundary type (its particles' types: {})",
                              particles.file, t, listed.empty() ? "none" : listed));
    }
  }
}

}  // namespace

std::vector<Role> assign_roles(const ForeignParticles& particles, const AssemblyOptions& options) {
  const BoundarySpec& b = options.boundaries;
  const std::size_t n = particles.size();
  std::vector<Role> role(n, Role::gouge);
  for (std::size_t k = 0; k < particles.role_hint.size() && k < n; ++k) {
    role[k] = static_cast<Role>(particles.role_hint[k]);
  }
  std::vector<std::size_t> plates;
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t id = particles.id[k];
    const int type = particles.type.empty() ? 0 : particles.type[k];
    const bool top = in_ranges(b.top_ids, id) || b.top_types.count(type) > 0;
    const bool bottom = in_ranges(b.bottom_ids, id) || b.bottom_types.count(type) > 0;
    if (top && bottom) {
      throw Error(fmt::format("{}:{}: particle {} (type {}) is named both a top and a bottom "
                              "boundary particle by the boundary options",
                              particles.file, k < particles.line.size() ? particles.line[k] : 0, id, type));
    }
    if (top) role[k] = Role::top;
    else if (bottom) role[k] = Role::bottom;
    else if (b.plate_types.count(type) > 0) plates.push_back(k);
  }
  refuse_missing_boundary_types(particles, b);
  if (!plates.empty()) {
    refuse_plates_not_layered(particles, plates, options.normal_axis);
    // Two plates, one at each end of the layer: split at the middle of their heights.
    const int a = options.normal_axis;
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for (std::size_t k : plates) {
      lo = std::min(lo, particles.position_m[k][a]);
      hi = std::max(hi, particles.position_m[k][a]);
    }
    const double middle = 0.5 * (lo + hi);
    for (std::size_t k : plates) role[k] = particles.position_m[k][a] > middle ? Role::top : Role::bottom;
  }
  return role;
}

Snapshot assemble_snapshot(const ForeignParticles& particles, const RawContacts& contacts,
                           const AssemblyOptions& options, AssemblyReport* report_out) {
  AssemblyReport report;
  Snapshot s;
  s.step = contacts.step >= 0 ? contacts.step : std::max<std::int64_t>(particles.step, 0);
  if (contacts.time_s >= 0.0) s.time_s = contacts.time_s;
  else if (particles.time_s >= 0.0) s.time_s = particles.time_s;
  else if (options.timestep_s > 0.0) s.time_s = static_cast<double>(s.step) * options.timestep_s;
  s.box = resolve_box(particles, contacts, options);
  // Another code's dumps do not say the strain: unknown (NaN, "-" in tables) unless a plate-force
  // file gives it (cli/foreign_input_options), never a plausible 0.
  s.shear_strain = std::numeric_limits<double>::quiet_NaN();
  s.shear_axis = options.shear_axis;
  s.normal_axis = options.normal_axis;
  s.source = options.source;

  const std::size_t n = particles.size();
  s.particles.id = particles.id;
  s.particles.radius_m = particles.radius_m;
  s.particles.position_m = particles.position_m;
  s.particles.velocity_m_per_s = particles.velocity_m_per_s;
  s.particles.angular_velocity_rad_per_s = particles.angular_velocity_rad_per_s;
  s.particles.velocity_m_per_s.resize(n);
  s.particles.angular_velocity_rad_per_s.resize(n);
  s.particles.role = assign_roles(particles, options);
  if (particles.bonds) {
    // The intact bonds the frame lists; the other code's bond loads are not read (unknown).
    const ForeignBonds& b = *particles.bonds;
    constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
    const std::size_t nb = b.size();
    s.bonds.id_i = b.id_i;
    s.bonds.id_j = b.id_j;
    s.bonds.grain = b.grain;
    s.bonds.grain.resize(nb, -1);
    s.bonds.force_on_i_n.assign(nb, Vec3{unknown, unknown, unknown});
    for (auto* column : {&s.bonds.normal_force_n, &s.bonds.shear_force_n, &s.bonds.bending_moment_nm,
                         &s.bonds.twisting_moment_nm, &s.bonds.normal_term, &s.bonds.shear_term})
      column->assign(nb, unknown);
  }

  struct Built {
    std::int64_t i, j;
    Vec3 point, fn, ft, branch;
    double overlap;
  };
  std::vector<Built> built;
  built.reserve(contacts.rows.size());
  std::unordered_set<std::pair<std::int64_t, std::int64_t>, PairHash> seen;
  seen.reserve(contacts.rows.size() * 2);
  auto fail = [&](const RawContact& c, const std::string& what) {
    throw Error(fmt::format("{}:{}: {}", contacts.file, c.line, what));
  };
  std::size_t toward_j = 0, away_from_j = 0;

  for (const RawContact& c : contacts.rows) {
    ++report.rows;
    const std::size_t* pi = particles.find(c.id_i);
    if (!pi) {
      fail(c, fmt::format("unknown particle id {}: it is not in the particle file {}", c.id_i,
                          particles.file));
    }
    const std::size_t i = *pi;
    const Vec3 xi = particles.position_m[i];
    const double ri = particles.radius_m[i];
    Built b;
    b.i = c.id_i;
    std::optional<std::size_t> j_index;  // the partner, for a particle pair
    Vec3 normal;  // unit, from i towards j (or towards the wall)
    if (c.j_is_wall) {
      const BoundarySpec& bs = options.boundaries;
      b.j = bs.top_walls.count(c.id_j) ? wall_id::top
            : bs.bottom_walls.count(c.id_j) ? wall_id::bottom
                                            : wall_id::other;
      if (!seen.emplace(c.id_i, -1 - c.id_j).second) {
        ++report.duplicates;
        continue;
      }
      if (!c.contact_point) fail(c, "a wall contact needs the contact point");
      const Vec3 to_point = minimum_image(s.box, xi, *c.contact_point);
      const double d = norm(to_point);
      if (!(d > 0.0)) fail(c, "the contact point is at the particle centre");
      normal = to_point / d;
      b.branch = 2.0 * to_point;
      b.overlap = c.overlap ? *c.overlap : ri - d;
      b.point = *c.contact_point;
    } else {
      if (c.id_j == c.id_i) fail(c, fmt::format("particle {} is in contact with itself", c.id_i));
      const std::size_t* pj = particles.find(c.id_j);
      if (!pj) {
        fail(c, fmt::format("unknown particle id {}: it is not in the particle file {}", c.id_j,
                            particles.file));
      }
      const std::size_t j = *pj;
      b.j = c.id_j;
      const auto key = std::minmax(c.id_i, c.id_j);
      if (!seen.emplace(key.first, key.second).second) {
        ++report.duplicates;
        continue;
      }
      if (contacts.zero_force_is_no_contact && row_force_is_zero(c)) {
        ++report.zero_force;
        continue;
      }
      if (s.particles.role[i] != Role::gouge && s.particles.role[j] != Role::gouge) {
        ++report.boundary_boundary;
        continue;
      }
      const double rj = particles.radius_m[j];
      b.branch = minimum_image(s.box, xi, particles.position_m[j]);
      const double d = norm(b.branch);
      if (!(d > 0.0)) fail(c, fmt::format("particles {} and {} are at the same position", c.id_i, c.id_j));
      b.overlap = ri + rj - d;
      normal = b.branch / d;
      b.point = c.contact_point ? *c.contact_point : xi + normal * (ri - 0.5 * b.overlap);
      j_index = j;
    }
    split_force(c, normal, b.fn, b.ft, fail);
    const bool has_force = norm2(b.fn) + norm2(b.ft) > 0.0;
    if (contacts.zero_force_is_no_contact && !has_force) {
      ++report.zero_force;
      continue;
    }
    if (j_index && b.overlap < -options.touch_tolerance * (ri + particles.radius_m[*j_index])) {
      if (!has_force) {
        ++report.not_touching;
        continue;
      }
      if (options.drop_untouching_forces) {
        ++report.not_touching_with_force;
        continue;
      }
      fail(c, untouching_force_message(s.box, particles, i, *j_index, norm(b.fn + b.ft)));
    }
    const double fn_along = dot(b.fn, normal);
    if (fn_along > 0.0) ++toward_j;
    else if (fn_along < 0.0) ++away_from_j;
    built.push_back(b);
  }
  if (contacts.orientation == ForceOrientation::by_repulsion && toward_j > away_from_j) {
    // The file holds the forces on the second particle: turn them into forces on the first.
    report.flipped_orientation = true;
    for (Built& b : built) {
      b.fn = -b.fn;
      b.ft = -b.ft;
    }
  }
  SnapshotContacts& out = s.contacts;
  for (const Built& b : built) {
    out.id_i.push_back(b.i);
    out.id_j.push_back(b.j);
    out.contact_point_m.push_back(b.point);
    out.force_normal_n.push_back(b.fn);
    out.force_tangential_n.push_back(b.ft);
    out.branch_m.push_back(b.branch);
    out.overlap_m.push_back(b.overlap);
  }
  report.kept = out.size();
  if (report.accounted() != report.rows)
    throw Error(fmt::format("{}: internal error: {} rows read but {} accounted for", contacts.file, report.rows, report.accounted()));
  if (report_out) *report_out = report;
  return s;
}

}  // namespace gouge::readers
