// Bonds of breakable grains read from other codes' files (tests/data/readers/esys_bonds and
// lammps_bonds, hand-built after the codes' writers: make_*.py there give the known answers):
// two grains, one of which splits between the two saved steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "analysis/fragment_analysis.h"
#include "analysis/fragments.h"
#include "analysis/run_analysis.h"
#include "io/bond_breaks_hdf5.h"
#include "io/foreign_input.h"
#include "io/readers/esys_reader.h"
#include "io/readers/lammps_bonds.h"
#include "reader_test_support.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;
using test::reader_data;

using Pair = std::pair<std::int64_t, std::int64_t>;

std::set<Pair> bond_set(const SnapshotBonds& b) {
  std::set<Pair> out;
  for (std::size_t k = 0; k < b.size(); ++k) out.emplace(std::min(b.id_i[k], b.id_j[k]), std::max(b.id_i[k], b.id_j[k]));
  return out;
}

std::map<std::int64_t, std::int64_t> grain_by_id(const SnapshotBonds& b) {
  std::map<std::int64_t, std::int64_t> out;
  for (std::size_t k = 0; k < b.size(); ++k) out[b.id_i[k]] = out[b.id_j[k]] = b.grain[k];
  return out;
}

// The fragments as sets of particle ids (gouge particles only).
std::set<std::set<std::int64_t>> fragment_ids(const Snapshot& s, const analysis::FragmentSet& set) {
  std::map<std::uint32_t, std::set<std::int64_t>> by;
  for (std::size_t k = 0; k < s.particles.size(); ++k)
    if (set.fragment_of_particle[k] != analysis::no_fragment) by[set.fragment_of_particle[k]].insert(s.particles.id[k]);
  std::set<std::set<std::int64_t>> out;
  for (auto& [f, ids] : by) out.insert(ids);
  return out;
}

ForeignInput esys_input(const fs::path& dir) {
  ForeignInput in;
  in.format = ForeignFormat::esys_raw_with_id;
  in.contact_files = expand_file_pattern((dir / "force_id.*.dat").string());
  in.particle_files = expand_file_pattern((dir / "snap_t=*_0.txt").string());
  in.assembly.boundaries.bottom_types = {2};
  in.assembly.boundaries.top_types = {3};
  in.assembly.normal_axis = 1;
  return in;
}

struct ReadRun {
  std::vector<Snapshot> snapshots;
  std::vector<BondBreakRecord> breaks;
  int calls = 0;
};

ReadRun read_run(ForeignInput in) {
  ReadRun run;
  in.on_bond_breaks = [&](const std::vector<BondBreakRecord>& b) {
    run.breaks = b;
    ++run.calls;
  };
  run.snapshots = read_foreign(in);
  return run;
}

