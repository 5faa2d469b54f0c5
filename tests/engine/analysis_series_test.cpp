// The in-run analysis (analysis.every_steps, RUN_DIR/analysis_series.csv): rows on the time
// series' step grid, each equal to what `gouge analyze` finds in the snapshot of its step, the
// run's other outputs unchanged by it, the same bytes after a resume; bad values refused.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "analysis/friction_drops.h"
#include "analysis/snapshot_measures.h"
#include "core/error.h"
#include "engine/checkpoint.h"
#include "engine/friction_drop_trigger.h"
#include "engine/shear_cell_run.h"
#include "gouge_command.h"
#include "small_run.h"

namespace gouge {
namespace {

namespace fs = std::filesystem;

// A CSV file as rows of cells by column name (no quoting: gouge's tables have none).
struct Table {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = line.find(',', at);
    cells.push_back(line.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (comma == std::string::npos) return cells;
    at = comma + 1;
  }
}

Table read_table(const fs::path& path) {
  std::istringstream in(testing::read_file(path));
  Table t;
  std::string line;
  std::getline(in, line);
  t.header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    EXPECT_EQ(cells.size(), t.header.size()) << path << ": " << line;
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < cells.size() && k < t.header.size(); ++k) row[t.header[k]] = cells[k];
    t.rows.push_back(row);
  }
  return t;
}

SimulationConfig series_config(std::int64_t every_steps, double shear_strain = 0.004) {
  SimulationConfig c = testing::small_cell_config(shear_strain);
  c.output.timeseries_every_steps = 20;
  c.output.snapshot_every_steps = 200;
  c.analysis.every_steps = every_steps;
  return c;
}

RunControl quiet() {
  RunControl q;
  q.progress = false;
  return q;
}

void expect_same_particles(const fs::path& a, const fs::path& b) {
  const ShearCell ca = read_checkpoint_cell(a), cb = read_checkpoint_cell(b);
  ASSERT_EQ(ca.particles.size(), cb.particles.size());
  for (std::size_t k = 0; k < ca.particles.size(); ++k) {
    ASSERT_EQ(ca.particles.position_m[k], cb.particles.position_m[k]) << "particle " << k;
    ASSERT_EQ(ca.particles.velocity_m_per_s[k], cb.particles.velocity_m_per_s[k]) << "particle " << k;
    ASSERT_EQ(ca.particles.angular_velocity_rad_per_s[k], cb.particles.angular_velocity_rad_per_s[k]);
  }
}

std::int64_t step_of(const std::map<std::string, std::string>& row) { return std::stoll(row.at("step")); }

