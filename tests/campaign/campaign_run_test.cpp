// `gouge campaign` end to end on examples/campaign_quick.toml (three tiny runs): runs are
// executed as child processes, a stopped run resumes from its checkpoint with the same bits as
// an uninterrupted one, a second invocation skips finished runs, a failed run is reported while
// the others go on, SIGTERM stops the runs with a checkpoint, and the tables hold one row per
// run with the values recomputed here from each run's own files.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>

#include <toml++/toml.h>

#include "../config/temp_folder.h"
#include "campaign_test_support.h"

namespace fs = std::filesystem;
using namespace gouge::test;

namespace {

const fs::path quick = examples_dir / "campaign_quick.toml";

std::vector<std::string> quick_run_names() {
  std::vector<std::string> names;
  const toml::table root = toml::parse_file(quick.string());
  for (const auto& r : *root["run"].as_array()) names.push_back(r.as_table()->get("name")->value_or(std::string()));
  return names;
}

// Friction statistics recomputed from timeseries.csv: the shear-stage rows at strain >= from.
struct Stats {
  double mean = NAN, std = NAN;
  std::size_t n = 0;
};

Stats friction_from_timeseries(const fs::path& csv, double from) {
  std::vector<double> mu;
  for (const auto& row : read_csv(csv).rows)
    if (row.at("stage") == "shear" && std::stod(row.at("shear_strain")) >= from)
      mu.push_back(std::stod(row.at("friction")));
  Stats s;
  s.n = mu.size();
  if (mu.empty()) return s;
  double sum = 0;
  for (double m : mu) sum += m;
  s.mean = sum / double(s.n);
  double sq = 0;
  for (double m : mu) sq += (m - s.mean) * (m - s.mean);
  if (s.n > 1) s.std = std::sqrt(sq / double(s.n - 1));
  return s;
}

void expect_close(const std::string& cell, double value, double rel = 2e-5) {
  ASSERT_FALSE(cell.empty());
  EXPECT_NEAR(std::stod(cell), value, rel * std::abs(value) + 1e-12) << cell;
}

std::string small_cell_overrides(const std::string& extra) {
  return "[\"cell.particles=200\", \"cell.length_x_diameters=6\", \"cell.width_y_diameters=4\", "
         "\"cell.initial_solid_fraction=0.35\", \"output.timeseries_every_steps=50\", "
         "\"output.snapshot_every_steps=1400\", \"output.snapshot_from_strain=0.005\", "
         "\"output.checkpoint_every_steps=1000\"" + extra + "]";
}

}  // namespace