// The known answers of the two-grain fixtures, whichever code wrote them.
void expect_two_grains_one_split(const ReadRun& run, std::int64_t break_step) {
  ASSERT_EQ(run.calls, 1);
  ASSERT_EQ(run.snapshots.size(), 2u);
  const Snapshot& before = run.snapshots[0];
  const Snapshot& after = run.snapshots[1];
  EXPECT_EQ(bond_set(before.bonds), (std::set<Pair>{{1, 2}, {2, 3}, {4, 5}, {5, 6}, {6, 7}}));
  EXPECT_EQ(bond_set(after.bonds), (std::set<Pair>{{1, 2}, {2, 3}, {4, 5}, {6, 7}}));
  // Grains: the components of the first frame's bonds, numbered by their smallest id.
  const std::map<std::int64_t, std::int64_t> grains{{1, 0}, {2, 0}, {3, 0}, {4, 1}, {5, 1}, {6, 1}, {7, 1}};
  EXPECT_EQ(grain_by_id(before.bonds), grains);
  EXPECT_EQ(grain_by_id(after.bonds), grains);
  ASSERT_EQ(run.breaks.size(), 1u);
  const BondBreakRecord& b = run.breaks[0];
  EXPECT_EQ(std::min(b.id_i, b.id_j), 5);
  EXPECT_EQ(std::max(b.id_i, b.id_j), 6);
  EXPECT_EQ(b.step, break_step);
  EXPECT_EQ(b.grain, 1);
  EXPECT_TRUE(std::isnan(b.normal_force_n));  // the other code's loads are not read
  EXPECT_EQ(b.mode, 0);

  const analysis::BreakGrains break_grains(run.breaks);
  const auto set_before = analysis::find_fragments(before, &break_grains);
  const auto set_after = analysis::find_fragments(after, &break_grains);
  EXPECT_EQ(fragment_ids(before, set_before), (std::set<std::set<std::int64_t>>{{1, 2, 3}, {4, 5, 6, 7}}));
  EXPECT_EQ(fragment_ids(after, set_after), (std::set<std::set<std::int64_t>>{{1, 2, 3}, {4, 5}, {6, 7}}));
  // {4, 5} straddles the periodic x boundary (x = 9.5 and 0.5 mm): its centre is on it.
  for (const auto& f : set_after.fragments) {
    if (f.particles != 2 || f.first_id > 5) continue;
    const double x = f.centre_m[0];
    EXPECT_LT(std::min(std::fabs(x), std::fabs(x - 0.01)), 1e-12) << x;
    EXPECT_EQ(f.grain, 1);
  }
  analysis::FragmentOptions options;
  options.breaks = std::make_shared<const analysis::BreakGrains>(run.breaks);
  const auto summary = analysis::summarize_fragments(after, set_after, options);
  EXPECT_EQ(summary.fragments, 3u);
  EXPECT_EQ(summary.breakage.grains, 2u);
  EXPECT_EQ(summary.breakage.broken_grains, 1u);
  EXPECT_EQ(summary.breakage.splitting, 1u);  // two halves: the largest is 1/2 of the parent
}

TEST(ForeignBonds, EsysCheckpointBondedGroupsAreTheIntactBonds) {
  const auto p = readers::read_esys_checkpoint({reader_data("esys_bonds/snap_t=1000_0.txt")});
  ASSERT_TRUE(p.bonds.has_value());
  // 2 + 4 listed, bond 2-3 by both workers: one bond
  EXPECT_EQ(p.bonds->size(), 5u);
  // the ones read after the first worker's come from the second worker file
  EXPECT_NE(p.bonds->where(p.bonds->size() - 1).find("snap_t=1000_2.txt:"), std::string::npos);
}

TEST(ForeignBonds, EsysCheckpointWithoutBondsHasEmptyGroups) {
  // The real ESyS-Particle files of an unbonded run end their particles with "0" and "TMIG 0".
  const auto p = readers::read_esys_checkpoint({reader_data("esys/snap_t=1000_1.txt")});
  ASSERT_TRUE(p.bonds.has_value());
  EXPECT_EQ(p.bonds->size(), 0u);
}

TEST(ForeignBonds, EsysRunGivesGrainsBreaksAndFragments) {
  const ReadRun run = read_run(esys_input(reader_data("esys_bonds")));
  expect_two_grains_one_split(run, 2000);
  // The break is placed where the bond was in the last checkpoint that held it: halfway
  // between 5 (x 0.5 mm) and 6 (x 1.5 mm) at y 3 mm, z 1 mm.
  const BondBreakRecord& b = run.breaks[0];
  EXPECT_NEAR(b.midpoint_m[0], 0.001, 1e-12);
  EXPECT_NEAR(b.midpoint_m[1], 0.003, 1e-12);
  EXPECT_NEAR(std::fabs(b.bond_vector_m[0]), 0.001, 1e-12);
}