// One run with the series every 40 steps, one without: the series' rows, their join with
// timeseries.csv, and the other outputs with the same bytes.
TEST(AnalysisSeries, rows_on_the_time_series_grid_and_the_other_outputs_unchanged) {
  const auto on = testing::fresh_folder("series_on"), off = testing::fresh_folder("series_off");
  const RunSummary s = start_run(series_config(40), on, quiet());
  ASSERT_EQ(s.state, "finished");
  ASSERT_EQ(start_run(series_config(0), off, quiet()).steps, s.steps);
  EXPECT_FALSE(fs::exists(off / "analysis_series.csv"));
  ASSERT_TRUE(fs::exists(on / "analysis_series.csv"));

  const Table series = read_table(on / "analysis_series.csv");
  std::vector<std::string> expected_header = {"step", "time_s", "shear_strain"};
  for (const auto& name : analysis::snapshot_measure_names({})) expected_header.push_back(name);
  EXPECT_EQ(series.header, expected_header);
  // every multiple of 40 from the first step on, each once, in order
  ASSERT_EQ(static_cast<std::int64_t>(series.rows.size()), s.steps / 40);
  for (std::size_t k = 0; k < series.rows.size(); ++k) EXPECT_EQ(step_of(series.rows[k]), 40 * std::int64_t(k + 1));
  // each joins a row of timeseries.csv with the same step, time and strain
  const Table ts = read_table(on / "timeseries.csv");
  std::map<std::int64_t, std::map<std::string, std::string>> ts_by_step;
  for (const auto& r : ts.rows) ts_by_step[step_of(r)] = r;
  for (const auto& r : series.rows) {
    const auto found = ts_by_step.find(step_of(r));
    ASSERT_NE(found, ts_by_step.end()) << "no timeseries row at step " << step_of(r);
    // (10 significant digits here, as in per_snapshot.csv; 17 in timeseries.csv)
    EXPECT_NEAR(std::stod(r.at("time_s")), std::stod(found->second.at("time_s")),
                1e-9 * std::stod(found->second.at("time_s")));
    EXPECT_NEAR(std::stod(r.at("shear_strain")), std::stod(found->second.at("shear_strain")), 1e-12);
  }
  // in shear the cell percolates: F_c and K+1 are numbers there
  const auto& last = series.rows.back();
  EXPECT_GT(std::stod(last.at("F_c")), 0.0);
  EXPECT_GT(std::stoll(last.at("K_plus_1")), 1);
  EXPECT_GE(std::stod(last.at("F_max")), std::stod(last.at("F_c")));

  // the physics does not see the option
  EXPECT_EQ(testing::read_file(on / "timeseries.csv"), testing::read_file(off / "timeseries.csv"));
  expect_same_particles(on / "checkpoint.h5", off / "checkpoint.h5");
  std::set<std::string> snapshots;
  for (const auto& e : fs::directory_iterator(off / "snapshots")) snapshots.insert(e.path().filename().string());
  ASSERT_FALSE(snapshots.empty());
  for (const auto& name : snapshots)
    EXPECT_EQ(testing::read_file(on / "snapshots" / name), testing::read_file(off / "snapshots" / name)) << name;
  fs::remove_all(on);
  fs::remove_all(off);
}

