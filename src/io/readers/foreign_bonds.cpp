#include "io/readers/foreign_bonds.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"
#include "io/readers/foreign_particles.h"

namespace gouge::readers {
namespace {

constexpr double unknown = std::numeric_limits<double>::quiet_NaN();

// A bond's two ids, the smaller first: the same bond however a file orders its ends.
std::pair<std::int64_t, std::int64_t> key_of(std::int64_t i, std::int64_t j) { return {std::min(i, j), std::max(i, j)}; }

struct PairHash {
  std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& p) const {
    return std::hash<std::int64_t>()(p.first) * 1000003u ^ std::hash<std::int64_t>()(p.second);
  }
};

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

// The grain of each particle id of a frame: the components of its bonds, numbered in the order
// of their smallest particle id; particles without bonds have none.
std::unordered_map<std::int64_t, std::int64_t> grains_of(const ForeignParticles& frame) {
  const ForeignBonds& b = *frame.bonds;
  std::vector<std::size_t> parent(frame.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t a = find_root(parent, *frame.find(b.id_i[k])), c = find_root(parent, *frame.find(b.id_j[k]));
    if (a != c) parent[std::max(a, c)] = std::min(a, c);
  }
  std::vector<bool> bonded(frame.size(), false);
  for (std::size_t k = 0; k < b.size(); ++k) bonded[*frame.find(b.id_i[k])] = bonded[*frame.find(b.id_j[k])] = true;
  std::map<std::size_t, std::int64_t> smallest_id;  // root -> smallest id of its component
  for (std::size_t k = 0; k < frame.size(); ++k) {
    if (!bonded[k]) continue;
    auto [it, fresh] = smallest_id.emplace(find_root(parent, k), frame.id[k]);
    if (!fresh) it->second = std::min(it->second, frame.id[k]);
  }
  std::vector<std::pair<std::int64_t, std::size_t>> order;  // (smallest id, root)
  for (const auto& [root, id] : smallest_id) order.emplace_back(id, root);
  std::sort(order.begin(), order.end());
  std::unordered_map<std::size_t, std::int64_t> number;
  for (std::size_t g = 0; g < order.size(); ++g) number[order[g].second] = static_cast<std::int64_t>(g);
  std::unordered_map<std::int64_t, std::int64_t> out;
  for (std::size_t k = 0; k < frame.size(); ++k)
    if (bonded[k]) out[frame.id[k]] = number[find_root(parent, k)];
  return out;
}

void check_bonds(const ForeignParticles& frame) {
  const ForeignBonds& b = *frame.bonds;
  std::unordered_set<std::pair<std::int64_t, std::int64_t>, PairHash> seen;
  seen.reserve(2 * b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    for (const std::int64_t id : {b.id_i[k], b.id_j[k]})
      if (!frame.find(id))
        throw Error(fmt::format("{}: the bond {} - {} names particle {}, which is not in the particles of step {} ({})",
                                b.where(k), b.id_i[k], b.id_j[k], id, frame.step, frame.file));
    if (b.id_i[k] == b.id_j[k])
      throw Error(fmt::format("{}: a bond of particle {} to itself", b.where(k), b.id_i[k]));
    if (!seen.insert(key_of(b.id_i[k], b.id_j[k])).second)
      throw Error(fmt::format("{}: the bond {} - {} is listed twice", b.where(k), b.id_i[k], b.id_j[k]));
  }
}

BondBreakRecord break_in(const ForeignParticles& before, std::int64_t id_i, std::int64_t id_j, std::int64_t step) {
  BondBreakRecord r;
  r.step = step;
  r.time_s = unknown;
  r.shear_strain = unknown;
  r.id_i = id_i;
  r.id_j = id_j;
  const Vec3& xi = before.position_m[*before.find(id_i)];
  const Vec3& xj = before.position_m[*before.find(id_j)];
  r.bond_vector_m = before.box ? minimum_image(*before.box, xi, xj) : xj - xi;
  r.midpoint_m = xi + 0.5 * r.bond_vector_m;
  r.normal_force_n = r.shear_force_n = r.bending_moment_nm = r.twisting_moment_nm = unknown;
  r.normal_term = r.shear_term = r.elastic_energy_j = unknown;
  r.mode = 0;
  return r;
}

}  // namespace

std::string ForeignBonds::where(std::size_t k) const {
  auto it = std::upper_bound(m_files.begin(), m_files.end(), k,
                             [](std::size_t bond, const FileStart& f) { return bond < f.first_bond; });
  const std::string file = it == m_files.begin() ? std::string("bonds") : std::prev(it)->name;
  return fmt::format("{}:{}", file, m_line[k]);
}