TEST(Campaign, RunsResumesSkipsAndTabulatesEveryRun) {
  TempFolder tmp;
  const fs::path out = tmp.path() / "quick", log = tmp.path() / "log.txt";
  const auto names = quick_run_names();
  ASSERT_GE(names.size(), 2u);

  // 1. Every run stops (with a checkpoint) after 3000 steps: still compacting.
  EXPECT_EQ(run_gouge({"campaign", quick.string(), "-o", out.string(), "--stop-after-steps", "3000"}, log), 1)
      << read_text(log);
  auto status = status_by_run(out);
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    EXPECT_EQ(status[name]["action"], "started");
    EXPECT_EQ(read_json(out / "runs" / name / "run_status.json")["state"], "stopped");
    EXPECT_TRUE(fs::exists(out / "runs" / name / "checkpoint.h5"));
  }

  // 2. The same command continues them to the end.
  ASSERT_EQ(run_gouge({"campaign", quick.string(), "-o", out.string()}, log), 0) << read_text(log);
  status = status_by_run(out);
  for (const auto& name : names) {
    SCOPED_TRACE(name);
    EXPECT_EQ(std::string(status[name]["action"]).rfind("resumed", 0), 0u) << status[name]["action"];
    EXPECT_EQ(status[name]["state"], "finished");
  }

  // The stopped-and-resumed run has the bits of one that never stopped.
  {
    const toml::table root = toml::parse_file(quick.string());
    const auto& first = *(*root["run"].as_array())[0].as_table();
    std::vector<std::string> args{"run", (examples_dir / first["config"].value_or(std::string())).string(),
                                  "-o", (tmp.path() / "reference").string(), "--threads", "1", "-q"};
    for (const auto& s : *first["set"].as_array()) {
      args.push_back("--set");
      args.push_back(s.value_or(std::string()));
    }
    ASSERT_EQ(run_gouge(args, log), 0) << read_text(log);
    EXPECT_EQ(read_text(tmp.path() / "reference" / "timeseries.csv"),
              read_text(out / "runs" / names[0] / "timeseries.csv"));
  }

  // Table 1: one row per run, in the file's order, friction recomputed from timeseries.csv.
  const double from = toml::parse_file(quick.string())["campaign"]["steady_state_strain"].value_or(0.2);
  const Csv t1 = read_csv(out / "table1.csv");
  ASSERT_EQ(t1.rows.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    SCOPED_TRACE(names[k]);
    const auto& row = t1.rows[k];
    EXPECT_EQ(row.at("run"), names[k]);
    EXPECT_EQ(row.at("state"), "finished");
    const Stats s = friction_from_timeseries(out / "runs" / names[k] / "timeseries.csv", from);
    ASSERT_GT(s.n, 10u);
    expect_close(row.at("friction_mean"), s.mean);
    expect_close(row.at("friction_std"), s.std);
    EXPECT_EQ(std::stoul(row.at("friction_samples")), s.n);
    EXPECT_FALSE(row.at("paper_friction_mean").empty());  // the paper's value beside it
  }

  // Table 2: one row per run; snapshots and K+1 recomputed from the run's per-snapshot file.
  const Csv t2 = read_csv(out / "table2.csv");
  ASSERT_EQ(t2.rows.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    SCOPED_TRACE(names[k]);
    const Csv per = read_csv(out / "runs" / names[k] / "analysis" / "per_snapshot.csv");
    std::size_t n = 0;
    double sum_k = 0, sum_f = 0;
    for (const auto& r : per.rows) {
      if (r.at("stage") != "shear") continue;
      ++n;
      sum_k += std::stod(r.at("K_plus_1"));
      sum_f += std::stod(r.at("F_mean"));
    }
    std::size_t files = 0;
    for (const auto& e : fs::directory_iterator(out / "runs" / names[k] / "snapshots")) files += e.path().extension() == ".h5";
    EXPECT_EQ(n, files);
    ASSERT_GE(n, 3u);
    EXPECT_EQ(std::stoul(t2.rows[k].at("snapshots")), n);
    expect_close(t2.rows[k].at("Kp1_mean"), sum_k / double(n));
    expect_close(t2.rows[k].at("F_mean_n"), sum_f / double(n));
  }
  // Statements: F_c > F_mean and the friction drops of K+1 recounted from per_snapshot.csv.
  const Csv st = read_csv(out / "statements.csv");
  ASSERT_EQ(st.rows.size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    SCOPED_TRACE(names[k]);
    const Csv per = read_csv(out / "runs" / names[k] / "analysis" / "per_snapshot.csv");
    std::size_t above = 0, drops = 0, rises = 0;
    double previous_mu = NAN, previous_k = NAN;
    for (const auto& r : per.rows) {
      if (r.at("stage") != "shear") continue;
      const double mu = std::stod(r.at("friction")), kp1 = std::stod(r.at("K_plus_1"));
      above += std::stod(r.at("F_c")) > std::stod(r.at("F_mean"));
      if (mu < previous_mu) {
        ++drops;
        rises += kp1 > previous_k;
      }
      previous_mu = mu;
      previous_k = kp1;
    }
    EXPECT_EQ(st.rows[k].at("run"), names[k]);
    EXPECT_EQ(std::stoul(st.rows[k].at("Fc_above_F_mean")), above);
    EXPECT_EQ(std::stoul(st.rows[k].at("Kp1_drops")), drops);
    EXPECT_EQ(std::stoul(st.rows[k].at("Kp1_rises")), rises);
    const double linearity = std::stod(st.rows[k].at("kp1_linearity"));
    EXPECT_TRUE(linearity >= 0.0 && linearity <= 1.0) << linearity;
  }
  EXPECT_TRUE(fs::exists(out / "statements.md"));
  EXPECT_TRUE(fs::exists(out / "table1.md") && fs::exists(out / "table2.md") &&
              fs::exists(out / "figs_s1_s2.csv") && fs::exists(out / "figs_7_8.csv"));
  const std::string page = read_text(out / "campaign_report.html");
  EXPECT_NE(page.find("gouge campaign"), std::string::npos);
  EXPECT_EQ(page.find("__GOUGE_DATA__"), std::string::npos);

  // 3. A third invocation has nothing to run and leaves the runs alone.
  const auto checkpoint_time = fs::last_write_time(out / "runs" / names[0] / "checkpoint.h5");
  ASSERT_EQ(run_gouge({"campaign", quick.string(), "-o", out.string(), "--no-analysis"}, log), 0) << read_text(log);
  status = status_by_run(out);
  for (const auto& name : names) EXPECT_EQ(status[name]["action"], "skipped (finished)") << name;
  EXPECT_EQ(fs::last_write_time(out / "runs" / names[0] / "checkpoint.h5"), checkpoint_time);
}

