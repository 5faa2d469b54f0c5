#include "model/aggregate_grains.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "core/error.h"

namespace gouge {

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Uniform in [0, 1) from a 64-bit generator, the same on every platform.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A rotation uniform over SO(3): a unit quaternion from a point uniform in the 4-ball (rejection),
// normalised. Only +, -, *, / and sqrt: the same bits on every platform.
std::array<Vec3, 3> random_rotation(std::mt19937_64& rng) {
  double q[4];
  double n2 = 0.0;
  do {
    for (double& c : q) c = 2.0 * uniform01(rng) - 1.0;
    n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  } while (n2 > 1.0 || n2 < 1e-6);
  const double s = 1.0 / std::sqrt(n2);
  const double w = q[0] * s, x = q[1] * s, y = q[2] * s, z = q[3] * s;
  return {Vec3{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          Vec3{2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          Vec3{2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
}

// x minus y, by the minimum image along x when period_x > 0.
Vec3 separation(const Vec3& x, const Vec3& y, double period_x) {
  Vec3 d = x - y;
  if (period_x > 0.0) d.x -= period_x * std::round(d.x / period_x);
  return d;
}

double wrap(double x, double period) { return x - period * std::floor(x / period); }

// A uniform grid of cells over a box, the items of each cell contiguous (counting sort, stable:
// the items of a cell in index order). x may be periodic.
class CellGrid {
 public:
  CellGrid(const Vec3& lo, const std::array<int, 3>& n, const Vec3& width, double period_x)
      : m_lo(lo), m_n(n), m_width(width), m_period_x(period_x) {}

  template <class Position>
  void fill(std::size_t count, Position&& position) {
    m_cell_of.resize(count);
    m_start.assign(cell_count() + 1, 0);
    for (std::size_t i = 0; i < count; ++i) {
      m_cell_of[i] = linear(cell_of(position(i)));
      ++m_start[m_cell_of[i] + 1];
    }
    for (std::size_t c = 0; c < cell_count(); ++c) m_start[c + 1] += m_start[c];
    m_items.resize(count);
    std::vector<std::size_t> next(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = 0; i < count; ++i) m_items[next[m_cell_of[i]]++] = i;
  }

  std::array<int, 3> cell_of(const Vec3& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      double x = p[k];
      if (k == 0 && m_period_x > 0.0) x = wrap(x, m_period_x);
      c[k] = static_cast<int>(std::floor((x - m_lo[k]) / m_width[k]));
      c[k] = std::clamp(c[k], 0, m_n[k] - 1);
    }
    return c;
  }
  std::size_t linear(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[2]) * m_n[1] + c[1]) * m_n[0] + c[0];
  }
  std::array<int, 3> coords(std::size_t cell) const {
    const auto n0 = static_cast<std::size_t>(m_n[0]), n1 = static_cast<std::size_t>(m_n[1]);
    return {static_cast<int>(cell % n0), static_cast<int>(cell / n0 % n1),
            static_cast<int>(cell / (n0 * n1))};
  }
  bool empty(std::size_t cell) const { return m_start[cell] == m_start[cell + 1]; }
  std::size_t cell_count() const {
    return static_cast<std::size_t>(m_n[0]) * m_n[1] * m_n[2];
  }
  // The cell at offset d from c, or false when it lies outside (x wraps when periodic).
  bool neighbour(const std::array<int, 3>& c, const std::array<int, 3>& d,
                 std::size_t& cell) const {
    std::array<int, 3> e{};
    for (int k = 0; k < 3; ++k) {
      e[k] = c[k] + d[k];
      if (k == 0 && m_period_x > 0.0) e[k] = ((e[k] % m_n[0]) + m_n[0]) % m_n[0];
      else if (e[k] < 0 || e[k] >= m_n[k]) return false;
    }
    cell = linear(e);
    return true;
  }
  template <class Visit>
  void for_each_in(std::size_t cell, Visit&& visit) const {
    for (std::size_t s = m_start[cell]; s < m_start[cell + 1]; ++s) visit(m_items[s]);
  }
  const std::array<int, 3>& n() const { return m_n; }
  const Vec3& width() const { return m_width; }

 private:
  Vec3 m_lo;
  std::array<int, 3> m_n;
  Vec3 m_width;
  double m_period_x;
  std::vector<std::size_t> m_cell_of, m_start, m_items;
};

// The bonded pairs (i < j, gap <= tolerance, keep(i, j)) of the items first..first+count-1,
// appended to `bonds` sorted, by a cell list whose cells are at least `reach` wide (reach >= the
// largest r_i + r_j + tolerance). The box [lo, lo + length] holds every position (x wrapped into
// [0, period_x) when periodic).
template <class Keep>
void find_bonds(const std::vector<Vec3>& position, const std::vector<double>& radius,
                std::size_t first, std::size_t count, const Vec3& lo, const Vec3& length,
                double reach, double period_x, double tolerance, Keep&& keep,
                std::vector<std::pair<std::int32_t, std::int32_t>>& bonds) {
  if (count < 2) return;
  std::array<int, 3> n{};
  Vec3 width;
  // At most a few cells a particle (a box much larger than its particles: coarser cells).
  double cell = reach;
  for (;;) {
    for (int k = 0; k < 3; ++k) {
      n[k] = std::max(1, static_cast<int>(std::min(1e6, std::floor(length[k] / cell))));
      width[k] = n[k] > 1 ? length[k] / n[k] : std::max(length[k], reach);
    }
    const double cells = static_cast<double>(n[0]) * n[1] * n[2];
    if (cells <= 4.0 * static_cast<double>(count) + 64.0) break;
    cell *= 1.26;
  }
  CellGrid grid(lo, n, width, period_x);
  grid.fill(count, [&](std::size_t i) { return position[first + i]; });
  const std::size_t begin = bonds.size();
  // Fewer than 3 cells across a periodic x: neighbour cells repeat, so the whole stencil,
  // distinct cells, pairs by a < b. Otherwise the half stencil: the own cell (a < b) and the 13
  // offsets after it (every pair of cells once).
  const bool repeats = period_x > 0.0 && n[0] < 3;
  const double reach2 = reach * reach * (1.0 + 1e-9);  // no bonded pair is further
  std::array<std::size_t, 27> stencil{};
  for (std::size_t cell = 0; cell < grid.cell_count(); ++cell) {
    if (grid.empty(cell)) continue;
    const auto c = grid.coords(cell);
    int cells = 0;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const bool own = dx == 0 && dy == 0 && dz == 0;
          const bool after = dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)));
          if (!repeats && !own && !after) continue;
          std::size_t other = 0;
          if (!grid.neighbour(c, {dx, dy, dz}, other)) continue;
          if (repeats && std::find(stencil.begin(), stencil.begin() + cells, other) !=
                             stencil.begin() + cells)
            continue;
          stencil[cells++] = other;
        }
    grid.for_each_in(cell, [&](std::size_t a) {
      const std::size_t i = first + a;
      for (int s = 0; s < cells; ++s) {
        const bool ordered = repeats || stencil[s] == cell;
        grid.for_each_in(stencil[s], [&](std::size_t b) {
          if (ordered && b <= a) return;
          const std::size_t j = first + b;
          const double d2 = norm2(separation(position[i], position[j], period_x));
          if (d2 > reach2) return;
          const double gap = std::sqrt(d2) - radius[i] - radius[j];
          if (gap <= tolerance && keep(i, j))
            bonds.emplace_back(static_cast<std::int32_t>(std::min(i, j)),
                               static_cast<std::int32_t>(std::max(i, j)));
        });
      }
    });
  }
  std::sort(bonds.begin() + static_cast<std::ptrdiff_t>(begin), bonds.end());
}

