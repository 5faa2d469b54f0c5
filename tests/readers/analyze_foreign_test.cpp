// `gouge analyze --format ...` end to end on the real LIGGGHTS fixtures: the same numbers as
// `gouge convert` followed by `gouge analyze RUN` (an independent path through the HDF5 files),
// numbers the test derives from the dump itself, the run folder of -o, and the option errors.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "reader_test_support.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::reader_data;

// The same foreign-input options for convert and analyze.
std::string liggghts_input() {
  return " --format liggghts --contacts '" + reader_data("liggghts").string() +
         "/contacts_a_*.dump' --columns 'id force contactPoint' --particles " +
         reader_data("liggghts/atoms.dump").string() + " --plate-types 2 --timestep 5e-8";
}

// Runs `gouge ARGS` with stdout into `out` and stderr into `err`; the exit status.
int gouge(const std::string& args, const fs::path& out, const fs::path& err) {
  const std::string cmd = std::string(GOUGE_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  return std::system(cmd.c_str());
}

std::vector<json> json_lines(const fs::path& file) {
  std::vector<json> out;
  std::istringstream in(test::read_text(file));
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(json::parse(line));
  return out;
}

// A fix-print plate-force series over the fixture's steps 0..400, friction rising and falling.
fs::path write_plate_forces(const test::ScratchFolder& dir) {
  return dir.write("plate_forces.txt",
                   "# step time[s] shear_strain mu_top mu_bot\n"
                   "0 0 0 0.30 0.28\n"
                   "100 5e-6 0.001 0.36 0.34\n"
                   "200 1e-5 0.002 0.41 0.40\n"
                   "300 1.5e-5 0.003 0.38 0.37\n"
                   "400 2e-5 0.004 0.33 0.31\n");
}

TEST(AnalyzeForeign, GivesTheSameNumbersAsConvertThenAnalyze) {
  test::ScratchFolder dir;
  const fs::path forces = write_plate_forces(dir);
  const std::string input = liggghts_input() + " --plate-forces " + forces.string();
  ASSERT_EQ(gouge("convert" + input + " -o " + (dir.path() / "run").string(), dir.path() / "c.txt",
                  dir.path() / "c.err"), 0) << test::read_text(dir.path() / "c.err");
  ASSERT_EQ(gouge("analyze --json " + (dir.path() / "run").string(), dir.path() / "via_h5.jsonl",
                  dir.path() / "a.err"), 0) << test::read_text(dir.path() / "a.err");
  ASSERT_EQ(gouge("analyze --json" + input, dir.path() / "direct.jsonl", dir.path() / "d.err"), 0)
      << test::read_text(dir.path() / "d.err");

  const auto via_h5 = json_lines(dir.path() / "via_h5.jsonl");
  const auto direct = json_lines(dir.path() / "direct.jsonl");
  ASSERT_EQ(via_h5.size(), 3u);
  ASSERT_EQ(direct.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    SCOPED_TRACE("snapshot " + std::to_string(k));
    const json& a = via_h5[k];
    const json& b = direct[k];
    EXPECT_EQ(a["step"], json(200 * k));
    for (const char* key : {"step", "F_c", "K_plus_1", "F_mean", "F_max", "n_contacts", "shear_strain", "timeseries"})
      EXPECT_EQ(a[key], b[key]) << key;
    EXPECT_NE(b["timeseries"]["friction"], json(nullptr));
    // Everything else too, but the name: a file of the run folder here, the dump there.
    EXPECT_EQ(b["file"], reader_data("liggghts/contacts_a_" + std::to_string(200 * k) + ".dump").string());
    json a2 = a, b2 = b;
    a2.erase("file");
    b2.erase("file");
    EXPECT_EQ(a2, b2);
  }
}

struct BruteForcePercolation {
  double F_c = NAN;
  std::size_t spanning_size = 0;  // gouge particles of the largest spanning cluster at F_c
};

// F_c straight from the dumps: plates are type 2, split into top and bottom at the middle of
// their heights; for every distinct force F_t, strongest first, a breadth-first search over the
// gouge-gouge contacts with F >= F_t looks for a cluster touching both plates.
BruteForcePercolation brute_force_percolation(const fs::path& atoms, const fs::path& contacts) {
  std::map<long, int> plate_side;  // id -> +1 top, -1 bottom
  {
    std::map<long, double> plate_z;
    std::istringstream in(test::read_text(atoms));
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
    }
    while (std::getline(in, line) && line.rfind("ITEM:", 0) != 0) {
      long id = 0, type = 0;
      double x = 0, y = 0, z = 0;
      std::istringstream(line) >> id >> type >> x >> y >> z;
      if (type == 2) plate_z[id] = z;
    }
    double lo = 1e300, hi = -1e300;
    for (const auto& [id, z] : plate_z) lo = std::min(lo, z), hi = std::max(hi, z);
    for (const auto& [id, z] : plate_z) plate_side[id] = z > 0.5 * (lo + hi) ? 1 : -1;
  }
  struct Edge {
    long a, b;
    double F;
  };
  std::vector<Edge> edges;
  {
    std::istringstream in(test::read_text(contacts));
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: CONTACTS", 0) != 0) {
    }
    while (std::getline(in, line)) {
      long i = 0, j = 0, periodic = 0;
      double fx = 0, fy = 0, fz = 0;
      if (std::istringstream(line) >> i >> j >> periodic >> fx >> fy >> fz)
        edges.push_back({i, j, std::sqrt(fx * fx + fy * fy + fz * fz)});
    }
  }
  std::set<double, std::greater<>> thresholds;
  for (const Edge& e : edges) thresholds.insert(e.F);
  for (double F_t : thresholds) {
    std::map<long, std::vector<long>> adjacent;
    std::map<long, int> touches;  // bit 1: top, bit 2: bottom
    for (const Edge& e : edges) {
      if (e.F < F_t) continue;
      const bool plate_a = plate_side.count(e.a), plate_b = plate_side.count(e.b);
      if (plate_a && plate_b) continue;
      if (plate_a || plate_b) {
        const long grain = plate_a ? e.b : e.a, plate = plate_a ? e.a : e.b;
        touches[grain] |= plate_side[plate] > 0 ? 1 : 2;
        adjacent[grain];
      } else {
        adjacent[e.a].push_back(e.b);
        adjacent[e.b].push_back(e.a);
      }
    }
    BruteForcePercolation found;
    std::set<long> seen;
    for (const auto& [start, unused] : adjacent) {
      if (seen.count(start)) continue;
      std::vector<long> queue{start};
      seen.insert(start);
      int mask = 0;
      for (std::size_t h = 0; h < queue.size(); ++h) {
        if (const auto t = touches.find(queue[h]); t != touches.end()) mask |= t->second;
        for (long w : adjacent.at(queue[h]))
          if (seen.insert(w).second) queue.push_back(w);
      }
      if (mask == 3) {
        found.F_c = F_t;
        found.spanning_size = std::max(found.spanning_size, queue.size());
      }
    }
    if (!std::isnan(found.F_c)) return found;
  }
  return {};
}

