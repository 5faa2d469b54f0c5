// gouge bench: reading the peers' logs, medians, and the printed table; the child processes
// (core/child_process) that bench and campaign start.
#include <gtest/gtest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "bench/bench_report.h"
#include "bench/peer_runs.h"
#include "bench/throughput_sample.h"
#include "bench/worker_counts.h"
#include "core/child_process.h"
#include "core/error.h"

namespace gouge::bench {
namespace {

namespace fs = std::filesystem;

TEST(LoopTime, ParsesTheLiggghtsAndLammpsLine) {
  const auto t = parse_loop_time_line(
      "Loop time of 16.3081 on 1 procs for 20000 steps with 5280 atoms, finish time Sat Dec 12 09:28:31 2026");
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(t->seconds, 16.3081);
  EXPECT_EQ(t->procs, 1);
  EXPECT_EQ(t->steps, 20000);
  EXPECT_EQ(t->atoms, 5280);
  const auto lammps = parse_loop_time_line("Loop time of 3.517e-06 on 2 procs for 0 steps with 5280 atoms");
  ASSERT_TRUE(lammps);
  EXPECT_DOUBLE_EQ(lammps->seconds, 3.517e-06);
  EXPECT_EQ(lammps->procs, 2);
  EXPECT_FALSE(parse_loop_time_line("Pair  time (%) = 13.5089 (82.8352)"));
}

TEST(LoopTime, TakesTheLastLineOfALog) {
  const fs::path log = fs::temp_directory_path() / "gouge_bench_test_log.txt";
  {
    std::ofstream out(log);
    out << "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2022-01-26-19:42:32 by buildd, git commit unknown)\n"
        << "Loop time of 3.5e-06 on 1 procs for 0 steps with 5280 atoms\n"
        << "Loop time of 1.6592 on 1 procs for 2000 steps with 5280 atoms\n"
        << "Loop time of 16.4901 on 1 procs for 20000 steps with 5280 atoms\n"
        << "BENCH_RESULT: steps=20000 atoms=5280\n";
  }
  const auto t = last_loop_time(log);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->steps, 20000);
  EXPECT_DOUBLE_EQ(t->seconds, 16.4901);
  EXPECT_EQ(short_version(version_banner(log)), "LIGGGHTS-PUBLIC 3.8.0");
  fs::remove(log);
  EXPECT_FALSE(last_loop_time(log));
}

TEST(ShortVersion, LammpsBanner) {
  EXPECT_EQ(short_version("LAMMPS (29 Sep 2021 - Update 2)"), "29 Sep 2021 - Update 2");
  EXPECT_EQ(short_version("something else"), "something else");
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({}), 0.0);
}

TEST(ThroughputSample, RoundTripsThroughJson) {
  ThroughputSample s;
  s.particles = 5280;
  s.steps = 20000;
  s.wall_seconds = 12.5;
  s.particle_steps_per_second = 5280.0 * 20000 / 12.5;
  s.mean_contacts = 11400.5;
  s.contacts_per_second = 11400.5 * 20000 / 12.5;
  s.cpu_share = 0.98;
  s.peak_rss_bytes = 22 << 20;
  s.log = "x.log";
  const ThroughputSample back = sample_from_json(to_json(s));
  EXPECT_EQ(back.particles, s.particles);
  EXPECT_EQ(back.steps, s.steps);
  EXPECT_DOUBLE_EQ(back.particle_steps_per_second, s.particle_steps_per_second);
  EXPECT_DOUBLE_EQ(back.mean_contacts, s.mean_contacts);
  EXPECT_EQ(back.peak_rss_bytes, s.peak_rss_bytes);
  EXPECT_EQ(back.log, s.log);
}

ThroughputSample sample_at(double rate) {
  ThroughputSample s;
  s.particles = 5280;
  s.steps = 20000;
  s.particle_steps_per_second = rate;
  s.cpu_share = 1.0;
  return s;
}

