#pragma once
// Helpers of the campaign tests: run the gouge binary, read CSV and JSON files back.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gouge::test {

inline const std::filesystem::path source_dir = GOUGE_SOURCE_DIR;
inline const std::filesystem::path examples_dir = source_dir / "examples";

// Starts `gouge ARGS...` with stdout and stderr to `log`; returns its pid.
inline pid_t spawn_gouge(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> all{GOUGE_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(GOUGE_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

inline int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// `gouge run` of a 200-grain om015 cell into `dir` that shears for long (strain 5), with these
// snapshot and checkpoint intervals: a run to stop or kill while it runs.
inline std::vector<std::string> long_tiny_run(const std::filesystem::path& dir, int checkpoint_every_steps) {
  std::vector<std::string> args{"run", (examples_dir / "om015.toml").string(), "-o", dir.string()};
  for (const std::string s : {"cell.particles=200", "cell.length_x_diameters=6", "cell.width_y_diameters=4",
                              "cell.initial_solid_fraction=0.35", "output.snapshot_every_steps=0",
                              "run.shear_strain=5"}) {
    args.push_back("--set");
    args.push_back(s);
  }
  args.push_back("--set");
  args.push_back("output.checkpoint_every_steps=" + std::to_string(checkpoint_every_steps));
  return args;
}

inline int run_gouge(const std::vector<std::string>& args, const std::filesystem::path& log) {
  return wait_exit_code(spawn_gouge(args, log));
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json read_json(const std::filesystem::path& p) { return nlohmann::json::parse(read_text(p)); }

struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

inline Csv read_csv(const std::filesystem::path& p) {
  Csv csv;
  std::ifstream in(p);
  std::string line;
  const auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream s(l);
    std::string cell;
    while (std::getline(s, cell, ',')) f.push_back(cell);
    if (!l.empty() && l.back() == ',') f.push_back("");
    return f;
  };
  if (!std::getline(in, line)) return csv;
  csv.header = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < csv.header.size(); ++k) row[csv.header[k]] = k < f.size() ? f[k] : "";
    csv.rows.push_back(row);
  }
  return csv;
}

// The [[run]] entries of the campaign's status file, by name.
inline std::map<std::string, nlohmann::json> status_by_run(const std::filesystem::path& out) {
  std::map<std::string, nlohmann::json> m;
  const nlohmann::json status = read_json(out / "campaign_status.json");
  for (const auto& r : status["runs"]) m[r["name"].get<std::string>()] = r;
  return m;
}

}  // namespace gouge::test