// What the test can count in the dump itself: rows, plate-plate rows, the force magnitudes.
TEST(AnalyzeForeign, ContactCountsAndForcesMatchTheDumpLines) {
  std::set<long> plate_ids;  // type 2 in the particle dump
  {
    std::istringstream in(test::read_text(reader_data("liggghts/atoms.dump")));
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
    }
    while (std::getline(in, line) && line.rfind("ITEM:", 0) != 0) {
      long id = 0, type = 0;
      std::istringstream(line) >> id >> type;
      if (type == 2) plate_ids.insert(id);
    }
  }
  ASSERT_EQ(plate_ids.size(), 36u);
  std::size_t rows = 0, plate_plate = 0;
  double F_sum = 0, F_max = 0;
  {
    std::istringstream in(test::read_text(reader_data("liggghts/contacts_a_400.dump")));
    std::string line;
    while (std::getline(in, line) && line.rfind("ITEM: CONTACTS", 0) != 0) {
    }
    while (std::getline(in, line)) {
      long i = 0, j = 0, periodic = 0;
      double fx = 0, fy = 0, fz = 0;
      if (!(std::istringstream(line) >> i >> j >> periodic >> fx >> fy >> fz)) continue;
      ++rows;
      if (plate_ids.count(i) && plate_ids.count(j)) {
        ++plate_plate;
        continue;
      }
      const double F = std::sqrt(fx * fx + fy * fy + fz * fz);
      F_sum += F;
      F_max = std::max(F_max, F);
    }
  }
  ASSERT_GT(rows, 100u);

  test::ScratchFolder dir;
  ASSERT_EQ(gouge("analyze --json" + liggghts_input(), dir.path() / "out.jsonl", dir.path() / "err.txt"), 0)
      << test::read_text(dir.path() / "err.txt");
  const auto lines = json_lines(dir.path() / "out.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  const json& s = lines[2];
  EXPECT_EQ(s["step"], 400);
  EXPECT_EQ(s["source"], "liggghts");
  EXPECT_EQ(s["n_particles"], 126);
  EXPECT_EQ(s["n_contacts"], rows - plate_plate);
  EXPECT_EQ(s["n_force_contacts"], rows - plate_plate);
  EXPECT_NEAR(s["F_max"].get<double>(), F_max, 1e-12 * F_max);
  EXPECT_NEAR(s["F_mean"].get<double>(), F_sum / double(rows - plate_plate), 1e-12 * F_max);
  const BruteForcePercolation brute = brute_force_percolation(
      reader_data("liggghts/atoms.dump"), reader_data("liggghts/contacts_a_400.dump"));
  ASSERT_FALSE(std::isnan(brute.F_c)) << "the fixture percolates";
  EXPECT_NEAR(s["F_c"].get<double>(), brute.F_c, 1e-12 * brute.F_c);
  EXPECT_EQ(s["K_plus_1"].get<std::size_t>(), brute.spanning_size);
}