void check_int32(std::size_t count, const char* what) {
  if (count > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error(std::string("aggregate grains: ") + what + " " + std::to_string(count) +
                " exceed what an int32 index holds");
}

}  // namespace

AggregateFill fill_spherical_grains(const std::vector<Vec3>& grain_centre_m,
                                    const std::vector<double>& grain_radius_m,
                                    const AggregateOptions& options) {
  const double dp = options.particle_diameter_m;
  const double spread = options.diameter_spread;
  if (!(dp > 0.0) || !std::isfinite(dp))
    throw Error("aggregate grains: particle_diameter_m must be > 0, got " + std::to_string(dp));
  if (!(spread >= 0.0 && spread < 1.0))
    throw Error("aggregate grains: diameter_spread must lie in [0, 1), got " +
                std::to_string(spread));
  if (!(options.bond_gap_fraction >= 0.0) || !std::isfinite(options.bond_gap_fraction))
    throw Error("aggregate grains: bond_gap_fraction must be >= 0, got " +
                std::to_string(options.bond_gap_fraction));
  if (grain_centre_m.size() != grain_radius_m.size())
    throw Error("aggregate grains: " + std::to_string(grain_centre_m.size()) + " centres but " +
                std::to_string(grain_radius_m.size()) + " radii");
  check_int32(grain_centre_m.size(), "grains");

  const double a = dp * std::numbers::sqrt2;  // the cubic cell: nearest neighbours at d_p
  constexpr double kBasis[4][3] = {{0, 0, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}, {0.5, 0.5, 0}};
  const double tolerance = options.bond_gap_fraction * dp;
  const double reach = dp + tolerance;  // the largest bonded centre distance

  AggregateFill fill;
  std::vector<double> draw;
  for (std::size_t g = 0; g < grain_centre_m.size(); ++g) {
    const Vec3& c = grain_centre_m[g];
    const double R = grain_radius_m[g];
    if (!(R >= 0.0) || !std::isfinite(R) || !std::isfinite(c.x) || !std::isfinite(c.y) ||
        !std::isfinite(c.z))
      throw Error("aggregate grains: grain " + std::to_string(g) +
                  " has a bad centre or radius (radius " + std::to_string(R) + ")");
    std::mt19937_64 rng(splitmix64(options.seed ^ splitmix64(g)));
    const auto Q = random_rotation(rng);
    const Vec3 offset{a * uniform01(rng), a * uniform01(rng), a * uniform01(rng)};
    const double r_eff = R - 0.5 * dp;
    const std::size_t first = fill.size();
    if (r_eff >= 0.0) {
      // Positions are rounded to a few ulp of the coordinates: shrink by that much more.
      const double magnitude = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)}) + R;
      const double margin = 32.0 * kEpsilon * magnitude;
      const int n = static_cast<int>(std::ceil(r_eff / a)) + 1;
      for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
          for (int k = -n; k <= n; ++k)
            for (const auto& b : kBasis) {
              const Vec3 s{offset.x + a * (i + b[0]), offset.y + a * (j + b[1]),
                           offset.z + a * (k + b[2])};
              if (norm2(s) > r_eff * r_eff) continue;
              const double shrink = 1.0 - 0.5 * spread * uniform01(rng);
              const double r = 0.5 * dp * shrink * (1.0 - 1e-12) - margin;
              if (!(r > 0.0))
                throw Error("aggregate grains: grain " + std::to_string(g) +
                            " lies too far from the origin for particles of diameter " +
                            std::to_string(dp));
              fill.position_m.push_back(c + Vec3{dot(Q[0], s), dot(Q[1], s), dot(Q[2], s)});
              fill.radius_m.push_back(r);
              fill.grain.push_back(static_cast<std::int32_t>(g));
            }
      check_int32(fill.size(), "particles");
    }
    const std::size_t count = fill.size() - first;
    find_bonds(fill.position_m, fill.radius_m, first, count, c - Vec3{R, R, R},
               Vec3{2 * R, 2 * R, 2 * R}, reach, 0.0, tolerance,
               [](std::size_t, std::size_t) { return true; }, fill.bonds);
  }
  return fill;
}

