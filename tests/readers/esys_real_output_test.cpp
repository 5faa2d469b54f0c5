// The ESyS-Particle reader on real ESyS-Particle 2.3.5 output (tests/data/readers/esys_real: a
// slab of a sheared periodic cell, its lines copied unchanged from the run's files). What the
// files hold is counted here from their text, independently of the reader.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "io/foreign_input.h"
#include "io/readers/esys_reader.h"
#include "io/readers/esys_wall_series.h"
#include "reader_test_support.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

fs::path real(const std::string& name) { return fs::path(GOUGE_ESYS_REAL_DIR) / name; }

std::vector<std::vector<std::string>> rows_of(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream text(test::read_text(p));
  std::string line;
  while (std::getline(text, line)) {
    std::istringstream t(line);
    std::vector<std::string> v{std::istream_iterator<std::string>(t), {}};
    if (!v.empty()) rows.push_back(v);
  }
  return rows;
}

// The first line of a worker file is its particle count.
std::size_t worker_count(const fs::path& p) { return std::stoul(rows_of(p).front().front()); }

ForeignInput slab_input(ForeignFormat format, const std::string& field, const std::string& step) {
  ForeignInput in;
  in.format = format;
  in.contact_files = {real(field)};
  in.particle_files = {real("snap_t=" + step + "_0.txt")};
  in.assembly.boundaries.bottom_types = {2};
  in.assembly.boundaries.top_types = {3};
  in.assembly.normal_axis = 1;  // that cell's layer normal is y
  return in;
}

TEST(EsysRealOutput, MasterFileGivesTheStepTheBoxAndThePeriodicAxes) {
  const auto h = readers::read_esys_master(real("snap_t=129000_0.txt"));
  EXPECT_EQ(h.step, 129000);
  EXPECT_EQ(h.total_steps, 395400);
  EXPECT_DOUBLE_EQ(h.timestep_s, 2e-8);
  EXPECT_EQ(h.box.periodic, (std::array<bool, 3>{true, false, false}));
  EXPECT_DOUBLE_EQ(h.box.hi.x, 0.012);
  EXPECT_DOUBLE_EQ(h.box.hi.z, 0.005);
  ASSERT_EQ(h.worker_files.size(), 2u);
  EXPECT_EQ(h.worker_files[1].filename(), "snap_t=129000_2.txt");

  const auto p = readers::read_esys_checkpoint({real("snap_t=129000_0.txt")});
  EXPECT_EQ(p.size(), worker_count(real("snap_t=129000_1.txt")) + worker_count(real("snap_t=129000_2.txt")));
  EXPECT_EQ(p.step, 129000);
  EXPECT_DOUBLE_EQ(p.time_s, 129000 * 2e-8);
  ASSERT_TRUE(p.box.has_value());
  EXPECT_TRUE(p.box->periodic[0]);
}

TEST(EsysRealOutput, WorkerFilesAloneFindTheMasterBesideThem) {
  const auto p = readers::read_esys_checkpoint({real("snap_t=129000_1.txt"), real("snap_t=129000_2.txt")});
  ASSERT_TRUE(p.box.has_value());
  EXPECT_EQ(p.box->periodic, (std::array<bool, 3>{true, false, false}));
  // Master and workers together are read once.
  const auto q = readers::read_esys_checkpoint(
      {real("snap_t=129000_0.txt"), real("snap_t=129000_1.txt"), real("snap_t=129000_2.txt")});
  EXPECT_EQ(q.size(), p.size());
}

TEST(EsysRealOutput, WithoutTheMasterTheMissingPeriodicityIsAnErrorNotASilentDrop) {
  test::ScratchFolder dir;
  for (const char* f : {"snap_t=129000_1.txt", "snap_t=129000_2.txt", "force_id.0.dat"})
    fs::copy_file(real(f), dir.path() / f);
  ForeignInput in = slab_input(ForeignFormat::esys_raw_with_id, "force_id.0.dat", "129000");
  in.contact_files = {dir.path() / "force_id.0.dat"};
  in.particle_files = {dir.path() / "snap_t=129000_1.txt", dir.path() / "snap_t=129000_2.txt"};
  test::expect_error_mentions([&] { read_foreign(in); }, {"snap_t=129000_1.txt", "master file", "--periodic"});
  // Told "not periodic", the contacts across the periodic x boundary carry forces but do not
  // touch: an error that says why, unless the user asks to drop them.
  in.assembly.periodic = std::array<bool, 3>{false, false, false};
  test::expect_error_mentions([&] { read_foreign(in); },
                              {"force_id.0.dat:", "do not touch", "periodic boundary along x", "--drop-untouching-forces"});
  in.assembly.drop_untouching_forces = true;
  readers::AssemblyReport dropped;
  for_each_foreign_snapshot(in, [&](Snapshot&&, const ForeignSnapshotInfo& info) { dropped = info.rows; });
  EXPECT_GT(dropped.not_touching_with_force, 0u);
  EXPECT_EQ(dropped.accounted(), dropped.rows);
}