TEST(AnalyzeForeign, OutputFolderHoldsTheAnalysisFilesAndTheConvertedRun) {
  test::ScratchFolder dir;
  const fs::path forces = write_plate_forces(dir);
  const std::string input = liggghts_input() + " --plate-forces " + forces.string();
  // Both folders are called "run", so that even the run name in Table 2 is the same.
  const fs::path direct = dir.path() / "direct/run", converted = dir.path() / "converted/run";
  ASSERT_EQ(gouge("analyze -q" + input + " -o " + direct.string(), dir.path() / "d.txt", dir.path() / "d.err"), 0)
      << test::read_text(dir.path() / "d.err");
  for (const char* f : {"per_snapshot.csv", "snapshots.jsonl", "summary_table2.csv", "summary_table2.md",
                        "correlations.csv", "network/snapshot_000000000400.json"})
    EXPECT_TRUE(fs::is_regular_file(direct / "analysis" / f)) << f;
  for (const char* f : {"snapshots/snapshot_000000000000.h5", "snapshots/snapshot_000000000200.h5",
                        "snapshots/snapshot_000000000400.h5", "timeseries.csv"})
    EXPECT_TRUE(fs::is_regular_file(direct / f)) << f;

  // The folder is the one `gouge convert` writes, and its analysis the one `gouge analyze` writes.
  ASSERT_EQ(gouge("convert" + input + " -o " + converted.string(), dir.path() / "c.txt", dir.path() / "c.err"), 0);
  ASSERT_EQ(gouge("analyze -q " + converted.string(), dir.path() / "a.txt", dir.path() / "a.err"), 0);
  EXPECT_EQ(test::read_text(direct / "timeseries.csv"), test::read_text(converted / "timeseries.csv"));
  for (const char* f : {"per_snapshot.csv", "snapshots.jsonl", "summary_table2.csv", "summary_table2.md",
                        "correlations.csv", "network/snapshot_000000000200.json"})
    EXPECT_EQ(test::read_text(direct / "analysis" / f), test::read_text(converted / "analysis" / f)) << f;
  // Friction was joined: the lag-0 correlations have all three snapshots.
  EXPECT_NE(test::read_text(direct / "analysis/correlations.csv").find("F_c,friction,pearson,0,3,"),
            std::string::npos);
}

