// Force networks of breakable grains at the particle level with bonds and at the fragment level:
// hand-built aggregates with known edge forces and known spanning, the unbonded identity
// (fragments = particles), and F_c against a brute-force search on a broken bonded lattice.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "analysis/bond_edges.h"
#include "analysis/fragment_network.h"
#include "analysis/network_level.h"
#include "bonded_lattice.h"
#include "core/error.h"
#include "network_builder.h"

namespace gouge::analysis {
namespace {

using testing::NetworkBuilder;

void bond(Snapshot& s, std::int64_t i, std::int64_t j, Vec3 force_on_i = {}) {
  s.bonds.id_i.push_back(i);
  s.bonds.id_j.push_back(j);
  s.bonds.grain.push_back(0);
  s.bonds.force_on_i_n.push_back(force_on_i);
}

double magnitude(const Snapshot& s, std::size_t k) {
  return norm(s.contacts.force_normal_n[k] + s.contacts.force_tangential_n[k]);
}

// Two bonded pairs X = {x0, x1} and Y = {y0, y1} side by side along y, x0 and y0 touching at
// the bottom, x1 and y1 at the top.
struct TwoPairs {
  NetworkBuilder b{{10, 10, 3}};
  std::int64_t x0 = b.particle({5, 4.5, 1}), x1 = b.particle({5, 4.5, 2});
  std::int64_t y0 = b.particle({5, 5.5, 1}), y1 = b.particle({5, 5.5, 2});
  TwoPairs() {
    bond(b.snapshot, x0, x1);
    bond(b.snapshot, y0, y1);
  }
};

TEST(FragmentNetwork, EdgeForceIsTheSumOfParallelContacts) {
  TwoPairs t;
  t.b.contact(t.x0, t.y0, 3.0, {0, -1, 0});  // on x0, from y0: pushes X in -y
  t.b.contact(t.y1, t.x1, 5.0, {0, 1, 0});   // on y1 (named first): on x1 it is 5 in -y
  const FragmentNetwork n = fragment_network(t.b.snapshot, find_fragments(t.b.snapshot));
  ASSERT_EQ(n.snapshot.particles.size(), 2u);
  ASSERT_EQ(n.snapshot.contacts.size(), 1u);
  EXPECT_EQ(n.internal_contacts, 0u);
  EXPECT_EQ(n.summed_contacts, 2u);
  EXPECT_DOUBLE_EQ(magnitude(n.snapshot, 0), 8.0);
  // Acting on the fragment named id_i, with the normal and tangential parts summed apart.
  const bool x_first = n.snapshot.contacts.id_i[0] == t.x0;
  const Vec3 on_i = n.snapshot.contacts.force_normal_n[0] + n.snapshot.contacts.force_tangential_n[0];
  EXPECT_NEAR(on_i.y, x_first ? -8.0 : 8.0, 1e-12);
  EXPECT_NEAR(norm(n.snapshot.contacts.force_normal_n[0]), 0.75 * 8.0, 1e-12);
  // The fragment nodes sit at the pairs' centres with their equivalent spheres' radii.
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(n.snapshot.particles.position_m[k].z, 1.5, 1e-12);
    EXPECT_NEAR(n.snapshot.particles.radius_m[k], 0.5 * std::cbrt(2.0), 1e-12);
  }
}

TEST(FragmentNetwork, EdgeForceIsTheResultantOfOpposedContacts) {
  TwoPairs t;
  t.b.contact(t.x0, t.y0, 3.0, {1, 0, 0});  // on X: +3 x
  t.b.contact(t.x1, t.y1, 5.0, {-1, 0, 0}); // on X: -5 x
  const FragmentNetwork n = fragment_network(t.b.snapshot, find_fragments(t.b.snapshot));
  ASSERT_EQ(n.snapshot.contacts.size(), 1u);
  EXPECT_DOUBLE_EQ(magnitude(n.snapshot, 0), 2.0);
}

TEST(FragmentNetwork, ContactsInsideAFragmentAreNoEdge) {
  TwoPairs t;
  bond(t.b.snapshot, t.x1, t.y1);  // one fragment of four
  t.b.contact(t.x0, t.y0, 3.0);    // inside it now
  const FragmentNetwork n = fragment_network(t.b.snapshot, find_fragments(t.b.snapshot));
  EXPECT_EQ(n.snapshot.particles.size(), 1u);
  EXPECT_EQ(n.snapshot.contacts.size(), 0u);
  EXPECT_EQ(n.internal_contacts, 1u);
}

// One bonded pair between the walls: x0 touches the bottom, x1 the top, no contact between
// particles. Only through the bond (particles) or as one fragment (fragments) does it span.
TEST(FragmentNetwork, SpansAsAFragmentButNotByContacts) {
  NetworkBuilder b{{10, 10, 3}};
  const auto x0 = b.particle({5, 5, 1}), x1 = b.particle({5, 5, 2});
  bond(b.snapshot, x0, x1, {0.3, 0, 4.0});  // |F| = 4.0112, axial part 4
  b.contact(x0, wall_id::bottom, 10.0);
  b.contact(x1, wall_id::top, 7.0);
  const Snapshot& s = b.snapshot;
  const auto contacts = analyze_network_level(s, NetworkLevel::contacts, {});
  EXPECT_FALSE(contacts.analysis.sweep.percolates());
  EXPECT_EQ(contacts.K_plus_1_particles, 0u);

  const auto fragments = analyze_network_level(s, NetworkLevel::fragments, {});
  ASSERT_TRUE(fragments.analysis.sweep.percolates());
  EXPECT_DOUBLE_EQ(fragments.analysis.sweep.F_c, 7.0);
  EXPECT_EQ(fragments.analysis.sweep.K_plus_1(), 1u);
  EXPECT_EQ(fragments.K_plus_1_particles, 2u);
  EXPECT_EQ(fragments.analysis.graph.n_top, 1u);
  EXPECT_EQ(fragments.analysis.graph.n_bottom, 1u);
  EXPECT_DOUBLE_EQ(fragments.analysis.forces.F_mean, 8.5);

  const auto particles = analyze_network_level(s, NetworkLevel::particles, {});
  ASSERT_TRUE(particles.analysis.sweep.percolates());
  EXPECT_EQ(particles.bond_edges, 1u);
  EXPECT_NEAR(particles.analysis.sweep.F_c, std::hypot(0.3, 4.0), 1e-12);
  EXPECT_EQ(particles.analysis.sweep.K_plus_1(), 2u);
  EXPECT_NEAR(particles.analysis.forces.F_max, 10.0, 1e-12);
  EXPECT_NEAR(particles.analysis.forces.F_mean, (10.0 + 7.0 + std::hypot(0.3, 4.0)) / 3, 1e-12);
  AnalysisOptions normal;
  normal.force = ForceMeasure::normal;  // a bond's axial load; the contacts' normal parts
  const auto axial = analyze_network_level(s, NetworkLevel::particles, normal);
  EXPECT_NEAR(axial.analysis.sweep.F_c, 4.0, 1e-12);
}

// X = {x0, x1} on the bottom, Y = {y0, y1} under the top; two contacts between them pull X in
// opposite directions: by contacts each carries a spanning path (F_c = 5, the stronger); between
// the fragments only their resultant (1) does.
TEST(FragmentNetwork, SpansByContactsAtAThresholdWhereFragmentsDoNot) {
  NetworkBuilder b{{10, 10, 4}};
  const auto x0 = b.particle({5, 5, 1}), x1 = b.particle({6, 5, 1});
  const auto y0 = b.particle({5, 5, 2}), y1 = b.particle({6, 5, 2});
  bond(b.snapshot, x0, x1);
  bond(b.snapshot, y0, y1);
  b.contact(x0, wall_id::bottom, 10.0);
  b.contact(x1, wall_id::bottom, 10.0);
  b.contact(y0, wall_id::top, 10.0);
  b.contact(y1, wall_id::top, 10.0);
  b.contact(x0, y0, 5.0, {1, 0, 0});
  b.contact(x1, y1, 4.0, {-1, 0, 0});
  const auto contacts = analyze_network_level(b.snapshot, NetworkLevel::contacts, {});
  const auto fragments = analyze_network_level(b.snapshot, NetworkLevel::fragments, {});
  EXPECT_DOUBLE_EQ(contacts.analysis.sweep.F_c, 5.0);
  EXPECT_DOUBLE_EQ(fragments.analysis.sweep.F_c, 1.0);
  EXPECT_EQ(contacts.analysis.sweep.at(2.0).spanning_clusters, 2u);  // x0-y0 and x1-y1
  EXPECT_EQ(fragments.analysis.sweep.at(2.0).spanning_clusters, 0u);
  // Each fragment meets its wall once (the two contacts of a fragment with one wall summed).
  EXPECT_EQ(fragments.analysis.graph.n_bottom, 1u);
  EXPECT_EQ(fragments.analysis.graph.n_top, 1u);
  EXPECT_EQ(fragments.K_plus_1_particles, 4u);
}

// A plate is made of particles: a fragment meets each plate particle it touches once.
TEST(FragmentNetwork, PlateParticlesStayBodiesOfTheirOwn) {
  NetworkBuilder b{{10, 10, 4}};
  const auto x0 = b.particle({5, 5, 1}), x1 = b.particle({6, 5, 1});
  const auto p0 = b.particle({5, 5, 0}, Role::bottom), p1 = b.particle({6, 5, 0}, Role::bottom);
  bond(b.snapshot, x0, x1);
  b.contact(x0, p0, 2.0);
  b.contact(p1, x1, 3.0);  // the plate particle named first
  b.contact(x1, p0, 4.0);
  const FragmentNetwork n = fragment_network(b.snapshot, find_fragments(b.snapshot));
  ASSERT_EQ(n.snapshot.contacts.size(), 2u);
  ASSERT_EQ(n.snapshot.particles.size(), 3u);
  EXPECT_EQ(n.snapshot.particles.role[1], Role::bottom);
  std::map<std::int64_t, double> by_plate;
  for (std::size_t k = 0; k < 2; ++k) by_plate[n.snapshot.contacts.id_j[k]] = magnitude(n.snapshot, k);
  // p0: 2 along -z on x0 and 4 towards p0 on x1, (-1, 0, -1) / sqrt 2.
  EXPECT_NEAR(by_plate.at(p0), norm(Vec3{0, 0, -2.0} + 4.0 * Vec3{-1, 0, -1} / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(by_plate.at(p1), 3.0, 1e-12);
}

// Monolithic grains: a fragment is a particle, and every measure at the fragment level and at
// the particle level with (no) bonds is the contacts' own.
Snapshot unbonded_lattice(std::uint32_t L, std::uint64_t seed) {
  Snapshot s = testing::bonded_lattice(L, 2, 0.0, seed);  // no bond survives
  auto& p = s.particles;
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < L * L; ++k) {  // a top plate of particles above the top layer
    p.id.push_back(std::int64_t(n + k));
    p.radius_m.push_back(0.5);
    p.position_m.push_back(p.position_m[n - L * L + k] + Vec3{0, 0, 1});
    p.role.push_back(Role::top);
  }
  s.box.hi.z += 1.0;
  std::mt19937_64 rng(seed);
  std::exponential_distribution<double> force(1.0);
  std::uniform_real_distribution<double> tilt(-0.5, 0.5);
  auto& c = s.contacts;
  const auto add = [&](std::size_t i, std::int64_t j, Vec3 branch) {
    const Vec3 direction = branch / norm(branch) + Vec3{tilt(rng), tilt(rng), tilt(rng)};
    const Vec3 f = force(rng) * direction / norm(direction);
    c.id_i.push_back(p.id[i]);
    c.id_j.push_back(j);
    c.force_normal_n.push_back(0.8 * f);
    c.force_tangential_n.push_back(0.2 * f);
    c.branch_m.push_back(branch);
    c.contact_point_m.push_back(p.position_m[i] + 0.5 * branch);
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n + L * L; ++j) {
      const Vec3 d = minimum_image(s.box, p.position_m[i], p.position_m[j]);
      if (norm(d) < 1.01) add(i, p.id[j], d);
    }
  for (std::size_t i = 0; i < L * L; ++i) add(i, wall_id::bottom, {0, 0, -1});
  return s;
}

void expect_same_measures(const SnapshotAnalysis& x, const SnapshotAnalysis& y) {
  EXPECT_EQ(x.graph.n_nodes, y.graph.n_nodes);
  EXPECT_EQ(x.forces.n, y.forces.n);
  EXPECT_EQ(x.graph.n_edges, y.graph.n_edges);
  EXPECT_EQ(x.graph.n_top, y.graph.n_top);
  EXPECT_EQ(x.graph.n_bottom, y.graph.n_bottom);
  EXPECT_DOUBLE_EQ(x.forces.F_max, y.forces.F_max);
  EXPECT_NEAR(x.forces.F_mean, y.forces.F_mean, 1e-12 * x.forces.F_mean);
  EXPECT_DOUBLE_EQ(x.forces.F_median, y.forces.F_median);
  ASSERT_TRUE(x.sweep.percolates());
  EXPECT_DOUBLE_EQ(x.sweep.F_c, y.sweep.F_c);
  EXPECT_EQ(x.sweep.spanning_sizes_at_F_c, y.sweep.spanning_sizes_at_F_c);
  EXPECT_EQ(x.sweep.network_contacts_at_F_c, y.sweep.network_contacts_at_F_c);
  ASSERT_EQ(x.sweep.curve.size(), y.sweep.curve.size());
  for (std::size_t k = 0; k < x.sweep.curve.size(); ++k) {
    EXPECT_DOUBLE_EQ(x.sweep.curve[k].F_t, y.sweep.curve[k].F_t);
    EXPECT_EQ(x.sweep.curve[k].spanning_particles, y.sweep.curve[k].spanning_particles);
    EXPECT_EQ(x.sweep.curve[k].largest_cluster_size, y.sweep.curve[k].largest_cluster_size);
  }
  ASSERT_EQ(x.thresholds.size(), y.thresholds.size());
  for (std::size_t t = 0; t < x.thresholds.size(); ++t) {
    const auto& a = x.thresholds[t];
    const auto& b = y.thresholds[t];
    EXPECT_EQ(a.clusters.spanning_clusters, b.clusters.spanning_clusters);
    ASSERT_EQ(a.clusters.clusters.size(), b.clusters.clusters.size());
    for (std::size_t k = 0; k < a.clusters.clusters.size(); ++k) {
      EXPECT_EQ(a.clusters.clusters[k].size, b.clusters.clusters[k].size);
      EXPECT_EQ(a.clusters.clusters[k].contacts, b.clusters.clusters[k].contacts);
    }
    ASSERT_EQ(a.spanning_geometry.size(), b.spanning_geometry.size());
    for (std::size_t k = 0; k < a.spanning_geometry.size(); ++k)
      for (int e = 0; e < 3; ++e)
        EXPECT_NEAR(a.spanning_geometry[k].gyration_m2[e], b.spanning_geometry[k].gyration_m2[e], 1e-9);
  }
  EXPECT_NEAR(x.orientation.fabric_strong.angle_deg, y.orientation.fabric_strong.angle_deg, 1e-9);
}

TEST(FragmentNetwork, UnbondedSnapshotIsTheSameAtEveryLevel) {
  const Snapshot s = unbonded_lattice(6, 3);
  AnalysisOptions options;
  options.thresholds = with_F_c_first({parse_threshold("0.5Fc"), parse_threshold("0.2Fc")});
  const auto contacts = analyze_network_level(s, NetworkLevel::contacts, options);
  const auto fragments = analyze_network_level(s, NetworkLevel::fragments, options);
  const auto particles = analyze_network_level(s, NetworkLevel::particles, options);
  EXPECT_EQ(fragments.internal_contacts, 0u);
  EXPECT_EQ(particles.bond_edges, 0u);
  expect_same_measures(contacts.analysis, fragments.analysis);
  expect_same_measures(contacts.analysis, particles.analysis);
  EXPECT_EQ(fragments.K_plus_1_particles, contacts.analysis.sweep.K_plus_1());
}

// Brute force: the resultant of every pair of fragments by a map, then F_c as the largest
// force at which a breadth-first search over the edges at least that strong joins the walls.
double brute_force_fragment_F_c(const Snapshot& s) {
  const FragmentSet set = find_fragments(s);
  std::map<std::int64_t, std::size_t> index_of;
  for (std::size_t k = 0; k < s.particles.size(); ++k) index_of[s.particles.id[k]] = k;
  const auto body = [&](std::int64_t id) -> std::int64_t {  // fragment, or -1 bottom, -2 top
    return id < 0 ? id : std::int64_t(set.fragment_of_particle[index_of.at(id)]);
  };
  std::map<std::pair<std::int64_t, std::int64_t>, Vec3> resultant;
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    std::int64_t a = body(s.contacts.id_i[k]), b = body(s.contacts.id_j[k]);
    Vec3 f = s.contacts.force_normal_n[k] + s.contacts.force_tangential_n[k];
    if (a == b) continue;
    if (a < b) {
      std::swap(a, b);
      f = -f;
    }
    resultant[{a, b}] += f;
  }
  std::vector<double> levels;
  for (const auto& [key, f] : resultant) levels.push_back(norm(f));
  std::sort(levels.rbegin(), levels.rend());
  for (double F_t : levels) {
    std::vector<std::vector<std::int64_t>> next(set.fragments.size());
    std::vector<char> bottom(set.fragments.size()), top(set.fragments.size());
    for (const auto& [key, f] : resultant) {
      if (norm(f) < F_t) continue;
      const auto [a, b] = key;
      if (b == -1) bottom[std::size_t(a)] = 1;
      else if (b == -2) top[std::size_t(a)] = 1;
      else {
        next[std::size_t(a)].push_back(b);
        next[std::size_t(b)].push_back(a);
      }
    }
    std::vector<char> seen(set.fragments.size());
    for (std::size_t start = 0; start < set.fragments.size(); ++start) {
      if (seen[start] || !bottom[start]) continue;
      std::vector<std::int64_t> queue{std::int64_t(start)};
      seen[start] = 1;
      for (std::size_t h = 0; h < queue.size(); ++h) {
        if (top[std::size_t(queue[h])]) return F_t;
        for (std::int64_t v : next[std::size_t(queue[h])])
          if (!seen[std::size_t(v)]) {
            seen[std::size_t(v)] = 1;
            queue.push_back(v);
          }
      }
    }
  }
  return NAN;
}

TEST(FragmentNetwork, FcMatchesBruteForceOnABrokenLattice) {
  for (double intact : {0.3, 0.6, 0.9}) {
    Snapshot s = testing::bonded_lattice(6, 3, intact, 11);
    // Contacts between lattice neighbours that are not bonded (the engine keeps no contact
    // between bonded particles), the walls under the bottom layer and over the top one.
    std::set<std::pair<std::int64_t, std::int64_t>> bonded;
    for (std::size_t k = 0; k < s.bonds.size(); ++k) bonded.insert({s.bonds.id_i[k], s.bonds.id_j[k]});
    std::mt19937_64 rng(5);
    std::exponential_distribution<double> force(1.0);
    std::uniform_real_distribution<double> tilt(-1.0, 1.0);
    const auto& p = s.particles;
    auto& c = s.contacts;
    const auto add = [&](std::size_t i, std::int64_t j, Vec3 branch) {
      const Vec3 direction = branch + Vec3{tilt(rng), tilt(rng), tilt(rng)};
      c.id_i.push_back(p.id[i]);
      c.id_j.push_back(j);
      c.force_normal_n.push_back(force(rng) * direction / norm(direction));
      c.force_tangential_n.push_back({});
      c.branch_m.push_back(branch);
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const Vec3 d = minimum_image(s.box, p.position_m[i], p.position_m[j]);
        if (norm(d) < 1.01 && !bonded.count({std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j])}))
          add(i, p.id[j], d);
      }
      if (p.position_m[i].z < 1) add(i, wall_id::bottom, {0, 0, -1});
      if (p.position_m[i].z > s.box.hi.z - 1) add(i, wall_id::top, {0, 0, 1});
    }
    const auto fragments = analyze_network_level(s, NetworkLevel::fragments, {});
    const double expected = brute_force_fragment_F_c(s);
    ASSERT_FALSE(std::isnan(expected)) << intact;
    EXPECT_NEAR(fragments.analysis.sweep.F_c, expected, 1e-12 * expected) << intact;
  }
}

TEST(BondEdges, BondsWithoutForcesAreAClearError) {
  NetworkBuilder b;
  const auto x0 = b.particle({5, 5, 1}), x1 = b.particle({5, 5, 2});
  bond(b.snapshot, x0, x1);
  b.snapshot.bonds.force_on_i_n.clear();
  try {
    with_bonds_as_contacts(b.snapshot);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bonds/force_on_i"), std::string::npos) << e.what();
  }
  // Bonds read from another code's files: present, but their forces are NaN.
  b.snapshot.bonds.force_on_i_n.assign(1, Vec3{NAN, NAN, NAN});
  try {
    with_bonds_as_contacts(b.snapshot);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("has no force"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_network_level("grains"), Error);
  EXPECT_EQ(parse_network_level("fragments"), NetworkLevel::fragments);
}

}  // namespace
}  // namespace gouge::analysis