void ForeignBonds::add_from(const ForeignBonds& other, std::size_t k) {
  const std::string at = other.where(k);
  const std::string file = at.substr(0, at.rfind(':'));
  if (m_files.empty() || m_files.back().name != file) from_file(file);
  add(other.id_i[k], other.id_j[k], other.m_line[k]);
}

std::vector<BondBreakRecord> attach_bond_history(std::vector<ForeignParticles>& frames) {
  std::vector<BondBreakRecord> breaks;
  const ForeignParticles* first = nullptr;
  const ForeignParticles* previous = nullptr;
  std::unordered_map<std::int64_t, std::int64_t> grain;
  for (ForeignParticles& frame : frames) {
    if (!frame.bonds) continue;
    check_bonds(frame);
    if (!first) {
      first = &frame;
      grain = grains_of(frame);
    }
    ForeignBonds& b = *frame.bonds;
    b.grain.assign(b.size(), -1);
    std::unordered_set<std::pair<std::int64_t, std::int64_t>, PairHash> now;
    now.reserve(2 * b.size());
    for (std::size_t k = 0; k < b.size(); ++k) {
      now.insert(key_of(b.id_i[k], b.id_j[k]));
      if (auto it = grain.find(b.id_i[k]); it != grain.end()) b.grain[k] = it->second;
    }
    if (previous) {
      const ForeignBonds& p = *previous->bonds;
      for (std::size_t k = 0; k < p.size(); ++k) {
        if (now.count(key_of(p.id_i[k], p.id_j[k]))) continue;
        BondBreakRecord r = break_in(*previous, p.id_i[k], p.id_j[k], frame.step);
        r.grain = p.grain[k];
        if (frame.time_s >= 0.0) r.time_s = frame.time_s;
        breaks.push_back(r);
      }
    }
    previous = &frame;
  }
  std::stable_sort(breaks.begin(), breaks.end(), [](const BondBreakRecord& a, const BondBreakRecord& b) {
    return std::tie(a.step, a.id_i, a.id_j) < std::tie(b.step, b.id_i, b.id_j);
  });
  return breaks;
}

void fill_bonds_from_breaks(std::vector<ForeignParticles>& frames, const std::vector<BondBreakRecord>& breaks) {
  const auto first = std::find_if(frames.begin(), frames.end(), [](const ForeignParticles& f) { return f.bonds.has_value(); });
  if (first == frames.end())
    throw Error("broken-bond records need the bonds at the start: give a data file with a Bonds section (or a "
                "bond dump, --bonds) among the particle files");
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, std::int64_t, PairHash> broke_at;
  for (const BondBreakRecord& r : breaks) {
    auto [it, fresh] = broke_at.emplace(key_of(r.id_i, r.id_j), r.step);
    if (!fresh) it->second = std::min(it->second, r.step);
  }
  for (auto f = std::next(first); f != frames.end(); ++f) {
    if (f->bonds) continue;
    ForeignBonds b;
    for (std::size_t k = 0; k < first->bonds->size(); ++k) {
      const auto it = broke_at.find(key_of(first->bonds->id_i[k], first->bonds->id_j[k]));
      if (it != broke_at.end() && it->second <= f->step) continue;
      b.add_from(*first->bonds, k);
    }
    f->bonds = std::move(b);
  }
}

void complete_break_records(std::vector<BondBreakRecord>& breaks, const std::vector<BondBreakRecord>& from_frames,
                            const std::vector<ForeignParticles>& frames) {
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, const BondBreakRecord*, PairHash> seen;
  for (const BondBreakRecord& r : from_frames) seen.emplace(key_of(r.id_i, r.id_j), &r);
  std::unordered_map<std::int64_t, std::int64_t> grain;
  const auto first = std::find_if(frames.begin(), frames.end(), [](const ForeignParticles& f) { return f.bonds.has_value(); });
  if (first != frames.end()) grain = grains_of(*first);
  for (BondBreakRecord& r : breaks) {
    const auto it = seen.find(key_of(r.id_i, r.id_j));
    if (it != seen.end()) {
      r.grain = it->second->grain;
      if (!std::isfinite(r.midpoint_m[0])) {
        r.midpoint_m = it->second->midpoint_m;
        r.bond_vector_m = it->second->bond_vector_m;
      }
    } else if (auto g = grain.find(r.id_i); g != grain.end()) {
      r.grain = g->second;
    }
  }
}

}  // namespace gouge::readers