TEST(ForeignBonds, LammpsDataFileBondsLessTheStoreLocalBreaks) {
  ForeignInput in;
  in.format = ForeignFormat::lammps;
  const fs::path dir = reader_data("lammps_bonds");
  in.contact_files = {dir / "pair_1000.dump", dir / "pair_2000.dump"};
  in.particle_files = {dir / "data.bpm", dir / "atoms_1000.dump", dir / "atoms_2000.dump"};
  in.columns = {"patom1", "patom2", "fx", "fy", "fz"};
  in.assembly.boundaries.bottom_types = {2};
  in.assembly.boundaries.top_types = {3};
  in.broken_bond_files = {dir / "broken.dump"};
  in.broken_bond_columns = {"time", "id1", "id2", "x", "y", "z"};
  const ReadRun run = read_run(in);
  expect_two_grains_one_split(run, 1500);  // the step the file says, not the frame's
  EXPECT_NEAR(run.breaks[0].midpoint_m[0], 0.001, 1e-12);
  EXPECT_NEAR(run.breaks[0].midpoint_m[2], 0.003, 1e-12);
}

TEST(ForeignBonds, LammpsBondDumpsGiveTheIntactBondsOfTheirStep) {
  ForeignInput in;
  in.format = ForeignFormat::lammps;
  const fs::path dir = reader_data("lammps_bonds");
  in.contact_files = {dir / "pair_1000.dump", dir / "pair_2000.dump"};
  in.particle_files = {dir / "data.bpm", dir / "atoms_1000.dump", dir / "atoms_2000.dump"};
  in.columns = {"patom1", "patom2", "fx", "fy", "fz"};
  in.assembly.boundaries.bottom_types = {2};
  in.assembly.boundaries.top_types = {3};
  // Step 1000 has no bond dump: no frame between the data file (step 0) and step 2000 says
  // which bonds it had, so frame 1000 has none listed (its bonds are those of the frames around).
  in.bond_files = {dir / "bonds_2000.dump"};
  in.bond_columns = {"batom1", "batom2", "btype"};
  const ReadRun run = read_run(in);
  ASSERT_EQ(run.snapshots.size(), 2u);
  EXPECT_EQ(bond_set(run.snapshots[1].bonds), (std::set<Pair>{{1, 2}, {2, 3}, {4, 5}, {6, 7}}));
  ASSERT_EQ(run.breaks.size(), 1u);  // data file (step 0) -> bond dump (step 2000)
  EXPECT_EQ(run.breaks[0].step, 2000);
  EXPECT_EQ(run.breaks[0].grain, 1);
}

TEST(ForeignBonds, LammpsStoreLocalRowsWithAndWithoutHeader) {
  test::ScratchFolder dir;
  const auto plain = readers::read_lammps_broken_bonds(dir.write("b.txt", "# broken\n300 4 7\n100 1 2\n"), {"time", "id1", "id2"});
  ASSERT_EQ(plain.size(), 2u);
  EXPECT_EQ(plain[0].step, 100);  // in step order
  EXPECT_EQ(plain[1].id_j, 7);
  EXPECT_TRUE(std::isnan(plain[0].midpoint_m[0]));
  // With the dump's header and no time attribute: the frame's step.
  const auto framed = readers::read_lammps_broken_bonds(
      dir.write("b.dump", "ITEM: TIMESTEP\n200\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
                          "ITEM: ENTRIES f_BRK[1] f_BRK[2]\n5 6\n"),
      {"id1", "id2"});
  ASSERT_EQ(framed.size(), 1u);
  EXPECT_EQ(framed[0].step, 200);
}

// --- bad input: the file and the line, and what was expected ---

fs::path copy_fixture(const test::ScratchFolder& dir, const std::string& from, const std::string& pattern) {
  for (const auto& f : fs::directory_iterator(reader_data(from)))
    if (f.path().filename().string().find(pattern) != std::string::npos) fs::copy_file(f.path(), dir.path() / f.path().filename());
  return dir.path();
}

TEST(ForeignBonds, EsysTruncatedBondBlockNamesFileAndLine) {
  test::ScratchFolder dir;
  copy_fixture(dir, "esys_bonds", "");
  // Worker 2 announces 4 bonds but the file ends after two of them.
  dir.write("snap_t=1000_2.txt", "1\n0.0095 0.003 0.001 0.0005 4 11 1e-06 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0\n"
                                     "1\nRotBonded\n4\n4 5 0\n5 6 0\n");
  test::expect_error_mentions([&] { readers::read_esys_checkpoint({dir.path() / "snap_t=1000_0.txt"}); },
                              {"snap_t=1000_2.txt:7:", "ends after 2 of the 4 bonds", "RotBonded"});
}

