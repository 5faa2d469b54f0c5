// A damaged or edited run folder is refused on resume naming the file, never resumed into other
// bits: flipped bits in checkpoint.h5 (its checksum), indices that do not fit (checked before
// use), an edited config.toml (the configuration stored with the checkpoint), a cut or edited
// timeseries.csv (its length and checksum in the checkpoint). A failed run keeps its folder
// saying why; a finished run can be carried on to a larger strain with the bits of a longer run.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>

#include "core/error.h"
#include "engine/checkpoint.h"
#include "engine/shear_cell_run.h"
#include "io/config_toml.h"
#include "io/hdf5_file.h"
#include "io/run_status_json.h"
#include "../restamp_checksum.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

RunControl quiet(std::int64_t stop_after = -1) {
  RunControl c;
  c.progress = false;
  c.stop_after_steps = stop_after;
  return c;
}

// A stopped run, made once for the whole file.
class DamagedRunFolder : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source = new fs::path(testing::fresh_folder("damaged-source"));
    ASSERT_EQ(start_run(testing::small_cell_config(0.05), *source, quiet(9000)).state, "stopped");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*source);
    delete source;
  }
  void SetUp() override { dir = testing::fresh_folder("damaged"); fs::copy(*source, dir, fs::copy_options::recursive); }
  void TearDown() override { fs::remove_all(dir); }
  SimulationConfig config() const { return parse_config_toml(dir / "config.toml"); }
  // The error a resume gives ("" when it resumes).
  std::string resume_error(const SimulationConfig& c) const {
    try {
      resume_run(c, dir, quiet(10));
      return "";
    } catch (const Error& e) {
      return e.what();
    }
  }
  std::string resume_error() const { return resume_error(config()); }
  static fs::path* source;
  fs::path dir;
};
fs::path* DamagedRunFolder::source = nullptr;

std::string read_bytes(const fs::path& p) { return testing::read_file(p); }
void write_bytes(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

TEST_F(DamagedRunFolder, an_intact_copy_resumes) { EXPECT_EQ(resume_error(), ""); }

TEST_F(DamagedRunFolder, one_flipped_bit_or_a_hundred_flipped_bytes_in_the_checkpoint_are_refused_naming_it) {
  const std::string original = read_bytes(dir / "checkpoint.h5");
  for (int seed = 0; seed < 30; ++seed) {
    std::mt19937_64 rng(seed);
    std::string damaged = original;
    // (past the 512-byte block whose first line holds the checksum: the rest of it is padding)
    std::uniform_int_distribution<std::size_t> at(512, damaged.size() - 1);
    if (seed < 20) {
      damaged[at(rng)] ^= static_cast<char>(1 << (rng() % 8));
    } else {
      for (int k = 0; k < 100; ++k) damaged[at(rng)] = static_cast<char>(rng() % 256);
    }
    if (damaged == original) continue;
    write_bytes(dir / "checkpoint.h5", damaged);
    const std::string e = resume_error();
    EXPECT_NE(e.find((dir / "checkpoint.h5").string()), std::string::npos) << "seed " << seed << ": " << e;
    EXPECT_NE(e.find("damaged"), std::string::npos) << "seed " << seed << ": " << e;
  }
}

TEST_F(DamagedRunFolder, a_cut_checkpoint_is_refused) {
  const std::string original = read_bytes(dir / "checkpoint.h5");
  write_bytes(dir / "checkpoint.h5", original.substr(0, original.size() / 2));
  EXPECT_NE(resume_error().find("truncated"), std::string::npos);
}

// Overwrites element `index` of an int64 dataset in place (HDF5 keeps the user block).
void poke_int64(const fs::path& file, const char* dataset, hsize_t index, std::int64_t value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t space = H5Dget_space(d);
  H5Sselect_elements(space, H5S_SELECT_SET, 1, &index);
  const hsize_t one = 1;
  const hid_t mem = H5Screate_simple(1, &one, nullptr);
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_INT64, mem, space, H5P_DEFAULT, &value), 0);
  H5Sclose(mem);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

TEST_F(DamagedRunFolder, a_restamped_checksum_is_what_gouge_writes) {
  const std::string before = read_bytes(dir / "checkpoint.h5");
  testing::restamp_checksum(dir / "checkpoint.h5");
  EXPECT_EQ(read_bytes(dir / "checkpoint.h5"), before);
}

TEST_F(DamagedRunFolder, indices_that_do_not_fit_are_refused_before_use_naming_the_file) {
  const struct {
    const char* dataset;
    std::int64_t value;
    const char* said;
  } cases[] = {{"/pairs/i", 4617339055137527718, "/pairs"},
               {"/pairs/j", -3, "/pairs"},
               {"/cell/ranges", 99999999, "/cell/ranges"},
               {"/particles/id", 1, "twice"},
               {"/bonds/id_i", 0, ""}};  // (no bonds in this cell: the last case is skipped)
  const std::string original = read_bytes(dir / "checkpoint.h5");
  for (const auto& c : cases) {
    if (std::string(c.said).empty()) continue;
    write_bytes(dir / "checkpoint.h5", original);
    poke_int64(dir / "checkpoint.h5", c.dataset, 0, c.value);
    testing::restamp_checksum(dir / "checkpoint.h5");
    const std::string e = resume_error();
    EXPECT_NE(e.find((dir / "checkpoint.h5").string()), std::string::npos) << c.dataset << ": " << e;
    EXPECT_NE(e.find(c.said), std::string::npos) << c.dataset << ": " << e;
  }
}

void replace_in_file(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = read_bytes(file);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  write_bytes(file, text);
}

