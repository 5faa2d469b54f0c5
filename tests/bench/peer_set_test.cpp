// gouge bench's peers: the --peers list, a row for a peer that could not run, and the ratios
// to each peer and to the fastest one (hand-picked medians with known quotients).
#include <gtest/gtest.h>

#include "bench/bench_report.h"
#include "bench/peer_set.h"
#include "core/error.h"

namespace gouge::bench {
namespace {

std::vector<std::string> names(const std::vector<PeerSpec>& peers) {
  std::vector<std::string> out;
  for (const auto& p : peers) out.push_back(p.name);
  return out;
}

TEST(PeerList, DefaultIsAllThreeWithTheClassicLammpsStyle) {
  EXPECT_EQ(names(all_peers()), (std::vector<std::string>{"liggghts", "lammps-granular", "lammps-classic"}));
  EXPECT_EQ(all_peers()[2].label, "LAMMPS (gran/hertz/history)");
  EXPECT_EQ(all_peers()[2].extra_args, (std::vector<std::string>{"-var", "pstyle", "classic"}));
  EXPECT_EQ(all_peers()[1].extra_args, (std::vector<std::string>{"-var", "pstyle", "granular"}));
  EXPECT_EQ(names(parse_peer_list("all")), names(all_peers()));
}

TEST(PeerList, KeepsTheTableOrderAndAcceptsNone) {
  EXPECT_EQ(names(parse_peer_list("lammps-classic,liggghts")),
            (std::vector<std::string>{"liggghts", "lammps-classic"}));
  EXPECT_TRUE(parse_peer_list("none").empty());
}

TEST(PeerList, UnknownNamesAreAnErrorNamingTheOptionAndTheChoices) {
  try {
    parse_peer_list("liggghts,lammps");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--peers: unknown peer 'lammps'"), std::string::npos) << m;
    EXPECT_NE(m.find("lammps-classic"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_peer_list(""), Error);
}

ThroughputSample at(double rate) {
  ThroughputSample s;
  s.particles = 5280;
  s.steps = 100;
  s.particle_steps_per_second = rate;
  s.cpu_share = 1.0;
  return s;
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
  r.series.push_back({"gouge", "0.1.0", 1, {at(9e6)}, "", WorkerKind::threads});
  r.series.push_back(peer("LIGGGHTS", 1, {at(6e6)}));
  r.series.push_back(peer("LAMMPS (granular)", 1, {}, "not installed: lmp not in PATH\n(Debian: ...)"));
  r.series.push_back(peer("LAMMPS (gran/hertz/history)", 1, {at(7.5e6)}));
  r.series.push_back({"gouge", "0.1.0", 2, {at(16e6)}, "", WorkerKind::threads});
  r.series.push_back(peer("LIGGGHTS", 2, {at(8e6)}));
  r.series.push_back(peer("LAMMPS (granular)", 2, {}, "not installed: lmp not in PATH\n(Debian: ...)"));
  r.series.push_back(peer("LAMMPS (gran/hertz/history)", 2, {at(10e6)}));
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

}  // namespace
}  // namespace gouge::bench
