#include "analysis/fragments.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "analysis/offset_union_find.h"
#include "analysis/particle_index.h"
#include "analysis/symmetric_eigen.h"
#include "core/error.h"

namespace gouge::analysis {

BreakGrains::BreakGrains(const std::vector<BondBreakRecord>& breaks) {
  m_grain.reserve(2 * breaks.size());
  m_breaks.reserve(breaks.size());
  for (const auto& b : breaks) {
    m_grain.emplace_back(b.id_i, b.grain);
    m_grain.emplace_back(b.id_j, b.grain);
    m_breaks.push_back({b.step, b.id_i, b.id_j, b.grain});
  }
  std::stable_sort(m_breaks.begin(), m_breaks.end(),
                   [](const Break& a, const Break& b) { return a.step < b.step; });
  std::sort(m_grain.begin(), m_grain.end());
  m_grain.erase(std::unique(m_grain.begin(), m_grain.end(),
                            [](const auto& a, const auto& b) { return a.first == b.first; }),
                m_grain.end());
}

std::int64_t BreakGrains::find(std::int64_t particle_id) const {
  const auto it = std::lower_bound(m_grain.begin(), m_grain.end(), particle_id,
                                   [](const auto& entry, std::int64_t id) { return entry.first < id; });
  return it != m_grain.end() && it->first == particle_id ? it->second : -1;
}

namespace {

// Sums over one fragment's particles, their positions taken relative to the fragment's root
// (small numbers: the second moments lose no digits to the box coordinates).
struct Moments {
  std::uint32_t root = 0, particles = 0;
  std::int64_t first_id = -1, grain = -1;
  bool mixed = false;  // particles of more than one known grain
  double volume = 0;
  Vec3 first;                    // sum V r
  std::array<double, 6> second{};  // sum V r r^T: xx yy zz xy xz yz
};

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// The most frequent known grain of each mixed fragment (ties: the smaller grain id).
void settle_mixed_grains(std::vector<Moments>& moments, const std::vector<std::uint32_t>& label,
                         const std::vector<std::int64_t>& grain) {
  std::vector<std::pair<std::uint32_t, std::int64_t>> votes;
  for (std::size_t k = 0; k < label.size(); ++k)
    if (label[k] != no_fragment && moments[label[k]].mixed && grain[k] >= 0)
      votes.emplace_back(label[k], grain[k]);
  std::sort(votes.begin(), votes.end());
  std::size_t best_count = 0;
  for (std::size_t a = 0; a < votes.size();) {
    std::size_t b = a;
    while (b < votes.size() && votes[b] == votes[a]) ++b;
    Moments& m = moments[votes[a].first];
    if (a == 0 || votes[a - 1].first != votes[a].first) best_count = 0;
    if (b - a > best_count) {
      best_count = b - a;
      m.grain = votes[a].second;
    }
    a = b;
  }
}

}  // namespace

FragmentSet find_fragments(const Snapshot& s, const BreakGrains* breaks) {
  const auto& p = s.particles;
  const auto& b = s.bonds;
  const std::size_t n = p.size();
  FragmentSet out;
  const ParticleIndex index(p.id, s.step);
  assign_large(out.grain_of_particle, n, std::int64_t(-1));

  OffsetUnionFind sets{std::uint32_t(n)};
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto [i, j] = bond_ends(index, s, k);
    // Bonds to plate particles (bonded rough plates) join no fragment.
    if (p.role[std::size_t(i)] != Role::gouge || p.role[std::size_t(j)] != Role::gouge) continue;
    ++out.intact_bonds;
    out.grain_of_particle[std::size_t(i)] = b.grain[k];
    out.grain_of_particle[std::size_t(j)] = b.grain[k];
    const Vec3 d = minimum_image(s.box, p.position_m[std::size_t(i)], p.position_m[std::size_t(j)]);
    sets.join(std::uint32_t(i), std::uint32_t(j), d);
  }
  if (breaks && !breaks->empty())
    for (std::size_t k = 0; k < n; ++k)
      if (out.grain_of_particle[k] < 0 && p.role[k] == Role::gouge)
        out.grain_of_particle[k] = breaks->find(p.id[k]);