// Every row is a contact or counted by reason, and the counts match the file's own text: a row
// with an all-zero force is a listed pair that does not touch; a row of two tag-2/3 particles is
// boundary-boundary; the rest are contacts (this slab has no duplicate and no untouching force).
// The slab's walls are types 2 and 3 across y. Named plates split along the wrong axis (z, the
// default) would give plausible wrong numbers: refused, naming the axis where they are layered.
// A boundary type no particle has is refused, not read as no boundary.
TEST(EsysRealOutput, PlatesAcrossAnotherAxisOrAMissingTypeAreRefused) {
  ForeignInput in = slab_input(ForeignFormat::esys_raw_with_id, "force_id.0.dat", "129000");
  in.assembly.boundaries = {};
  in.assembly.boundaries.plate_types = {2, 3};
  in.assembly.normal_axis = 2;
  test::expect_error_mentions([&] { read_foreign(in); }, {"snap_t=129000_0.txt", "do not lie in two layers across z",
                                                           "--normal-axis y"});
  in.assembly.normal_axis = 1;
  const auto read = read_foreign(in);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_TRUE(std::isnan(read[0].shear_strain));  // (no plate forces given: the strain is unknown, not 0)
  in.assembly.boundaries.plate_types = {3, 7};
  test::expect_error_mentions([&] { read_foreign(in); }, {"no particle has type 7", "2, 3"});
}

TEST(EsysRealOutput, EveryRowIsAContactOrCountedByReason) {
  const auto particles = readers::read_esys_checkpoint({real("snap_t=129000_0.txt")});
  std::map<std::int64_t, int> tag;
  for (std::size_t k = 0; k < particles.size(); ++k) tag[particles.id[k]] = particles.type[k];
  std::size_t zero = 0, boundary = 0, rows = 0;
  for (const auto& r : rows_of(real("force_id.0.dat"))) {
    ++rows;
    if (std::stod(r[5]) == 0.0 && std::stod(r[6]) == 0.0 && std::stod(r[7]) == 0.0) ++zero;
    else if (tag[std::stoll(r[0])] != 1 && tag[std::stoll(r[1])] != 1) ++boundary;
  }
  ASSERT_GT(zero, rows / 4);  // real field savers list every neighbour pair
  ForeignInput in = slab_input(ForeignFormat::esys_raw_with_id, "force_id.0.dat", "129000");
  std::vector<ForeignSnapshotInfo> infos;
  std::vector<Snapshot> snaps;
  for_each_foreign_snapshot(in, [&](Snapshot&& s, const ForeignSnapshotInfo& info) {
    infos.push_back(info);
    snaps.push_back(std::move(s));
  });
  ASSERT_EQ(infos.size(), 1u);
  const auto& r = infos[0].rows;
  EXPECT_EQ(r.rows, rows);
  EXPECT_EQ(r.zero_force, zero);
  EXPECT_EQ(r.boundary_boundary, boundary);
  EXPECT_EQ(r.not_touching_with_force, 0u);
  EXPECT_EQ(r.kept, rows - zero - boundary);
  EXPECT_EQ(snaps[0].contacts.size(), r.kept);
  EXPECT_FALSE(r.flipped_orientation);  // "force" is on the first particle, as ESyS computes it
  EXPECT_EQ(snaps[0].step, 129000);     // file number 0 + the checkpoint's step (inferred)
}

// RAW2 has no ids: matched by position modulo the periodic box, every row must find the very
// particles that RAW_WITH_ID names on the same line (the two files list the same rows).
TEST(EsysRealOutput, Raw2RowsMatchTheParticlesThatRawWithIdNames) {
  const auto particles = readers::read_esys_checkpoint({real("snap_t=129000_0.txt")});
  const auto with_id = readers::read_esys_field(real("force_id.0.dat"), readers::EsysFieldFormat::raw_with_id,
                                                nullptr, particles.box, 0.0);
  const auto raw2 = readers::read_esys_field(real("force_raw2.0.dat"), readers::EsysFieldFormat::raw2, &particles,
                                             particles.box, 0.0);
  ASSERT_EQ(with_id.rows.size(), raw2.rows.size());
  std::size_t outside_box = 0;
  const auto raw2_text = rows_of(real("force_raw2.0.dat"));
  for (std::size_t k = 0; k < raw2.rows.size(); ++k) {
    EXPECT_EQ(raw2.rows[k].id_i, with_id.rows[k].id_i) << "row " << k + 1;
    EXPECT_EQ(raw2.rows[k].id_j, with_id.rows[k].id_j) << "row " << k + 1;
    for (int c : {0, 4})
      if (std::stod(raw2_text[k][c]) < 0.0 || std::stod(raw2_text[k][c]) >= 0.012) ++outside_box;
  }
  EXPECT_GT(outside_box, 0u);  // the file does hold periodic images outside the box
  // Without the periodic box the images match nothing: the error says what is missing.
  test::expect_error_mentions(
      [&] { readers::read_esys_field(real("force_raw2.0.dat"), readers::EsysFieldFormat::raw2, &particles, std::nullopt, 0.0); },
      {"force_raw2.0.dat:", "no particle", "master file"});
}

