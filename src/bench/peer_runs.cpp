#include "bench/peer_runs.h"

#include <fmt/format.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace gouge::bench {

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void copy_atomically(const fs::path& from, const fs::path& to) {
  write_atomically(to, [&](const fs::path& tmp) {
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing);
  });
}

fs::path prepare_dir(const fs::path& work_dir) { return work_dir / "prepare"; }

}  // namespace

std::optional<LoopTime> parse_loop_time_line(const std::string& line) {
  static const std::regex pattern(
      R"(Loop time of ([0-9.eE+-]+) on ([0-9]+) procs for ([0-9]+) steps with ([0-9]+) atoms)");
  std::smatch m;
  if (!std::regex_search(line, m, pattern)) return std::nullopt;
  LoopTime t;
  t.seconds = std::stod(m[1].str());
  t.procs = std::stoi(m[2].str());
  t.steps = std::stoll(m[3].str());
  t.atoms = std::stoll(m[4].str());
  return t;
}

std::optional<LoopTime> last_loop_time(const fs::path& log) {
  std::ifstream in(log);
  std::optional<LoopTime> last;
  std::string line;
  while (std::getline(in, line))
    if (auto t = parse_loop_time_line(line)) last = t;
  return last;
}

std::string version_banner(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);
  return line;
}

PeerRun run_peer_bench(const PeerBench& bench, const std::optional<fs::path>& mpirun, int ranks,
                       std::int64_t warmup_steps, std::int64_t steps, const fs::path& run_dir,
                       double timeout_s, const std::vector<int>& cpus) {
  fs::remove_all(run_dir);
  fs::create_directories(run_dir);
  ChildCommand command;
  if (ranks > 1) {
    if (!mpirun) throw Error(fmt::format("{} ranks need mpirun, which is not in PATH", ranks));
    command.argv = {mpirun->string(), "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
  }
  const fs::path log = run_dir / "log.bench";
  for (const std::string& a :
       {bench.executable.string(), std::string("-in"), fs::absolute(bench.deck).string(),
        std::string("-var"), std::string("sigma"), std::string(kPeerNormalStress),
        std::string("-var"), std::string("nwarm"), std::to_string(warmup_steps),
        std::string("-var"), std::string("nbench"), std::to_string(steps),
        std::string("-var"), std::string("datafile"), fs::absolute(bench.data_file).string(),
        std::string("-log"), fs::absolute(log).string()})
    command.argv.push_back(a);
  for (const auto& a : bench.extra_args) command.argv.push_back(a);
  command.working_dir = run_dir;
  command.output_file = run_dir / "screen.txt";
  command.timeout_s = timeout_s;
  command.cpus = cpus;
  command.die_with_parent = true;  // a killed bench leaves no run behind (mpirun passes it on)
  const ChildResult result = run_child(command);
  const auto loop = last_loop_time(log);
  if (!result.succeeded() || !loop || loop->steps != steps || loop->procs != ranks || loop->seconds <= 0)
    throw Error(fmt::format("{}{} (log {})\n{}", result.describe(), loop ? "" : ", no Loop time line",
                            log.string(), tail_of_file(fs::exists(log) ? log : command.output_file)));
  PeerRun run;
  run.version = version_banner(log);
  ThroughputSample& s = run.sample;
  s.particles = loop->atoms;
  s.steps = loop->steps;
  s.wall_seconds = loop->seconds;
  s.particle_steps_per_second = static_cast<double>(loop->atoms) * loop->steps / loop->seconds;
  // of the whole process (start-up and warm-up included): a rough sign of host contention
  s.cpu_share = result.cpu_seconds / (result.wall_seconds * ranks);
  s.peak_rss_bytes = result.peak_rss_bytes;
  s.ranks = ranks;
  s.log = log.string();
  return run;
}

LiggghtsStatePreparation::LiggghtsStatePreparation(const fs::path& liggghts,
                                                   const fs::path& peers_liggghts_dir,
                                                   const fs::path& work_dir, double timeout_s)
    : m_peers_dir(peers_liggghts_dir), m_work_dir(work_dir) {
  const fs::path deck = peers_liggghts_dir / "shear.in";
  if (!fs::exists(deck)) throw Error("no LIGGGHTS deck at " + deck.string());
  fs::create_directories(work_dir);
  const fs::path kept_deck = work_dir / "shear.in";
  if (fs::exists(work_dir / "sheared.data") && fs::exists(kept_deck) &&
      read_text(kept_deck) == read_text(deck))
    return;  // made before from the same deck
  fs::remove(kept_deck);  // written last, when the new state is complete
  const fs::path dir = prepare_dir(work_dir);
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(deck, dir / "shear.in");
  ChildCommand command;
  command.argv = {liggghts.string(), "-in", "shear.in", "-var", "sigma", kPeerNormalStress,
                  "-var", "nshear", kPeerShearSteps, "-log", "log.shear"};
  command.working_dir = dir;
  command.output_file = dir / "screen.txt";
  command.timeout_s = timeout_s;
  command.die_with_parent = true;
  m_process.emplace(ChildProcess::start(command));
}

fs::path LiggghtsStatePreparation::finish() {
  const fs::path state = m_work_dir / "sheared.data";
  if (!m_process) return state;
  const ChildResult result = m_process->wait();
  m_process.reset();
  const fs::path dir = prepare_dir(m_work_dir);
  const bool done = read_text(dir / "log.shear").find("DONE: final strain") != std::string::npos;
  if (!result.succeeded() || !done || !fs::exists(dir / "sheared.data"))
    throw Error(fmt::format("LIGGGHTS shear.in (making the sheared state) failed ({}); its log {}:\n{}",
                            result.describe(), (dir / "log.shear").string(),
                            tail_of_file(dir / "screen.txt")));
  copy_atomically(dir / "sheared.data", state);
  copy_atomically(dir / "shear.in", m_work_dir / "shear.in");
  return state;
}

}  // namespace gouge::bench
