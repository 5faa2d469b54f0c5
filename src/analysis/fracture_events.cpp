#include "analysis/fracture_events.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <unordered_set>

#include <fmt/format.h>

#include "analysis/csv_cell.h"
#include "analysis/friction_drops.h"
#include "analysis/particle_index.h"
#include "analysis/union_find.h"
#include "core/error.h"

namespace gouge::analysis {

namespace {

std::uint64_t pair_key(std::int64_t a, std::int64_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) ^ std::uint64_t(b);
}

// Midpoints into cells at least max_distance wide, so that the breaks within reach of one lie
// in its cell and the 26 around it; periodic axes wrap (with fewer than three cells an axis'
// neighbours repeat, hence the set).
class BreakCells {
 public:
  BreakCells(const Box& box, double width_m) : m_box(box), m_width(width_m) {
    const Vec3 len = box.length();
    for (int k = 0; k < 3; ++k) {
      m_count[k] = 0;
      if (box.periodic[k] && len[k] > 0) {
        m_count[k] = std::max<std::int64_t>(1, std::int64_t(std::floor(len[k] / width_m)));
        m_cell_width[k] = len[k] / double(m_count[k]);
      } else {
        m_cell_width[k] = width_m;
      }
    }
  }
  std::array<std::int64_t, 3> cell_of(const Vec3& x) const {
    std::array<std::int64_t, 3> c{};
    for (int k = 0; k < 3; ++k) {
      const double u = (x[k] - m_box.lo[k]) / m_cell_width[k];
      c[k] = std::int64_t(std::floor(u));
      if (m_count[k] > 0) c[k] = ((c[k] % m_count[k]) + m_count[k]) % m_count[k];
    }
    return c;
  }
  std::set<std::array<std::int64_t, 3>> around(const std::array<std::int64_t, 3>& c) const {
    std::set<std::array<std::int64_t, 3>> out;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          std::array<std::int64_t, 3> n{c[0] + dx, c[1] + dy, c[2] + dz};
          for (int k = 0; k < 3; ++k)
            if (m_count[k] > 0) n[k] = ((n[k] % m_count[k]) + m_count[k]) % m_count[k];
          out.insert(n);
        }
    return out;
  }

 private:
  Box m_box;
  double m_width;
  std::array<std::int64_t, 3> m_count{};
  Vec3 m_cell_width;
};

double median_bond_length(const std::vector<BondBreakRecord>& breaks) {
  std::vector<double> lengths;
  lengths.reserve(breaks.size());
  for (const auto& b : breaks) lengths.push_back(norm(b.bond_vector_m));
  if (lengths.empty()) return 0.0;
  std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2];
}

// The timeseries rows around [first, last]: the last row before first, the first at or after last.
std::pair<const FrictionSample*, const FrictionSample*> rows_around(const FrictionSeries& series,
                                                                    std::int64_t first,
                                                                    std::int64_t last) {
  const auto& rows = series.rows();
  const auto after = std::lower_bound(rows.begin(), rows.end(), last,
                                      [](const FrictionSample& r, std::int64_t s) { return r.step < s; });
  const auto before = std::lower_bound(rows.begin(), rows.end(), first,
                                       [](const FrictionSample& r, std::int64_t s) { return r.step < s; });
  return {before == rows.begin() ? nullptr : &*(before - 1), after == rows.end() ? nullptr : &*after};
}

bool in_shear(const FrictionSeries& series, const FrictionSample& row) {
  return !series.has_stage() || row.stage == "shear";
}

}  // namespace