TEST(Campaign, AFailedRunIsReportedAndTheOthersGoOn) {
  TempFolder tmp;
  const fs::path out = tmp.path() / "out", log = tmp.path() / "log.txt";
  const std::string config = (examples_dir / "om015.toml").string();
  // "bad" cannot converge in its compaction budget: it fails after its first checkpoints.
  const fs::path file = tmp.write("c.toml",
      "[campaign]\njobs = 2\nsteady_state_strain = 0.02\n"
      "[[run]]\nname = \"good\"\nconfig = \"" + config + "\"\nset = " +
      small_cell_overrides(", \"run.shear_strain=0.03\"") + "\n"
      "[[run]]\nname = \"bad\"\nconfig = \"" + config + "\"\nset = " +
      small_cell_overrides(", \"loading.compaction_chunk_steps=500\", \"loading.compaction_max_steps=600\"") + "\n");
  EXPECT_EQ(run_gouge({"campaign", file.string(), "-o", out.string()}, log), 1) << read_text(log);
  auto status = status_by_run(out);
  EXPECT_EQ(status["good"]["state"], "finished");
  EXPECT_EQ(status["bad"]["state"], "failed");
  EXPECT_NE(std::string(status["bad"]["message"]).find("compaction_max_steps"), std::string::npos);
  EXPECT_NE(read_text(log).find("bad: FAILED"), std::string::npos) << read_text(log);
  const Csv t1 = read_csv(out / "table1.csv");
  ASSERT_EQ(t1.rows.size(), 2u);
  EXPECT_FALSE(t1.rows[0].at("friction_mean").empty());
  EXPECT_TRUE(t1.rows[1].at("friction_mean").empty());
  EXPECT_EQ(t1.rows[1].at("state"), "failed");

  // Not retried by default; --retry-failed starts it from scratch (and it fails again).
  EXPECT_EQ(run_gouge({"campaign", file.string(), "-o", out.string(), "--no-analysis"}, log), 1);
  status = status_by_run(out);
  EXPECT_EQ(std::string(status["bad"]["action"]).rfind("failed before", 0), 0u);
  EXPECT_EQ(status["good"]["action"], "skipped (finished)");
  EXPECT_EQ(run_gouge({"campaign", file.string(), "-o", out.string(), "--no-analysis", "--retry-failed"}, log), 1);
  EXPECT_EQ(status_by_run(out)["bad"]["action"], "restarted (failed before)");
}