// With a row at every time-series step, every snapshot of shear has its row: the numbers equal
// those `gouge analyze` (the command) writes for that snapshot file in per_snapshot.csv.
TEST(AnalysisSeries, sample_at_a_snapshot_step_equals_gouge_analyze_of_that_snapshot) {
  // (the snapshots' steps are counted from the start of shear, wherever compaction ended: a
  // row at every step from there on, the series set on resume)
  SimulationConfig c = series_config(0);
  const auto dir = testing::fresh_folder("series_analyze");
  RunControl until_shear = quiet();
  until_shear.on_progress = [](const RunProgressReport& r) { return r.stage != "shear"; };
  ASSERT_EQ(start_run(c, dir, until_shear).state, "stopped");
  c.analysis.every_steps = 1;
  c.output.timeseries_every_steps = 1;
  ASSERT_EQ(resume_run(c, dir, quiet()).state, "finished");
  const auto r = testing::run_gouge("analyze -q " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Table series = read_table(dir / "analysis_series.csv");
  const Table analyzed = read_table(dir / "analysis" / "per_snapshot.csv");
  std::map<std::int64_t, std::map<std::string, std::string>> series_by_step;
  for (const auto& row : series.rows) series_by_step[step_of(row)] = row;
  std::size_t compared = 0;
  const std::int64_t first = step_of(series.rows.at(0));
  for (const auto& row : analyzed.rows) {
    if (step_of(row) < first) continue;  // (compaction's end, before the series began)
    const auto found = series_by_step.find(step_of(row));
    ASSERT_NE(found, series_by_step.end()) << "no series row at snapshot step " << step_of(row);
    ++compared;
    for (const auto& name : series.header) {
      ASSERT_TRUE(row.count(name)) << "per_snapshot.csv has no column " << name;
      EXPECT_EQ(found->second.at(name), row.at(name)) << "step " << step_of(row) << ", column " << name;
    }
  }
  // the snapshots of shear every 200 steps and the closing one
  EXPECT_GE(compared, 3u);
  fs::remove_all(dir);
}

// Stopped twice and resumed: the series has the bytes of the run that never stopped; rows
// written after the checkpoint (a crash) are cut off; a damaged file is refused naming it.
TEST(AnalysisSeries, resume_gives_the_same_bytes) {
  const SimulationConfig c = series_config(40);
  const auto straight = testing::fresh_folder("series_straight"), split_dir = testing::fresh_folder("series_split");
  const RunSummary whole = start_run(c, straight, quiet());
  RunControl first = quiet();
  first.stop_after_steps = whole.steps / 3;
  ASSERT_EQ(start_run(c, split_dir, first).state, "stopped");
  // a row the run wrote after its checkpoint and then crashed: the resume cuts it off
  {
    std::ofstream torn(split_dir / "analysis_series.csv", std::ios::app);
    torn << "999999,1,2,3\n";
  }
  RunControl second = quiet();
  second.stop_after_steps = whole.steps / 3;
  ASSERT_EQ(resume_run(c, split_dir, second).state, "stopped");
  ASSERT_EQ(resume_run(c, split_dir, quiet()).state, "finished");
  EXPECT_EQ(testing::read_file(straight / "analysis_series.csv"), testing::read_file(split_dir / "analysis_series.csv"));
  EXPECT_EQ(testing::read_file(straight / "timeseries.csv"), testing::read_file(split_dir / "timeseries.csv"));

  // a byte changed in a row the checkpoint covers
  const auto damaged = testing::fresh_folder("series_damaged");
  ASSERT_EQ(start_run(c, damaged, first).state, "stopped");
  std::string text = testing::read_file(damaged / "analysis_series.csv");
  const std::size_t row = text.find('\n') + 1;
  text[row] = text[row] == '9' ? '8' : '9';
  { std::ofstream(damaged / "analysis_series.csv", std::ios::binary) << text; }
  try {
    resume_run(c, damaged, quiet());
    ADD_FAILURE() << "a damaged series was resumed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("analysis_series.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("differ"), std::string::npos) << e.what();
  }
  fs::remove_all(straight);
  fs::remove_all(split_dir);
  fs::remove_all(damaged);
}