AggregateFill cluster_grains(const std::vector<Vec3>& position_m,
                             const std::vector<double>& radius_m,
                             const std::vector<Vec3>& seeds_m, double period_x_m,
                             double bond_gap_m) {
  if (position_m.size() != radius_m.size())
    throw Error("aggregate clusters: " + std::to_string(position_m.size()) +
                " positions but " + std::to_string(radius_m.size()) + " radii");
  if (!(bond_gap_m >= 0.0) || !std::isfinite(bond_gap_m))
    throw Error("aggregate clusters: bond_gap_m must be >= 0, got " + std::to_string(bond_gap_m));
  if (!std::isfinite(period_x_m))
    throw Error("aggregate clusters: period_x_m must be finite");
  if (!position_m.empty() && seeds_m.empty())
    throw Error("aggregate clusters: no seeds for " + std::to_string(position_m.size()) +
                " particles");
  check_int32(position_m.size(), "particles");
  check_int32(seeds_m.size(), "seeds");
  const double period = period_x_m > 0.0 ? period_x_m : 0.0;

  AggregateFill fill;
  fill.position_m = position_m;
  fill.radius_m = radius_m;
  fill.grain.resize(position_m.size());
  if (position_m.empty()) return fill;

  // The box of the seeds and the particles (x: one period when periodic).
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  double r_max = 0.0;
  auto extend = [&](const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      double x = p[k];
      if (k == 0 && period > 0.0) x = wrap(x, period);
      lo[k] = std::min(lo[k], x);
      hi[k] = std::max(hi[k], x);
    }
  };
  for (const Vec3& s : seeds_m) extend(s);
  for (const Vec3& p : position_m) extend(p);
  for (const double r : radius_m) r_max = std::max(r_max, r);
  if (period > 0.0) {
    lo.x = 0.0;
    hi.x = period;
  }
  const Vec3 length = hi - lo;

  // Nearest seed: a grid of about one seed a cell, searched in rings of growing Chebyshev
  // distance k until the best distance is below what any seed beyond ring k can reach.
  {
    const double longest = std::max({length.x, length.y, length.z});
    double volume = 1.0;
    for (int k = 0; k < 3; ++k) volume *= std::max(length[k], 1e-6 * longest);
    const double h =
        longest > 0.0 ? std::cbrt(volume / static_cast<double>(seeds_m.size())) : 1.0;
    std::array<int, 3> n{};
    Vec3 width;
    double h_min = std::numeric_limits<double>::max();
    int k_max = 0;
    for (int k = 0; k < 3; ++k) {
      n[k] = std::max(1, static_cast<int>(std::min(1024.0, std::floor(length[k] / h))));
      width[k] = n[k] > 1 ? length[k] / n[k] : std::max(length[k], 1.0);
      if (n[k] > 1) h_min = std::min(h_min, width[k]);
      k_max = std::max(k_max, (k == 0 && period > 0.0) ? n[k] / 2 : n[k] - 1);
    }
    CellGrid grid(lo, n, width, period);
    grid.fill(seeds_m.size(), [&](std::size_t i) { return seeds_m[i]; });
    // x offsets of a periodic x: one representative of each cell, the one of least |dx|.
    const int dx_lo = period > 0.0 ? -(n[0] / 2) : std::numeric_limits<int>::min() / 2;
    const int dx_hi = period > 0.0 ? dx_lo + n[0] - 1 : std::numeric_limits<int>::max() / 2;
    for (std::size_t p = 0; p < position_m.size(); ++p) {
      const Vec3& x = position_m[p];
      const auto c = grid.cell_of(x);
      double best_d2 = std::numeric_limits<double>::infinity();
      std::size_t best = 0;
      auto visit_cell = [&](int dx, int dy, int dz) {
        std::size_t cell = 0;
        if (!grid.neighbour(c, {dx, dy, dz}, cell)) return;
        grid.for_each_in(cell, [&](std::size_t s) {
          const double d2 = norm2(separation(x, seeds_m[s], period));
          if (d2 < best_d2 || (d2 == best_d2 && s < best)) {
            best_d2 = d2;
            best = s;
          }
        });
      };
      for (int k = 0; k <= k_max; ++k) {
        if (k > 0) {
          const double bound = (k - 1) * h_min * (1.0 - 1e-9);
          if (best_d2 < bound * bound) break;  // every seed of ring k or beyond is further
        }
        for (int dx = std::max(-k, dx_lo); dx <= std::min(k, dx_hi); ++dx)
          for (int dy = -k; dy <= k; ++dy) {
            if (std::abs(dx) == k || std::abs(dy) == k) {
              for (int dz = -k; dz <= k; ++dz) visit_cell(dx, dy, dz);
            } else {
              visit_cell(dx, dy, -k);
              visit_cell(dx, dy, k);
            }
          }
      }
      fill.grain[p] = static_cast<std::int32_t>(best);
    }
  }

  const double reach = 2.0 * r_max + bond_gap_m;
  find_bonds(fill.position_m, fill.radius_m, 0, position_m.size(), lo, length,
             std::max(reach, std::numeric_limits<double>::min()), period, bond_gap_m,
             [&](std::size_t i, std::size_t j) { return fill.grain[i] == fill.grain[j]; },
             fill.bonds);
  return fill;
}