std::vector<BreakSplit> replay_breaks(const std::vector<BondBreakRecord>& breaks,
                                      const Snapshot& reference) {
  const auto& p = reference.particles;
  const ParticleIndex index(p.id, reference.step);
  UnionFind sets{std::uint32_t(p.size())};
  std::unordered_set<std::uint64_t> intact;
  const auto gouge_pair = [&](std::int64_t i, std::int64_t j) {
    return p.role[std::size_t(i)] == Role::gouge && p.role[std::size_t(j)] == Role::gouge;
  };
  const auto join = [&](std::int64_t i, std::int64_t j) {
    const std::uint32_t ri = sets.find(std::uint32_t(i)), rj = sets.find(std::uint32_t(j));
    if (ri != rj) sets.join_roots(ri, rj);
  };
  const auto& b = reference.bonds;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto [i, j] = bond_ends(index, reference, k);
    intact.insert(pair_key(b.id_i[k], b.id_j[k]));
    if (gouge_pair(i, j)) join(i, j);
  }
  std::vector<BreakSplit> out(breaks.size());
  for (std::size_t n = breaks.size(); n-- > 0;) {
    const BondBreakRecord& r = breaks[n];
    if (r.step > reference.step || intact.count(pair_key(r.id_i, r.id_j))) continue;  // unknown
    const std::int64_t i = index.find(r.id_i), j = index.find(r.id_j);
    if (i < 0 || j < 0)
      throw Error("bond break " + std::to_string(n) + " (step " + std::to_string(r.step) +
                  ") names particle id " + std::to_string(i < 0 ? r.id_i : r.id_j) +
                  ", which the snapshot of step " + std::to_string(reference.step) + " does not hold");
    BreakSplit& s = out[n];
    s.known = true;
    if (!gouge_pair(i, j)) continue;  // a bond to a plate particle holds no fragment together
    const std::uint32_t ri = sets.find(std::uint32_t(i)), rj = sets.find(std::uint32_t(j));
    if (ri == rj) continue;
    s.split = true;
    s.larger_particles = std::max(sets.size(ri), sets.size(rj));
    s.smaller_particles = std::min(sets.size(ri), sets.size(rj));
    sets.join_roots(ri, rj);
  }
  return out;
}

FractureEvents group_fracture_events(const std::vector<BondBreakRecord>& breaks, const Box& box,
                                     const std::vector<BreakSplit>& splits,
                                     const FractureEventOptions& options,
                                     const FrictionSeries* friction) {
  if (!splits.empty() && splits.size() != breaks.size())
    throw Error("fracture events: " + std::to_string(splits.size()) + " split answers for " +
                std::to_string(breaks.size()) + " breaks");
  if (options.max_gap_steps < 0) throw Error("fracture events: max_gap_steps must be >= 0");
  if (!(options.max_distance_m >= 0)) throw Error("fracture events: max_distance_m must be >= 0");
  for (std::size_t n = 1; n < breaks.size(); ++n)
    if (breaks[n].step < breaks[n - 1].step)
      throw Error("fracture events: bond break " + std::to_string(n) + " (step " +
                  std::to_string(breaks[n].step) + ") comes after step " +
                  std::to_string(breaks[n - 1].step) + ": breaks must be in step order");
  FractureEvents out;
  out.max_gap_steps = options.max_gap_steps;
  out.max_distance_m = options.max_distance_m > 0 ? options.max_distance_m : 2.0 * median_bond_length(breaks);
  const std::size_t n = breaks.size();
  if (n == 0) return out;

  UnionFind linked{std::uint32_t(n)};
  const double reach = out.max_distance_m;
  const BreakCells cells(box, reach > 0 ? reach : 1.0);
  std::map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>> in_cell;  // in step order
  for (std::uint32_t a = 0; a < n; ++a) {
    const auto c = cells.cell_of(breaks[a].midpoint_m);
    for (const auto& near : cells.around(c)) {
      const auto it = in_cell.find(near);
      if (it == in_cell.end()) continue;
      const auto& list = it->second;
      for (auto k = list.size(); k-- > 0;) {
        const std::uint32_t b = list[k];
        if (breaks[a].step - breaks[b].step > options.max_gap_steps) break;
        if (norm(minimum_image(box, breaks[b].midpoint_m, breaks[a].midpoint_m)) > reach) continue;
        const std::uint32_t ra = linked.find(a), rb = linked.find(b);
        if (ra != rb) linked.join_roots(ra, rb);
      }
    }
    in_cell[c].push_back(a);
  }

  // Events numbered by their first break; each break's members in step order.
  out.event_of_break.assign(n, 0);
  std::vector<std::int64_t> event_of_root(n, -1);
  std::vector<std::vector<std::uint32_t>> members;
  for (std::uint32_t a = 0; a < n; ++a) {
    const std::uint32_t r = linked.find(a);
    if (event_of_root[r] < 0) {
      event_of_root[r] = std::int64_t(members.size());
      members.emplace_back();
    }
    out.event_of_break[a] = std::uint32_t(event_of_root[r]);
    members[std::size_t(event_of_root[r])].push_back(a);
  }
  for (const auto& m : members) {
    FractureEvent e;
    const BondBreakRecord& first = breaks[m.front()];
    e.first_step = first.step;
    e.last_step = breaks[m.back()].step;
    e.time_s = first.time_s;
    e.shear_strain = first.shear_strain;
    e.breaks = m.size();
    std::vector<Vec3> unwrapped;
    Vec3 sum;
    std::set<std::int64_t> grains;
    bool all_known = !splits.empty();
    std::int64_t split_count = 0;
    for (std::uint32_t a : m) {
      const BondBreakRecord& r = breaks[a];
      const Vec3 x = first.midpoint_m + minimum_image(box, first.midpoint_m, r.midpoint_m);
      unwrapped.push_back(x);
      sum += x;
      e.tension_breaks += r.mode == 1;
      e.shear_breaks += r.mode == 2;
      e.energy_released_j += r.elastic_energy_j;
      grains.insert(r.grain);
      if (!splits.empty()) {
        all_known = all_known && splits[a].known;
        if (splits[a].split) {
          ++split_count;
          e.largest_piece_split_off = std::max(e.largest_piece_split_off, splits[a].smaller_particles);
        }
      }
    }
    e.grains = grains.size();
    e.splits = all_known ? split_count : -1;
    const Vec3 centre = sum / double(m.size());
    for (const Vec3& x : unwrapped) e.extent_m = std::max(e.extent_m, norm(x - centre));
    e.centre_m = centre;
    const Vec3 len = box.length();
    for (int k = 0; k < 3; ++k)
      if (box.periodic[k] && len[k] > 0)
        e.centre_m[k] = box.lo[k] + (centre[k] - box.lo[k]) - len[k] * std::floor((centre[k] - box.lo[k]) / len[k]);
    e.dominant_mode = e.tension_breaks > e.shear_breaks   ? "tension"
                      : e.shear_breaks > e.tension_breaks ? "shear"
                                                          : "mixed";
    if (friction) {
      const auto [before, after] = rows_around(*friction, e.first_step, e.last_step);
      if (before) e.friction_before = before->friction, e.stage = before->stage;
      if (after) e.friction_after = after->friction;
    }
    out.events.push_back(std::move(e));
  }
  return out;
}