TEST(EsysRealOutput, FieldSaverNumbersAreMappedOntoTheCheckpointSteps) {
  ForeignInput in = slab_input(ForeignFormat::esys_raw_with_id, "", "");
  in.contact_files = {real("force_id.0.dat"), real("force_id.29600.dat")};
  in.particle_files = {real("snap_t=129000_0.txt"), real("snap_t=158600_0.txt")};
  std::vector<std::string> notes;
  in.on_note = [&](const std::string& n) { notes.push_back(n); };
  std::vector<std::int64_t> steps;
  for_each_foreign_snapshot(in, [&](Snapshot&& s, const ForeignSnapshotInfo& info) {
    steps.push_back(s.step);
    EXPECT_EQ(info.particle_step, s.step);
  });
  EXPECT_EQ(steps, (std::vector<std::int64_t>{129000, 158600}));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("step = 129000 + 1 n"), std::string::npos) << notes[0];
  // A stated mapping that sends a file to no checkpoint is an error naming the step.
  in.esys_steps = std::array<std::int64_t, 2>{0, 1};
  test::expect_error_mentions([&] { read_foreign(in); }, {"force_id.0.dat", "no particle frame for step 0"});
  // Numbers that no one mapping sends onto the steps: refuse to guess.
  in.esys_steps.reset();
  in.particle_files = {real("snap_t=129000_0.txt")};
  test::expect_error_mentions([&] { read_foreign(in); }, {"--esys-steps"});
}

// The walls' Force and Position series against friction_vs_strain.csv, which the script that ran
// ESyS-Particle computed from the same files (step, strain, mu_top, mu_bottom per line).
TEST(EsysRealOutput, WallSeriesGiveTheRunsOwnFrictionAndStrain) {
  readers::EsysWallSeriesLayout layout;
  layout.first_step = 0;
  layout.step_interval = 200;
  layout.shear_axis = 0;
  layout.normal_axis = 1;
  layout.timestep_s = 2e-8;
  const auto rows = readers::read_esys_wall_series(real("wall_Force.dat"), real("wall_Position.dat"), layout);
  const auto expected = rows_of(real("friction_vs_strain.csv"));  // one line: a comma-separated header
  ASSERT_EQ(rows.size() + 1, expected.size());
  std::size_t compared = 0;
  for (std::size_t k = 1; k < expected.size(); ++k) {
    std::vector<double> v;
    std::istringstream line(expected[k][0]);
    for (std::string cell; std::getline(line, cell, ',');) v.push_back(cell == "nan" ? NAN : std::stod(cell));
    const auto& r = rows[k - 1];
    ASSERT_EQ(r.step, static_cast<std::int64_t>(v[0]));
    EXPECT_NEAR(r.shear_strain, v[1], 2e-8) << "step " << r.step;
    if (!std::isfinite(v[11]) || std::fabs(v[7]) < 1.0) continue;  // before the load is on
    EXPECT_NEAR(r.friction_top, v[11], 1e-6 * std::fabs(v[11]) + 1e-9) << "step " << r.step;
    EXPECT_NEAR(r.friction_bottom, v[12], 1e-6 * std::fabs(v[12]) + 1e-9) << "step " << r.step;
    ++compared;
  }
  EXPECT_GT(compared, 700u);
  EXPECT_NEAR(rows.back().friction, 0.5 * (0.3591128 + 0.3489182), 1e-6);
  EXPECT_DOUBLE_EQ(rows.back().time_s, 158600 * 2e-8);
}

TEST(EsysReader, PrintedHalfUnitIsHalfTheLastPrintedDigit) {
  EXPECT_DOUBLE_EQ(readers::printed_half_unit("0.00421045"), 5e-9);
  EXPECT_DOUBLE_EQ(readers::printed_half_unit("9.37123e-06"), 5e-12);
  EXPECT_DOUBLE_EQ(readers::printed_half_unit("-1.5E+02"), 5.0);
  EXPECT_DOUBLE_EQ(readers::printed_half_unit("12"), 0.5);
  EXPECT_DOUBLE_EQ(readers::printed_half_unit("0.000270686231"), 5e-13);
}

}  // namespace
}  // namespace gouge