std::string config_error(const std::vector<std::string>& settings) {
  try {
    (void)parse_config_text("", "<test>", settings);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(AnalysisSeries, bad_values_are_refused_naming_the_key) {
  const std::string negative = config_error({"analysis.every_steps=-10"});
  EXPECT_NE(negative.find("analysis.every_steps"), std::string::npos) << negative;
  const std::string off_grid = config_error({"output.timeseries_every_steps=100", "analysis.every_steps=150"});
  EXPECT_NE(off_grid.find("analysis.every_steps"), std::string::npos) << off_grid;
  EXPECT_NE(off_grid.find("multiple of output.timeseries_every_steps = 100"), std::string::npos) << off_grid;
  EXPECT_EQ(config_error({"output.timeseries_every_steps=100", "analysis.every_steps=300"}), "");
  EXPECT_EQ(config_error({"analysis.every_steps=0"}), "");
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

// The trigger's rule on rows with known answers: a fall of at least the size, NaN no drop.
TEST(FrictionDropTrigger, keeps_the_rows_after_a_fall_of_at_least_the_size) {
  FrictionDropTrigger trigger(0.25, 40);
  const std::vector<double> friction = {0.5, 0.25, 0.375, 0.125, 0.0625, NAN, 0.0, 0.5, 0.2};
  const std::vector<bool> expected = {false, true, false, true, false, false, false, false, true};
  for (std::size_t k = 0; k < friction.size(); ++k) {
    TimeseriesRow row{};
    row.friction = friction[k];
    EXPECT_EQ(trigger.keep(row), expected[k]) << "row " << k;
  }
  EXPECT_EQ(trigger.steps_before(), 40);
}

// With no minimum size the trigger keeps exactly the pairs the offline analysis counts as drops.
TEST(FrictionDropTrigger, agrees_with_the_offline_drop_count) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> mu(0.3, 0.7);
  for (int series = 0; series < 50; ++series) {
    std::vector<double> friction(30), measure(30, 1.0);
    for (auto& f : friction) f = mu(random);
    if (series % 3 == 0) friction[series % 30] = NAN;
    FrictionDropTrigger trigger(0.0, 20);
    std::size_t kept = 0;
    for (double f : friction) {
      TimeseriesRow row{};
      row.friction = f;
      kept += trigger.keep(row);
    }
    EXPECT_EQ(kept, analysis::friction_drop_response("m", friction, measure).drops) << "series " << series;
  }
}

// A run with the trigger: every drop of timeseries.csv in shear has its snapshot and the one 40
// steps before (found here from timeseries.csv itself); the physics does not see it; gouge
// analyze reads the folder.
TEST(FrictionDropTrigger, a_run_writes_the_snapshots_at_and_before_each_drop) {
  SimulationConfig c = series_config(0);
  // (the friction of this short run still rises: its falls are of 1e-3 over 20 steps)
  c.output.snapshot_on_friction_drop = 0.001;
  c.output.snapshot_before_drop_steps = 40;
  const auto on = testing::fresh_folder("drops_on"), off = testing::fresh_folder("drops_off");
  ASSERT_EQ(start_run(c, on, quiet()).state, "finished");
  ASSERT_EQ(start_run(series_config(0), off, quiet()).state, "finished");
  EXPECT_EQ(testing::read_file(on / "timeseries.csv"), testing::read_file(off / "timeseries.csv"));
  expect_same_particles(on / "checkpoint.h5", off / "checkpoint.h5");

  // the drops, from the time series: consecutive shear rows, the later one 0.001 lower or more
  const Table ts = read_table(on / "timeseries.csv");
  std::set<std::int64_t> drops, shear_steps;
  const std::map<std::string, std::string>* previous = nullptr;
  std::int64_t shear_start = -1;
  for (const auto& r : ts.rows) {
    if (step_of(r) % 20 != 0) continue;  // (the closing row, off the grid: no trigger sees it)
    if (r.at("stage") != "shear" || std::stod(r.at("shear_strain")) == 0.0) { previous = nullptr; continue; }
    if (shear_start < 0) shear_start = step_of(r);
    if (previous && step_of(r) != step_of(*previous) &&
        std::stod(previous->at("friction")) - std::stod(r.at("friction")) >= 0.001)
      drops.insert(step_of(r));
    shear_steps.insert(step_of(r));
    previous = &r;
  }
  ASSERT_GE(drops.size(), 1u) << "no drop of 0.001 in the run: the test tests nothing";
  const Table triggered = read_table(on / "triggered_snapshots.csv");
  std::set<std::int64_t> at, before;
  for (const auto& r : triggered.rows) {
    EXPECT_EQ(r.at("trigger"), "friction_drop");
    const std::int64_t event = std::stoll(r.at("event_step"));
    EXPECT_TRUE(fs::exists(on / r.at("file"))) << r.at("file");
    if (r.at("role") == "at") {
      EXPECT_EQ(step_of(r), event);
      at.insert(event);
    } else {
      EXPECT_EQ(r.at("role"), "before");
      EXPECT_EQ(step_of(r), event - 40);
      before.insert(event);
    }
  }
  EXPECT_EQ(at, drops);
  // the earlier state of every drop that is 40 steps into shear or more
  for (std::int64_t d : drops) EXPECT_EQ(before.count(d), shear_steps.count(d - 40)) << "drop at step " << d;
  const auto r = testing::run_gouge("analyze -q " + on.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  fs::remove_all(on);
  fs::remove_all(off);
}

}  // namespace
}  // namespace gouge