AggregateStats aggregate_stats(const AggregateFill& fill,
                               const std::vector<double>& grain_radius_m) {
  AggregateStats stats;
  std::int64_t grains = static_cast<std::int64_t>(grain_radius_m.size());
  for (const std::int32_t g : fill.grain) grains = std::max<std::int64_t>(grains, g + 1);
  stats.grain_count = grains;
  if (grains > 0) {
    std::vector<std::int64_t> count(static_cast<std::size_t>(grains), 0);
    for (const std::int32_t g : fill.grain) ++count[static_cast<std::size_t>(g)];
    stats.min_per_grain = *std::min_element(count.begin(), count.end());
    stats.max_per_grain = *std::max_element(count.begin(), count.end());
    stats.particles_per_grain_mean =
        static_cast<double>(fill.size()) / static_cast<double>(grains);
  }
  if (fill.size() > 0)
    stats.bonded_coordination =
        2.0 * static_cast<double>(fill.bonds.size()) / static_cast<double>(fill.size());
  if (!grain_radius_m.empty()) {
    double particles = 0.0, spheres = 0.0;
    for (const double r : fill.radius_m) particles += r * r * r;
    for (const double r : grain_radius_m) spheres += r * r * r;
    stats.solid_fraction_in_grains = spheres > 0.0 ? particles / spheres : 0.0;
  }
  return stats;
}

}  // namespace gouge