TEST_F(DamagedRunFolder, an_edited_config_is_refused_naming_the_key_and_both_values) {
  const std::string original = read_bytes(dir / "config.toml");
  const struct {
    const char *from, *to, *said;
  } edits[] = {{"\nfriction = 0.5 ", "\nfriction = 0.6 ", "material.friction = 0.5 in the checkpoint, 0.6 now"},
               {"seed = 42 ", "seed = 43 ", "seed = 42 in the checkpoint, 43 now"},
               {"particles = 400 ", "particles = 401 ", "cell.particles = 400 in the checkpoint, 401 now"},
               {"normal_stress_pa = 1.5e7 ", "normal_stress_pa = 2e7 ",
                "loading.normal_stress_pa = 15000000 in the checkpoint, 20000000 now"}};
  for (const auto& edit : edits) {
    write_bytes(dir / "config.toml", original);
    replace_in_file(dir / "config.toml", edit.from, edit.to);
    const std::string e = resume_error();
    EXPECT_NE(e.find(edit.said), std::string::npos) << e;
    EXPECT_NE(e.find((dir / "config.toml").string()), std::string::npos) << e;
  }
  // what may change: the strain to stop at, the output
  write_bytes(dir / "config.toml", original);
  replace_in_file(dir / "config.toml", "shear_strain = 0.05", "shear_strain = 0.06");
  replace_in_file(dir / "config.toml", "timeseries_every_steps = 100", "timeseries_every_steps = 50");
  EXPECT_EQ(resume_error(), "");
}

TEST_F(DamagedRunFolder, a_cut_or_edited_timeseries_is_refused_with_the_line) {
  const std::string original = read_bytes(dir / "timeseries.csv");
  write_bytes(dir / "timeseries.csv", original.substr(0, original.size() / 2));
  std::string e = resume_error();
  EXPECT_NE(e.find("timeseries.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("rows are missing"), std::string::npos) << e;
  // a cell of line 5 made garbage
  std::string edited = original;
  std::size_t at = 0;
  for (int line = 1; line < 5; ++line) at = edited.find('\n', at) + 1;
  const std::size_t comma = edited.find(',', at);
  edited.replace(comma + 1, 3, "x!?");
  write_bytes(dir / "timeseries.csv", edited);
  e = resume_error();
  EXPECT_NE(e.find("timeseries.csv:5: column 'time_s' is 'x!?"), std::string::npos) << e;
  // rows written after the checkpoint (a crash after it) are cut off, the rest kept
  write_bytes(dir / "timeseries.csv", original + "987654321,1,shear,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n");
  EXPECT_EQ(resume_error(), "");
  const std::string resumed = read_bytes(dir / "timeseries.csv");
  EXPECT_EQ(resumed.substr(0, original.size()), original);
  EXPECT_EQ(resumed.find("\n987654321,"), std::string::npos);
}

TEST(FailedRun, a_run_that_fails_before_its_first_checkpoint_keeps_its_folder_saying_why) {
  const fs::path dir = testing::fresh_folder("failed-early");
  SimulationConfig config = testing::small_cell_config(0.05);
  config.loading.compaction_max_steps = 2000;  // (compaction takes longer: the run fails)
  config.loading.compaction_chunk_steps = 1000;
  EXPECT_THROW(start_run(config, dir, quiet()), Error);
  ASSERT_TRUE(fs::exists(dir / "run_status.json"));
  const RunStatus s = read_run_status(dir / "run_status.json");
  EXPECT_EQ(s.state, "failed");
  EXPECT_NE(s.message.find("compaction did not reach"), std::string::npos) << s.message;
  EXPECT_TRUE(fs::exists(dir / "config.toml"));
  // a second start in it names the failed run
  try {
    start_run(config, dir, quiet());
    ADD_FAILURE() << "started in a failed run's folder";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("failed"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

std::vector<std::string> snapshot_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir / "snapshots")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CarryOn, a_finished_run_carried_on_to_a_larger_strain_gives_the_bits_of_the_longer_run) {
  SimulationConfig shorter = testing::small_cell_config(0.02);
  shorter.output.snapshot_every_strain = 0.015;  // (the closing snapshot at 0.02 is extra)
  SimulationConfig longer = shorter;
  longer.run.shear_strain = 0.04;
  const fs::path carried = testing::fresh_folder("carried"), straight = testing::fresh_folder("straight");
  ASSERT_EQ(start_run(shorter, carried, quiet()).state, "finished");
  const auto again = resume_run(parse_config_toml(carried / "config.toml"), carried, quiet());
  EXPECT_TRUE(again.nothing_to_do);
  const RunSummary a = resume_run(parse_config_toml(carried / "config.toml", {"run.shear_strain=0.04"}), carried, quiet());
  const RunSummary b = start_run(longer, straight, quiet());
  ASSERT_EQ(a.state, "finished");
  EXPECT_FALSE(a.nothing_to_do);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(testing::read_file(carried / "timeseries.csv"), testing::read_file(straight / "timeseries.csv"));
  EXPECT_EQ(snapshot_names(carried), snapshot_names(straight));
  const ShearCell ca = read_checkpoint_cell(carried / "checkpoint.h5"), cb = read_checkpoint_cell(straight / "checkpoint.h5");
  EXPECT_EQ(ca.particles.position_m, cb.particles.position_m);
  EXPECT_EQ(ca.particles.velocity_m_per_s, cb.particles.velocity_m_per_s);
  // config.toml now says the strain it was carried on to
  EXPECT_EQ(parse_config_toml(carried / "config.toml").run.shear_strain, 0.04);
  fs::remove_all(carried);
  fs::remove_all(straight);
}

}  // namespace
}  // namespace gouge
