#include <gtest/gtest.h>

#include "../restamp_checksum.h"
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/hdf5_file.h"
#include "io/snapshot_hdf5.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

fs::path scratch_dir() {
  // One folder per test process, removed when the process ends.
  struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("gouge_io_snapshot_" + std::to_string(::getpid()));
    ~Scratch() {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    }
  };
  static const Scratch scratch;
  fs::create_directories(scratch.dir);
  return scratch.dir;
}

Snapshot sample_snapshot() {
  Snapshot s;
  s.step = 123456789012LL;
  s.time_s = 0.125;
  s.shear_strain = 0.3333333333333333;
  s.box.lo = {-1e-3, 0.0, 0.0};
  s.box.hi = {2e-3, 1e-3, 4e-3};
  s.box.periodic = {true, true, false};
  s.shear_axis = 0;
  s.normal_axis = 1;
  s.source = "esys";
  auto& p = s.particles;
  for (int k = 0; k < 4; ++k) {
    p.id.push_back(10 + 7 * k);
    p.radius_m.push_back(1e-4 * (1 + k) + 1e-19);
    p.position_m.push_back({0.1 * k, 0.2 * k + 1e-17, -0.3 * k});
    p.velocity_m_per_s.push_back({1.0 / 3.0, -k * 1e-9, 2.0});
    p.angular_velocity_rad_per_s.push_back({k * 1.5, 0.0, -7.25});
    p.role.push_back(k == 0 ? Role::bottom : (k == 3 ? Role::top : Role::gouge));
  }
  auto& c = s.contacts;
  for (int k = 0; k < 3; ++k) {
    c.id_i.push_back(p.id[k]);
    c.id_j.push_back(k == 2 ? wall_id::side_hi : p.id[k + 1]);
    c.contact_point_m.push_back({k * 0.01, 1.0 / 7.0, 2.0});
    c.force_normal_n.push_back({0.0, 0.0, 1e3 * (k + 1)});
    c.force_tangential_n.push_back({M_PI, -1e-300, 0.0});
    c.branch_m.push_back({1e-4, 2e-4, -3e-4});
    c.overlap_m.push_back(1e-7 * (k + 1));
  }
  return s;
}

TEST(SnapshotHdf5, RoundTripKeepsEveryFieldBitForBit) {
  const fs::path file = scratch_dir() / "roundtrip.h5";
  const Snapshot in = sample_snapshot();
  write_snapshot_hdf5(file, in);
  const Snapshot out = read_snapshot_hdf5(file);
  EXPECT_EQ(out.step, in.step);
  EXPECT_EQ(out.time_s, in.time_s);
  EXPECT_EQ(out.shear_strain, in.shear_strain);
  EXPECT_EQ(out.box.lo, in.box.lo);
  EXPECT_EQ(out.box.hi, in.box.hi);
  EXPECT_EQ(out.box.periodic, in.box.periodic);
  EXPECT_EQ(out.shear_axis, 0);
  EXPECT_EQ(out.normal_axis, 1);
  EXPECT_EQ(out.source, "esys");
  EXPECT_EQ(out.particles.id, in.particles.id);
  EXPECT_EQ(out.particles.radius_m, in.particles.radius_m);
  EXPECT_EQ(out.particles.position_m, in.particles.position_m);
  EXPECT_EQ(out.particles.velocity_m_per_s, in.particles.velocity_m_per_s);
  EXPECT_EQ(out.particles.angular_velocity_rad_per_s, in.particles.angular_velocity_rad_per_s);
  EXPECT_EQ(out.particles.role, in.particles.role);
  EXPECT_EQ(out.contacts.id_i, in.contacts.id_i);
  EXPECT_EQ(out.contacts.id_j, in.contacts.id_j);
  EXPECT_EQ(out.contacts.contact_point_m, in.contacts.contact_point_m);
  EXPECT_EQ(out.contacts.force_normal_n, in.contacts.force_normal_n);
  EXPECT_EQ(out.contacts.force_tangential_n, in.contacts.force_tangential_n);
  EXPECT_EQ(out.contacts.branch_m, in.contacts.branch_m);
  EXPECT_EQ(out.contacts.overlap_m, in.contacts.overlap_m);
  // Nothing but the target is left in the folder.
  EXPECT_FALSE(fs::exists(temporary_path_for(file)));
}