EventsAgainstFriction events_against_friction(const FractureEvents& events,
                                              const FrictionSeries& friction) {
  EventsAgainstFriction out;
  std::int64_t span_lo = 0, span_hi = -1;
  for (const FractureEvent& e : events.events) {
    const auto [before, after] = rows_around(friction, e.first_step, e.last_step);
    if (!before || !after || !std::isfinite(before->friction) || !std::isfinite(after->friction)) continue;
    if (!in_shear(friction, *before) || !in_shear(friction, *after)) continue;
    if (out.events == 0) span_lo = before->step;
    span_hi = std::max(span_hi, after->step);
    ++out.events;
    out.in_drops += after->friction < before->friction;
  }
  if (out.events == 0) return out;
  std::size_t intervals = 0, falling = 0;
  const auto& rows = friction.rows();
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    if (rows[k].step < span_lo || rows[k + 1].step > span_hi) continue;
    if (!std::isfinite(rows[k].friction) || !std::isfinite(rows[k + 1].friction)) continue;
    if (!in_shear(friction, rows[k]) || !in_shear(friction, rows[k + 1])) continue;
    ++intervals;
    falling += rows[k + 1].friction < rows[k].friction;
  }
  if (intervals == 0) return out;
  out.drop_share = double(falling) / double(intervals);
  out.binomial_p = binomial_two_sided_p(out.in_drops, out.events, out.drop_share);
  return out;
}

std::string fracture_events_csv(const FractureEvents& events) {
  std::string csv =
      "event,first_step,last_step,time_s,shear_strain,centre_x_m,centre_y_m,centre_z_m,extent_m,"
      "breaks,tension_breaks,shear_breaks,dominant_mode,grains,energy_released_j,splits,"
      "largest_piece_split_off,friction_before,friction_after,stage\n";
  for (std::size_t k = 0; k < events.events.size(); ++k) {
    const FractureEvent& e = events.events[k];
    csv += fmt::format("{},{},{},{},{},{},{},{},{},", k, e.first_step, e.last_step, csv_cell(e.time_s),
                       csv_cell(e.shear_strain), csv_cell(e.centre_m.x), csv_cell(e.centre_m.y),
                       csv_cell(e.centre_m.z), csv_cell(e.extent_m));
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", e.breaks, e.tension_breaks, e.shear_breaks,
                       e.dominant_mode, e.grains, csv_cell(e.energy_released_j),
                       e.splits < 0 ? std::string() : std::to_string(e.splits),
                       e.splits < 0 ? std::string() : std::to_string(e.largest_piece_split_off),
                       csv_cell(e.friction_before), csv_cell(e.friction_after), e.stage);
  }
  return csv;
}

}  // namespace gouge::analysis