TEST(ForeignBonds, EsysBondOfAnUnknownParticleNamesFileAndLine) {
  test::ScratchFolder dir;
  copy_fixture(dir, "esys_bonds", "");
  std::string text = test::read_text(reader_data("esys_bonds/snap_t=1000_2.txt"));
  text.replace(text.find("5 6 0"), 5, "5 99 0");
  dir.write("snap_t=1000_2.txt", text);
  test::expect_error_mentions([&] { read_foreign(esys_input(dir.path())); },
                              {"snap_t=1000_2.txt:", "particle 99", "5 - 99"});
}

TEST(ForeignBonds, EsysGroupHeaderThatIsNotAType) {
  test::ScratchFolder dir;
  const fs::path w = dir.write("snap_t=5_1.txt",
                               "1\n0 0 0 0.5 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 1 0 0 0 0 0 0\n1\n3\n1 2 0\n");
  test::expect_error_mentions([&] { readers::read_esys_checkpoint({w}); },
                              {"snap_t=5_1.txt:4:", "type of bonded interaction group 1 of 1"});
}

TEST(ForeignBonds, LammpsBadRowsNameFileAndLine) {
  test::ScratchFolder dir;
  test::expect_error_mentions(
      [&] { readers::read_lammps_broken_bonds(dir.write("b.txt", "100 1 2\n200 3\n"), {"time", "id1", "id2"}); },
      {"b.txt:2:", "expected 3 values"});
  test::expect_error_mentions(
      [&] { readers::read_lammps_broken_bonds(dir.write("c.txt", "100 1.5 2\n"), {"time", "id1", "id2"}); },
      {"c.txt:1:", "id1", "whole number"});
  test::expect_error_mentions(
      [&] { readers::read_lammps_broken_bonds(dir.write("d.txt", "100 1 2\n"), {"time", "atom1", "id2"}); },
      {"--broken-bond-columns", "'atom1'"});
  test::expect_error_mentions([&] { readers::read_lammps_broken_bonds(dir.write("e.txt", "1 2\n"), {"id1", "id2"}); },
                              {"e.txt:1:", "time"});
  // A data file whose Bonds row is cut.
  std::string data = test::read_text(reader_data("lammps_bonds/data.bpm"));
  data.replace(data.find("5 1 6 7"), 7, "5 1 6");
  const fs::path bad = dir.write("data.bpm", data);
  test::expect_error_mentions([&] { readers::read_lammps_data_file(bad); }, {"data.bpm:", "Bonds: expected 4 values"});
}

TEST(ForeignBonds, AnalyzeForeignWritesFragmentsAndBreaks) {
  test::ScratchFolder dir;
  const fs::path d = reader_data("esys_bonds");
  const fs::path out = dir.path() / "run";
  const std::string cmd = std::string(GOUGE_BINARY) + " analyze --format esys-raw-with-id --contacts '" + d.string() +
                          "/force_id.*.dat' --particles '" + d.string() +
                          "/snap_t=*_0.txt' --bottom-types 2 --top-types 3 --normal-axis y -o " + out.string() +
                          " > " + (dir.path() / "out.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::read_text(dir.path() / "out.txt");
  const std::string fragments = test::read_text(out / "analysis/fragments.csv");
  EXPECT_NE(fragments.find("\n1000,"), std::string::npos) << fragments;
  EXPECT_NE(fragments.find("\n2000,"), std::string::npos) << fragments;
  // The split snapshot's table: three fragments, one row each, after the header.
  const std::string table = test::read_text(out / "analysis/fragments" / analysis::fragment_table_file_name(2000));
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 4) << table;
  const auto breaks = read_bond_breaks(out / "bond_breaks.h5");
  ASSERT_EQ(breaks.size(), 1u);
  EXPECT_EQ(breaks[0].step, 2000);
  EXPECT_NEAR(breaks[0].time_s, 2000 * 1e-6, 1e-15);  // the master file's time step
}

}  // namespace
}  // namespace gouge