TEST(AnalyzeForeign, TableOutputSaysNothingWasWrittenWithoutOutputFolder) {
  test::ScratchFolder dir;
  ASSERT_EQ(gouge("analyze" + liggghts_input(), dir.path() / "out.txt", dir.path() / "err.txt"), 0)
      << test::read_text(dir.path() / "err.txt");
  const std::string out = test::read_text(dir.path() / "out.txt");
  EXPECT_NE(out.find("Table 2 (3 snapshots"), std::string::npos) << out;
  EXPECT_NE(out.find("No files written"), std::string::npos) << out;
}

// Each bad command line exits with an error that names the option.
void expect_refused(const std::string& args, std::initializer_list<std::string> parts) {
  test::ScratchFolder dir;
  EXPECT_NE(gouge(args, dir.path() / "out.txt", dir.path() / "err.txt"), 0) << args;
  const std::string err = test::read_text(dir.path() / "err.txt");
  for (const std::string& p : parts) EXPECT_NE(err.find(p), std::string::npos) << "'" << err << "' lacks '" << p << "'";
}

TEST(AnalyzeForeign, BadOptionsAreRefusedNamingTheOption) {
  const std::string particles = " --particles " + reader_data("liggghts/atoms.dump").string();
  const std::string contacts = " --contacts " + reader_data("liggghts/contacts_a_0.dump").string() +
                               " --columns 'id force contactPoint'";
  expect_refused("analyze --format liggghts --plate-types 2" + particles, {"--contacts"});
  expect_refused("analyze --format liggghts --plate-types 2" + contacts, {"--particles"});
  expect_refused("analyze --format liggghts" + contacts + particles, {"no boundary given", "--plate-types"});
  expect_refused("analyze --format liggghts --plate-types two" + contacts + particles, {"--plate-types", "two"});
  expect_refused("analyze --format liggghts --plate-types 2 --normal-axis w" + contacts + particles,
                 {"--normal-axis", "'w'"});
  expect_refused("analyze --format liggghts --plate-types 2 --box 0 1 0 1 1 0" + contacts + particles, {"--box"});
  expect_refused("analyze --format liggghts --plate-types 2 --contacts 'nowhere/*.dump'" + particles,
                 {"nowhere/*.dump", "no file matches"});
  expect_refused("analyze --format gromacs --plate-types 2" + contacts + particles, {"--format", "gromacs", "liggghts"});
  expect_refused("analyze --plate-types 2" + contacts + particles, {"--contacts", "only with --format"});
  expect_refused("analyze " + reader_data("liggghts/atoms.dump").string() + " --plate-types 2",
                 {"--plate-types", "only with --format"});
  expect_refused("analyze --format liggghts --plate-types 2 somewhere" + contacts + particles,
                 {"somewhere", "--contacts"});
  expect_refused("analyze --format liggghts --plate-types 2" + contacts + particles + " --contacts " +
                     reader_data("liggghts/contacts_a_0.dump").string(),
                 {"--contacts", "step 0 is in both", "contacts_a_0.dump"});
  expect_refused("analyze", {"paths"});
  expect_refused("analyze -o out " + reader_data("liggghts/atoms.dump").string(), {"-o", "only with --format"});
}

}  // namespace
}  // namespace gouge