TEST(SnapshotHdf5, AnalysisContentLeavesOutWhatTheAnalysisDoesNotRead) {
  const fs::path file = scratch_dir() / "analysis_content.h5";
  const Snapshot in = sample_snapshot();  // its only wall contact is with a side wall
  write_snapshot_hdf5(file, in);
  const Snapshot out = read_snapshot_hdf5(file, SnapshotContent::analysis);
  EXPECT_EQ(out.particles.id, in.particles.id);
  EXPECT_EQ(out.particles.radius_m, in.particles.radius_m);
  EXPECT_EQ(out.particles.position_m, in.particles.position_m);
  EXPECT_EQ(out.particles.role, in.particles.role);
  EXPECT_EQ(out.contacts.id_i, in.contacts.id_i);
  EXPECT_EQ(out.contacts.id_j, in.contacts.id_j);
  EXPECT_EQ(out.contacts.force_normal_n, in.contacts.force_normal_n);
  EXPECT_EQ(out.contacts.force_tangential_n, in.contacts.force_tangential_n);
  EXPECT_EQ(out.contacts.branch_m, in.contacts.branch_m);
  EXPECT_TRUE(out.particles.velocity_m_per_s.empty());
  EXPECT_TRUE(out.particles.angular_velocity_rad_per_s.empty());
  EXPECT_TRUE(out.contacts.overlap_m.empty());
  EXPECT_TRUE(out.contacts.contact_point_m.empty());
  // A contact with the top or bottom wall (in either slot): the network files draw it to its
  // contact point, so the points are read.
  for (const std::int64_t wall : {wall_id::top, wall_id::bottom}) {
    for (const bool first_slot : {false, true}) {
      Snapshot walled = sample_snapshot();
      (first_slot ? walled.contacts.id_i : walled.contacts.id_j)[2] = wall;
      write_snapshot_hdf5(file, walled);
      const Snapshot read = read_snapshot_hdf5(file, SnapshotContent::analysis);
      EXPECT_EQ(read.contacts.contact_point_m, walled.contacts.contact_point_m);
      EXPECT_TRUE(read.particles.velocity_m_per_s.empty());
    }
  }
}

TEST(SnapshotHdf5, EmptySnapshotRoundTrips) {
  const fs::path file = scratch_dir() / "empty.h5";
  Snapshot in;
  in.step = 5;
  write_snapshot_hdf5(file, in);
  const Snapshot out = read_snapshot_hdf5(file);
  EXPECT_EQ(out.step, 5);
  EXPECT_EQ(out.particles.size(), 0u);
  EXPECT_EQ(out.contacts.size(), 0u);
}

void expect_error_naming(const fs::path& file, const std::string& fragment) {
  try {
    read_snapshot_hdf5(file);
    FAIL() << "no error for " << file;
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find(fragment), std::string::npos) << msg;
  }
}

TEST(SnapshotHdf5, TruncatedFileGivesErrorNamingTheFile) {
  const fs::path good = scratch_dir() / "to_truncate.h5";
  write_snapshot_hdf5(good, sample_snapshot());
  const auto size = fs::file_size(good);
  const fs::path cut = scratch_dir() / "truncated.h5";
  fs::copy_file(good, cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, size / 2);
  try {
    read_snapshot_hdf5(cut);
    FAIL() << "no error for a truncated file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(cut.string()), std::string::npos) << e.what();
  }
}

TEST(SnapshotHdf5, GarbageFileGivesErrorNamingTheFile) {
  const fs::path file = scratch_dir() / "garbage.h5";
  std::ofstream(file) << "step,time_s\n1,2\n";
  expect_error_naming(file, "not a readable HDF5 file");
}

TEST(SnapshotHdf5, MissingFileGivesErrorNamingTheFile) {
  expect_error_naming(scratch_dir() / "nope.h5", "no such file");
}

TEST(SnapshotHdf5, MissingDatasetIsNamedInTheError) {
  const fs::path file = scratch_dir() / "missing_dataset.h5";
  write_snapshot_hdf5(file, sample_snapshot());
  {
    // Remove one dataset by hand, as a foreign or damaged writer might leave it.
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/contacts/force_tangential", H5P_DEFAULT), 0);
    H5Fclose(f);
  }
  // Edited after gouge wrote it: refused by its checksum; stamped again (as a writer that
  // keeps gouge's checksum would), refused naming the dataset.
  expect_error_naming(file, "damaged");
  testing::restamp_checksum(file);
  expect_error_naming(file, "force_tangential");
}

TEST(SnapshotHdf5, InconsistentLengthsAreAnError) {
  const fs::path file = scratch_dir() / "inconsistent.h5";
  Snapshot s = sample_snapshot();
  s.contacts.overlap_m.pop_back();
  write_snapshot_hdf5(file, s);
  expect_error_naming(file, "overlap");
}

TEST(SnapshotHdf5, OtherHdf5FormatIsRejected) {
  const fs::path file = scratch_dir() / "other.h5";
  h5::write_file(file, [](const h5::Location& root) {
    root.set_attribute("format", std::string("gouge-checkpoint"));
  });
  expect_error_naming(file, "gouge-snapshot");
}

TEST(SnapshotHdf5, FailedWriteLeavesNoFileBehind) {
  const fs::path file = scratch_dir() / "no_such_folder" / "s.h5";
  EXPECT_THROW(write_snapshot_hdf5(file, sample_snapshot()), Error);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(temporary_path_for(file)));
}

}  // namespace
}  // namespace gouge