TEST(ResultsTable, ShowsMediansAndTheRatio) {
  BenchResults r;
  r.settings.gouge_threads = r.settings.peer_ranks = {1};
  r.settings.repeats = 3;
  auto sample = sample_at;
  r.series.push_back({"gouge", "0.1.0", 1, {sample(9e6), sample(8e6), sample(10e6)}, "", WorkerKind::threads});
  r.series.push_back({"LIGGGHTS", "LIGGGHTS-PUBLIC 3.8.0", 1, {sample(6e6), sample(2e6), sample(6.4e6)}, "",
                      WorkerKind::ranks});
  const std::string table = results_table(r);
  EXPECT_NE(table.find("9.000e+06"), std::string::npos) << table;
  EXPECT_NE(table.find("6.000e+06"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 1 thread / LIGGGHTS 1 rank: 1.50"), std::string::npos) << table;
  const auto json = results_json(r);
  EXPECT_DOUBLE_EQ(json["ratios_of_medians"][0]["gouge_over_peer"].get<double>(), 1.5);
  EXPECT_EQ(json["series"][1]["samples"].size(), 3u);
}

TEST(ResultsTable, RanksAgainstPeerRanksAndTheSpeedUpOverOneRank) {
  // Hand-picked medians: gouge 1 rank 8e6, 2 ranks 15e6 (1.875x); LAMMPS 1 rank 4e6, 2 ranks 6e6.
  BenchResults r;
  r.settings.gouge_ranks = r.settings.peer_ranks = {1, 2};
  r.series.push_back({"gouge", "0.1.0", 1, {sample_at(8e6), sample_at(7e6), sample_at(9e6)}, "", WorkerKind::ranks});
  r.series.push_back({"LAMMPS", "29 Sep 2021 - Update 2", 1, {sample_at(4e6)}, "", WorkerKind::ranks});
  r.series.push_back({"gouge", "0.1.0", 2, {sample_at(15e6), sample_at(1e6), sample_at(16e6)}, "", WorkerKind::ranks});
  r.series.push_back({"LAMMPS", "29 Sep 2021 - Update 2", 2, {sample_at(6e6)}, "", WorkerKind::ranks});
  const std::string table = results_table(r);
  EXPECT_NE(table.find("gouge 1 rank / LAMMPS 1 rank: 2.00"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 2 ranks / LAMMPS 2 ranks: 2.50"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 2 ranks / gouge 1 rank: 1.88"), std::string::npos) << table;
  EXPECT_EQ(table.find("1 thread"), std::string::npos) << "no thread series here:\n" << table;
  EXPECT_EQ(table.find("2 threads"), std::string::npos) << "no thread series here:\n" << table;
  const auto json = results_json(r);
  ASSERT_EQ(json["gouge_speed_ups"].size(), 1u);
  EXPECT_DOUBLE_EQ(json["gouge_speed_ups"][0]["over_one"].get<double>(), 15e6 / 8e6);
  EXPECT_EQ(json["gouge_speed_ups"][0]["workers_are"], "ranks");
  EXPECT_EQ(json["ratios_of_medians"][1]["gouge_workers_are"], "ranks");
  EXPECT_EQ(json["series"][0]["workers_are"], "MPI ranks");
}

TEST(ResultsTable, ThreadsAndRanksAreSeparateSeriesAtTheSameCount) {
  // gouge 2 threads (10e6) and gouge 2 ranks (12e6) both against LIGGGHTS 2 ranks (5e6); no
  // speed-up without a 1-worker series of the same kind.
  BenchResults r;
  r.settings.gouge_threads = r.settings.gouge_ranks = r.settings.peer_ranks = {2};
  r.series.push_back({"gouge", "0.1.0", 2, {sample_at(10e6)}, "", WorkerKind::threads});
  r.series.push_back({"gouge", "0.1.0", 2, {sample_at(12e6)}, "", WorkerKind::ranks});
  r.series.push_back({"LIGGGHTS", "LIGGGHTS-PUBLIC 3.8.0", 2, {sample_at(5e6)}, "", WorkerKind::ranks});
  const std::string table = results_table(r);
  EXPECT_NE(table.find("gouge 2 threads / LIGGGHTS 2 ranks: 2.00"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 2 ranks / LIGGGHTS 2 ranks: 2.40"), std::string::npos) << table;
  EXPECT_EQ(table.find("speed-up"), std::string::npos) << table;
}

ThroughputSeries peer(const std::string& code, int ranks, std::vector<ThroughputSample> samples,
                      const std::string& failure = "") {
  return {code, "", ranks, std::move(samples), failure, WorkerKind::ranks};
}

TEST(PeerTable, AMissingPeerHasARowSayingWhyAndTheRatiosGoToEachAndTheFastest) {
  // gouge 1 thread 9e6, 2 threads 16e6; LIGGGHTS 6e6 / 8e6; LAMMPS classic 7.5e6 / 10e6;
  // LAMMPS granular not installed. Fastest peer: classic at both counts (1.20, 1.60).
  BenchResults r;
  r.settings.gouge_threads = r.settings.peer_ranks = {1, 2};
  r.series.push_back({"gouge", "0.1.0", 1, {sample_at(9e6)}, "", WorkerKind::threads});
  r.series.push_back(peer("LIGGGHTS", 1, {sample_at(6e6)}));
  r.series.push_back(peer("LAMMPS (granular)", 1, {}, "not installed: lmp not in PATH\n(Debian: ...)"));
  r.series.push_back(peer("LAMMPS (gran/hertz/history)", 1, {sample_at(7.5e6)}));
  r.series.push_back({"gouge", "0.1.0", 2, {sample_at(16e6)}, "", WorkerKind::threads});
  r.series.push_back(peer("LIGGGHTS", 2, {sample_at(8e6)}));
  r.series.push_back(peer("LAMMPS (granular)", 2, {}, "not installed: lmp not in PATH\n(Debian: ...)"));
  r.series.push_back(peer("LAMMPS (gran/hertz/history)", 2, {sample_at(10e6)}));
  const std::string table = results_table(r);
  std::size_t rows = 0;
  for (auto at = table.find("LAMMPS (granular)"); at != std::string::npos; at = table.find("LAMMPS (granular)", at + 1)) {
    const std::string line = table.substr(at, table.find('\n', at) - at);
    EXPECT_NE(line.find("not installed: lmp not in PATH"), std::string::npos) << line;
    EXPECT_EQ(line.find("Debian"), std::string::npos) << "only the first line in the row: " << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2u) << table;
  EXPECT_NE(table.find("gouge 1 thread / LIGGGHTS 1 rank: 1.50"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 2 threads / LIGGGHTS 2 ranks: 2.00"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 1 thread / LAMMPS (gran/hertz/history) 1 rank: 1.20"), std::string::npos) << table;
  EXPECT_NE(table.find("gouge 1 thread / fastest peer at 1 rank (LAMMPS (gran/hertz/history)): 1.20"),
            std::string::npos) << table;
  EXPECT_NE(table.find("gouge 2 threads / fastest peer at 2 ranks (LAMMPS (gran/hertz/history)): 1.60"),
            std::string::npos) << table;
  EXPECT_EQ(table.find("/ LAMMPS (granular)"), std::string::npos) << "no ratio to a peer not measured:\n" << table;

  const auto json = results_json(r);
  EXPECT_EQ(json["format_version"], 3);
  EXPECT_EQ(json["series"][2]["status"], "not installed: lmp not in PATH");
  EXPECT_EQ(json["series"][1]["status"], "measured");
  ASSERT_EQ(json["ratios_to_the_fastest_peer"].size(), 2u);
  EXPECT_EQ(json["ratios_to_the_fastest_peer"][1]["fastest_peer"], "LAMMPS (gran/hertz/history)");
  EXPECT_DOUBLE_EQ(json["ratios_to_the_fastest_peer"][1]["gouge_over_fastest_peer"].get<double>(), 1.6);
  EXPECT_EQ(json["ratios_of_medians"].size(), 4u);  // 2 peers measured x 2 counts
}

// The runs of one round come minutes apart: the ratio round by round pairs gouge's k-th run
// with the peer's k-th, where the ratio of the medians may take them from different spells.
TEST(PeerTable, RatiosRoundByRoundPairTheRunsOfEachRound) {
  BenchResults r;
  r.settings.gouge_threads = r.settings.peer_ranks = {1, 2};
  // round 1 in a slow spell for gouge, round 2 in a slow one for the peer: medians 15 / 8
  r.series.push_back({"gouge", "0.1.0", 1, {sample_at(10e6), sample_at(15e6), sample_at(16e6)}, "", WorkerKind::threads});
  r.series.push_back(peer("LAMMPS (gran/hertz/history)", 1, {sample_at(8e6), sample_at(5e6), sample_at(8e6)}));
  // a peer run that failed: no pairing of unequal series
  r.series.push_back({"gouge", "0.1.0", 2, {sample_at(20e6), sample_at(22e6)}, "", WorkerKind::threads});
  r.series.push_back(peer("LAMMPS (gran/hertz/history)", 2, {sample_at(10e6)}, "failed: exit status 1"));
  const std::string table = results_table(r);
  // 10/8 = 1.25, 15/5 = 3, 16/8 = 2: median 2; the medians give 15/8 = 1.875
  EXPECT_NE(table.find("gouge 1 thread / LAMMPS (gran/hertz/history) 1 rank: 1.88 (round by round 2.00)"),
            std::string::npos) << table;
  EXPECT_NE(table.find("gouge 1 thread / fastest peer at 1 rank (LAMMPS (gran/hertz/history)): 1.88 (round by round 2.00)"),
            std::string::npos) << table;
  EXPECT_NE(table.find("gouge 2 threads / LAMMPS (gran/hertz/history) 2 ranks: 2.10\n"), std::string::npos) << table;
  const auto json = results_json(r);
  EXPECT_DOUBLE_EQ(json["ratios_of_medians"][0]["round_by_round"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(json["ratios_to_the_fastest_peer"][0]["round_by_round"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(json["ratios_of_medians"][1]["round_by_round"].get<double>(), 0.0);
}

TEST(WorkerCounts, RanksAloneMeasureRanksOnly) {
  const WorkerCounts c = worker_counts({1, 2}, false, {2, 1});
  EXPECT_TRUE(c.gouge_threads.empty());
  EXPECT_EQ(c.gouge_ranks, (std::vector<int>{2, 1}));
  EXPECT_EQ(c.peer_ranks, (std::vector<int>{1, 2}));
}

TEST(WorkerCounts, DefaultThreadsWithoutRanksAndBothWhenBothGiven) {
  EXPECT_EQ(worker_counts({1, 2}, false, {}).gouge_threads, (std::vector<int>{1, 2}));
  EXPECT_TRUE(worker_counts({1, 2}, false, {}).gouge_ranks.empty());
  const WorkerCounts both = worker_counts({4}, true, {2, 1});
  EXPECT_EQ(both.gouge_threads, (std::vector<int>{4}));
  EXPECT_EQ(both.peer_ranks, (std::vector<int>{1, 2, 4}));  // each count once, ascending
}

TEST(WorkerCounts, BadCountsNameTheOption) {
  auto message = [](const std::vector<int>& t, bool given, const std::vector<int>& r) {
    try {
      worker_counts(t, given, r);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({1}, false, {0, 2}).find("--ranks: 0 is not a rank count"), std::string::npos);
  EXPECT_NE(message({-1}, true, {}).find("--threads: -1 is not a thread count"), std::string::npos);
  EXPECT_NE(message({}, true, {}).find("at least one count"), std::string::npos);
}

TEST(ChildProcess, ReportsExitCodeAndOutput) {
  const fs::path out = fs::temp_directory_path() / "gouge_bench_test_child.txt";
  ChildCommand c;
  c.argv = {"sh", "-c", "echo hello; exit 3"};
  c.output_file = out;
  const ChildResult r = run_child(c);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(r.succeeded());
  EXPECT_NE(tail_of_file(out).find("hello"), std::string::npos);
  fs::remove(out);
}

TEST(ChildProcess, KillsARunPastItsTimeout) {
  ChildCommand c;
  c.argv = {"sleep", "30"};
  c.timeout_s = 0.2;
  const ChildResult r = run_child(c);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.succeeded());
  EXPECT_LT(r.wall_seconds, 10.0);
}

TEST(ChildProcess, AppendsToItsLogSetsItsEnvironmentAndRunsInItsFolder) {
  // What the campaign's children need (append, OMP_NUM_THREADS) and the peers' (a folder).
  const fs::path dir = fs::temp_directory_path() / "gouge_bench_test_child_dir";
  fs::create_directories(dir);
  const fs::path log = dir / "log.txt";
  std::ofstream(log) << "before\n";
  ChildCommand c;
  c.argv = {"sh", "-c", "echo threads=$OMP_NUM_THREADS; pwd"};
  c.output_file = log;
  c.append_output = true;
  c.environment = {"OMP_NUM_THREADS=3"};
  c.working_dir = dir;
  ASSERT_TRUE(run_child(c).succeeded());
  const std::string text = tail_of_file(log);
  EXPECT_EQ(text.rfind("before\nthreads=3\n", 0), 0u) << text;
  EXPECT_NE(text.find(fs::canonical(dir).string()), std::string::npos) << text;
  fs::remove_all(dir);
}

// The bench keeps a run on N workers on N CPUs: the child, and what it starts, runs on those.
TEST(ChildProcess, RunsOnTheCpusItIsGiven) {
  const std::vector<int> ours = cpus_of_this_process();
  ASSERT_FALSE(ours.empty());
  const fs::path out = fs::temp_directory_path() / "gouge_bench_test_child_cpus.txt";
  ChildCommand c;
  c.argv = {"sh", "-c", "sh -c 'grep Cpus_allowed_list /proc/self/status'"};
  c.output_file = out;
  c.cpus = {ours.back()};
  ASSERT_TRUE(run_child(c).succeeded());
  EXPECT_NE(tail_of_file(out).find(fmt::format("Cpus_allowed_list:\t{}\n", ours.back())), std::string::npos)
      << tail_of_file(out);
  // without: ours
  c.cpus.clear();
  ASSERT_TRUE(run_child(c).succeeded());
  if (ours.size() > 1) {
    EXPECT_EQ(tail_of_file(out).find(fmt::format("Cpus_allowed_list:\t{}\n", ours.back())), std::string::npos)
        << tail_of_file(out);
  }
  fs::remove(out);
  c.cpus = {-1};
  EXPECT_THROW(run_child(c), Error);
}

TEST(ResultsTable, SaysWhetherTheRunsWereKeptOnTheFirstCpus) {
  BenchResults r;
  r.settings.gouge_threads = r.settings.peer_ranks = {1};
  r.settings.cpus = {0, 1};
  EXPECT_NE(results_table(r).find("kept on the first N of CPUs 0,1"), std::string::npos) << results_table(r);
  EXPECT_EQ(results_json(r)["settings"]["pinned"], true);
  r.settings.pinned = false;
  EXPECT_NE(results_table(r).find("left to the scheduler on CPUs 0,1"), std::string::npos) << results_table(r);
}

TEST(ChildProcess, AProgramThatCannotRunIsAnErrorNamingIt) {
  ChildCommand c;
  c.argv = {"gouge-no-such-program", "x"};
  EXPECT_THROW(run_child(c), Error);
  c.argv = {"sh"};
  c.program = "/nonexistent/gouge";
  try {
    run_child(c);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start"), std::string::npos) << e.what();
  }
}

TEST(FindExecutable, FindsShAndNotNonsense) {
  EXPECT_TRUE(find_executable("sh"));
  EXPECT_FALSE(find_executable("no-such-program-gouge-bench"));
}

}  // namespace
}  // namespace gouge::bench