TEST(Campaign, SigtermStopsTheRunsWithACheckpointAndTheyResume) {
  TempFolder tmp;
  const fs::path out = tmp.path() / "out", log = tmp.path() / "log.txt";
  const fs::path file = tmp.write("c.toml",
      "[[run]]\nname = \"long\"\nconfig = \"" + (examples_dir / "om015.toml").string() + "\"\nset = " +
      small_cell_overrides(", \"run.shear_strain=5\"") + "\n");
  const pid_t campaign = spawn_gouge({"campaign", file.string(), "-o", out.string(), "--no-analysis"}, log);
  // Wait until the run shears, then stop the campaign as a batch system would.
  const fs::path ts = out / "runs" / "long" / "timeseries.csv";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline &&
         read_text(ts).find(",shear,") == std::string::npos)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_NE(read_text(ts).find(",shear,"), std::string::npos) << read_text(log);
  ::kill(campaign, SIGTERM);
  EXPECT_EQ(wait_exit_code(campaign), 130) << read_text(log);
  const auto stopped = read_json(out / "runs" / "long" / "run_status.json");
  EXPECT_EQ(stopped["state"], "stopped");
  const double strain = stopped["shear_strain"];
  EXPECT_GT(strain, 0.0);
  EXPECT_LT(strain, 5.0);

  // The same command continues from the checkpoint (here for 1000 steps only).
  EXPECT_EQ(run_gouge({"campaign", file.string(), "-o", out.string(), "--no-analysis",
                       "--stop-after-steps", "1000"}, log), 1) << read_text(log);
  auto status = status_by_run(out);
  EXPECT_EQ(std::string(status["long"]["action"]).rfind("resumed", 0), 0u) << status["long"]["action"];
  const auto again = read_json(out / "runs" / "long" / "run_status.json");
  EXPECT_EQ(again["state"], "stopped");
  EXPECT_GT(double(again["shear_strain"]), strain);
}

// A killed run (no chance to write its status) still says where its last checkpoint stands,
// which is what `gouge campaign --list` shows.
TEST(Campaign, AKilledRunsStatusIsItsLastCheckpoint) {
  TempFolder tmp;
  const fs::path dir = tmp.path() / "long", log = tmp.path() / "log.txt";
  const pid_t run = spawn_gouge(long_tiny_run(dir, 1000), log);
  const fs::path status_file = dir / "run_status.json";
  const auto strain_now = [&] {
    try {
      return double(read_json(status_file).value("shear_strain", 0.0));
    } catch (...) {  // not written yet
      return 0.0;
    }
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && strain_now() <= 0.0)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(run, SIGKILL);  // no handler runs: the status is what the last checkpoint wrote
  EXPECT_EQ(wait_exit_code(run), 128 + SIGKILL) << read_text(log);
  const auto status = read_json(status_file);
  EXPECT_EQ(status["state"], "running");
  const std::int64_t step = status["step"];
  EXPECT_GT(step, 0);
  EXPECT_EQ(step % 1000, 0) << "a checkpoint step (checkpoint_every_steps = 1000)";
  EXPECT_GT(double(status["shear_strain"]), 0.0);
  EXPECT_LT(double(status["shear_strain"]), 5.0);
}

TEST(Campaign, BadCampaignFilesNameTheFileLineAndKey) {
  TempFolder tmp;
  const fs::path log = tmp.path() / "log.txt";
  const std::string config = (examples_dir / "om015.toml").string();
  const auto error_of = [&](const std::string& text) {
    const fs::path f = tmp.write("bad.toml", text);
    fs::remove(log);
    EXPECT_EQ(run_gouge({"campaign", f.string(), "-o", (tmp.path() / "o").string()}, log), 1);
    return read_text(log);
  };
  std::string e = error_of("[campaign]\njobz = 2\n[[run]]\nname = \"a\"\nconfig = \"" + config + "\"\n");
  EXPECT_NE(e.find("bad.toml:2:1: unknown key campaign.jobz (did you mean jobs?)"), std::string::npos) << e;
  e = error_of("[[run]]\nname = \"a\"\nconfig = \"nowhere.toml\"\n");
  EXPECT_NE(e.find("bad.toml:3:1: run.config:"), std::string::npos) << e;
  EXPECT_NE(e.find("not found"), std::string::npos) << e;
  e = error_of("[[run]]\nname = \"a\"\nconfig = \"" + config + "\"\nset = [\"cell.particlez=3\"]\n");
  EXPECT_NE(e.find("run a: --set cell.particlez=3: unknown key"), std::string::npos) << e;
  e = error_of("[[run]]\nname = \"a b\"\nconfig = \"" + config + "\"\n");
  EXPECT_NE(e.find("run.name \"a b\""), std::string::npos) << e;
  e = error_of("[[run]]\nname = \"a\"\nconfig = \"" + config + "\"\n[[run]]\nname = \"a\"\nconfig = \"" + config + "\"\n");
  EXPECT_NE(e.find("run name a is used twice"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(tmp.path() / "o"));
}
