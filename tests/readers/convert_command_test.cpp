// `gouge convert` end to end: real LIGGGHTS dumps -> run folder -> read back.
#include <gtest/gtest.h>

#include <cstdlib>

#include "io/readers/plate_force_file.h"
#include "io/snapshot_hdf5.h"
#include "reader_test_support.h"

namespace gouge {
namespace {

using test::reader_data;

TEST(ConvertCommand, WritesOneSnapshotFilePerDumpFrameWithRolesAndContacts) {
  test::ScratchFolder dir;
  const std::string cmd = std::string(GOUGE_BINARY) + " convert --format liggghts --contacts '" +
                          reader_data("liggghts").string() + "/contacts_a_*.dump' --columns 'id force contactPoint'" +
                          " --particles " + reader_data("liggghts/atoms.dump").string() +
                          " --plate-types 2 --timestep 5e-8 -o " + (dir.path() / "run").string() + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const Snapshot s = read_snapshot_hdf5(dir.path() / "run/snapshots/snapshot_000000000400.h5");
  EXPECT_EQ(s.step, 400);
  EXPECT_DOUBLE_EQ(s.time_s, 400 * 5e-8);
  EXPECT_EQ(s.source, "liggghts");
  EXPECT_EQ(s.particles.size(), 126u);
  EXPECT_EQ(s.contacts.size(), 275u);
  std::size_t top = 0, bottom = 0;
  for (Role r : s.particles.role) {
    top += r == Role::top;
    bottom += r == Role::bottom;
  }
  EXPECT_EQ(top, 18u);
  EXPECT_EQ(bottom, 18u);
}

TEST(ConvertCommand, WithoutBoundariesItRefusesAndSaysWhy) {
  test::ScratchFolder dir;
  const std::string cmd = std::string(GOUGE_BINARY) + " convert --contacts " +
                          reader_data("liggghts/contacts_a_0.dump").string() + " --columns 'id force contactPoint'" +
                          " --particles " + reader_data("liggghts/atoms.dump").string() + " -o " +
                          (dir.path() / "run").string() + " 2> " + (dir.path() / "err.txt").string();
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_NE(test::read_text(dir.path() / "err.txt").find("no boundary given"), std::string::npos);
}

TEST(PlateForceFile, PeersFixPrintFileGivesStrainAndFriction) {
  // The first lines of the plate_forces.txt that bench/peers/liggghts/shear.in writes at 15 MPa
  const auto rows = readers::read_plate_force_file(reader_data("liggghts/plate_forces_peers_head.txt"), {}, 5e-8);
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].step, 31000);
  EXPECT_DOUBLE_EQ(rows[0].time_s, 0.00155);
  EXPECT_DOUBLE_EQ(rows[0].shear_strain, 0.00149718603978792);
  EXPECT_DOUBLE_EQ(rows[0].friction_top, 0.0574116452497908);
  EXPECT_DOUBLE_EQ(rows[0].normal_stress_top_pa, 14678324.6157084);
  EXPECT_NEAR(readers::shear_strain_at(rows, 31100), 0.5 * (0.00149718603978792 + 0.00300189562751448), 1e-15);
  const std::string csv = readers::timeseries_csv_text(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "step,time_s,stage,shear_strain,shear_stress_pa,normal_stress_pa,"
                                           "shear_stress_top_pa,shear_stress_bottom_pa,normal_stress_top_pa,"
                                           "normal_stress_bottom_pa,friction_top,friction_bottom,friction,"
                                           "thickness_m,inertial_number,kinetic_energy_j,contacts,coordination");
}

}  // namespace
}  // namespace gouge