  // Labels in order of each fragment's first particle; the moments about its root.
  std::vector<std::uint32_t> label_of_root;
  assign_large(label_of_root, n, no_fragment);
  assign_large(out.fragment_of_particle, n, no_fragment);
  std::vector<Moments> moments;
  for (std::size_t k = 0; k < n; ++k) {
    if (p.role[k] != Role::gouge) continue;
    Vec3 r;
    const std::uint32_t root = sets.find(std::uint32_t(k), r);
    std::uint32_t& l = label_of_root[root];
    if (l == no_fragment) {
      l = std::uint32_t(moments.size());
      Moments m;
      m.root = root;
      m.first_id = p.id[k];
      m.grain = out.grain_of_particle[k];
      moments.push_back(m);
    }
    out.fragment_of_particle[k] = l;
    Moments& m = moments[l];
    const double v = sphere_volume(p.radius_m[k]);
    const std::int64_t g = out.grain_of_particle[k];
    if (g >= 0 && g != m.grain) {
      if (m.grain >= 0) m.mixed = true;
      else m.grain = g;
    }
    ++m.particles;
    m.volume += v;
    m.first += v * r;
    m.second[0] += v * r.x * r.x;
    m.second[1] += v * r.y * r.y;
    m.second[2] += v * r.z * r.z;
    m.second[3] += v * r.x * r.y;
    m.second[4] += v * r.x * r.z;
    m.second[5] += v * r.y * r.z;
  }
  if (std::any_of(moments.begin(), moments.end(), [](const Moments& m) { return m.mixed; }))
    settle_mixed_grains(moments, out.fragment_of_particle, out.grain_of_particle);

  std::vector<Fragment> by_label(moments.size());
  for (std::size_t l = 0; l < moments.size(); ++l) {
    const Moments& m = moments[l];
    Fragment& f = by_label[l];
    f.particles = m.particles;
    f.volume_m3 = m.volume;
    f.diameter_m = 2.0 * std::cbrt(3.0 * m.volume / (4.0 * std::numbers::pi));
    f.grain = m.grain;
    f.first_id = m.first_id;
    const Vec3 c = m.volume > 0 ? m.first / m.volume : Vec3{};
    Vec3 centre = p.position_m[m.root] + c;
    for (int d = 0; d < 3; ++d)
      if (s.box.periodic[d]) {
        const double L = s.box.hi[d] - s.box.lo[d];
        centre[d] -= L * std::floor((centre[d] - s.box.lo[d]) / L);
      }
    f.centre_m = centre;
    if (m.particles > 1 && m.volume > 0) {
      const auto& q = m.second;
      const double V = m.volume;
      Matrix3 t{};
      t[0][0] = q[0] / V - c.x * c.x;
      t[1][1] = q[1] / V - c.y * c.y;
      t[2][2] = q[2] / V - c.z * c.z;
      t[0][1] = t[1][0] = q[3] / V - c.x * c.y;
      t[0][2] = t[2][0] = q[4] / V - c.x * c.z;
      t[1][2] = t[2][1] = q[5] / V - c.y * c.z;
      const SymmetricEigen e = symmetric_eigen(t);
      for (int k = 0; k < 3; ++k) f.gyration_m2[k] = std::max(e.values[k], 0.0);
    }
  }

  // Largest first; a stable sort keeps equal volumes in the order of their first particles.
  std::vector<std::uint32_t> order(by_label.size());
  for (std::uint32_t l = 0; l < order.size(); ++l) order[l] = l;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return by_label[a].volume_m3 > by_label[b].volume_m3;
  });
  std::vector<std::uint32_t> rank(order.size());
  out.fragments.reserve(order.size());
  for (std::uint32_t r = 0; r < order.size(); ++r) {
    rank[order[r]] = r;
    out.fragments.push_back(by_label[order[r]]);
  }
  for (auto& f : out.fragment_of_particle)
    if (f != no_fragment) f = rank[f];
  return out;
}

}  // namespace gouge::analysis
