// Fragment lineage (analysis/fragment_lineage): each fragment's origin in the snapshot before,
// on hand-built splits with known answers, and the previous_rank column the run analysis writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "analysis/fragment_lineage.h"
#include "analysis/run_analysis.h"
#include "io/snapshot_hdf5.h"
#include "scratch_folder.h"

namespace gouge::analysis {
namespace {

namespace fs = std::filesystem;

// Gouge particles `ids` in a row along x (1 mm apart, radius 0.5 mm), joined by `bonds`, with a
// column of contacts from the bottom wall through the first particle to the top wall.
Snapshot row_of(std::int64_t step, std::initializer_list<std::int64_t> ids,
                std::initializer_list<std::pair<std::int64_t, std::int64_t>> bonds) {
  Snapshot s;
  s.step = step;
  s.box.lo = {0, 0, 0};
  s.box.hi = {0.1, 0.01, 0.01};
  double x = 0.0005;
  for (std::int64_t id : ids) {
    s.particles.id.push_back(id);
    s.particles.radius_m.push_back(0.0005);
    s.particles.position_m.push_back({x, 0.005, 0.005});
    s.particles.velocity_m_per_s.push_back({});
    s.particles.angular_velocity_rad_per_s.push_back({});
    s.particles.role.push_back(Role::gouge);
    x += 0.001;
  }
  for (const auto& [i, j] : bonds) {
    s.bonds.id_i.push_back(i);
    s.bonds.id_j.push_back(j);
    s.bonds.grain.push_back(0);
  }
  const std::size_t nb = s.bonds.size();
  s.bonds.force_on_i_n.assign(nb, {});
  for (auto* v : {&s.bonds.normal_force_n, &s.bonds.shear_force_n, &s.bonds.bending_moment_nm,
                  &s.bonds.twisting_moment_nm, &s.bonds.normal_term, &s.bonds.shear_term})
    v->assign(nb, 0.0);
  auto& c = s.contacts;
  for (std::int64_t wall : {wall_id::bottom, wall_id::top}) {
    c.id_i.push_back(*ids.begin());
    c.id_j.push_back(wall);
    c.contact_point_m.push_back({});
    c.force_normal_n.push_back({0, 0, wall == wall_id::bottom ? 1.0 : -1.0});
    c.force_tangential_n.push_back({});
    c.branch_m.push_back({0, 0, wall == wall_id::bottom ? -0.001 : 0.001});
    c.overlap_m.push_back(1e-6);
  }
  return s;
}

// The ids of fragment k of a set.
std::vector<std::int64_t> ids_of(const Snapshot& s, const FragmentSet& set, std::uint32_t k) {
  std::vector<std::int64_t> out;
  for (std::size_t p = 0; p < s.particles.size(); ++p)
    if (set.fragment_of_particle[p] == k) out.push_back(s.particles.id[p]);
  return out;
}

TEST(FragmentLineage, SplitFragmentsComeFromTheirParentAndNewParticlesFromNone) {
  // Before: A = 1-2-3-4 (rank 1), B = 5-6 (rank 2). After: 2-3 broke: {1,2} and {3,4} from A,
  // {5,6} from B; 7 was not there before.
  const Snapshot before = row_of(1000, {1, 2, 3, 4, 5, 6}, {{1, 2}, {2, 3}, {3, 4}, {5, 6}});
  const Snapshot after = row_of(2000, {1, 2, 3, 4, 5, 6, 7}, {{1, 2}, {3, 4}, {5, 6}});
  const FragmentSet a = find_fragments(before), b = find_fragments(after);
  ASSERT_EQ(a.fragments.size(), 2u);
  ASSERT_EQ(b.fragments.size(), 4u);
  ASSERT_EQ(ids_of(before, a, 0), (std::vector<std::int64_t>{1, 2, 3, 4}));
  const std::vector<std::uint32_t> origin = fragment_origins(before, a, after, b);
  ASSERT_EQ(origin.size(), 4u);
  for (std::uint32_t k = 0; k < 4; ++k) {
    const auto ids = ids_of(after, b, k);
    const std::uint32_t expected = ids == std::vector<std::int64_t>{7} ? no_fragment : ids.front() <= 4 ? 0u : 1u;
    EXPECT_EQ(origin[k], expected) << "fragment of " << ids.front();
  }
}

TEST(FragmentLineage, MostParticlesWinsAndATieGoesToTheLargerFragment) {
  // Before: A = 1-2-3 (rank 1), B = 4-5 (rank 2), C = 6 (rank 3). After (artificially rebonded):
  // {1, 4, 5} holds 2 of B and 1 of A: from B; {2, 6}: one of A, one of C: a tie, from A.
  const Snapshot before = row_of(1, {1, 2, 3, 4, 5, 6}, {{1, 2}, {2, 3}, {4, 5}});
  const Snapshot after = row_of(2, {1, 2, 3, 4, 5, 6}, {{1, 4}, {4, 5}, {2, 6}});
  const FragmentSet a = find_fragments(before), b = find_fragments(after);
  const std::vector<std::uint32_t> origin = fragment_origins(before, a, after, b);
  for (std::uint32_t k = 0; k < b.fragments.size(); ++k) {
    const auto ids = ids_of(after, b, k);
    std::vector<std::int64_t> expected;
    if (ids == std::vector<std::int64_t>{1, 4, 5}) expected = {4, 5};
    if (ids == std::vector<std::int64_t>{2, 6} || ids == std::vector<std::int64_t>{3}) expected = {1, 2, 3};
    ASSERT_FALSE(expected.empty()) << "unexpected fragment of " << ids.front();
    EXPECT_EQ(ids_of(before, a, origin[k]), expected) << "fragment of " << ids.front();
  }
}

std::vector<std::vector<std::string>> table_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(FragmentLineage, RunAnalysisWritesThePreviousRankColumn) {
  const fs::path run = testing::scratch_folder("gouge_lineage_", "run");
  fs::create_directories(run / "snapshots");
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000001000.h5",
                      row_of(1000, {1, 2, 3, 4, 5, 6}, {{1, 2}, {2, 3}, {3, 4}, {5, 6}}));
  write_snapshot_hdf5(run / "snapshots" / "snapshot_000000002000.h5",
                      row_of(2000, {1, 2, 3, 4, 5, 6}, {{1, 2}, {3, 4}, {5, 6}}));
  RunOptions options;
  options.threads = 1;
  analyze_run(run, options);
  const auto first = table_of(run / "analysis" / "fragments" / fragment_table_file_name(1000));
  const auto second = table_of(run / "analysis" / "fragments" / fragment_table_file_name(2000));
  ASSERT_EQ(first.front().back(), "previous_rank");
  ASSERT_EQ(second.front().back(), "previous_rank");
  ASSERT_EQ(first.size(), 3u);   // header + A + B
  ASSERT_EQ(second.size(), 4u);  // header + three of 2 particles
  EXPECT_EQ(first[1].back(), "");  // the first snapshot has no snapshot before
  // The three pairs (ties by snapshot order: {1,2}, {3,4}, {5,6}) come from ranks 1, 1, 2.
  const std::size_t first_id = 13;
  ASSERT_EQ(second.front()[first_id], "first_id");
  for (std::size_t r = 1; r < second.size(); ++r) {
    const std::string expected = second[r][first_id] == "5" ? "2" : "1";
    EXPECT_EQ(second[r].back(), expected) << "fragment of " << second[r][first_id];
  }
}

}  // namespace
}  // namespace gouge::analysis
