#include "campaign/slurm_options.h"

#include <fmt/format.h>

#include <regex>

#include "core/error.h"

namespace gouge::campaign {

std::optional<long> slurm_time_limit_seconds(const std::string& text) {
  // sbatch(1), --time: the forms Slurm accepts, days before a dash.
  static const std::regex with_days(R"(^(\d+)-(\d+)(?::(\d+)(?::(\d+))?)?$)");
  static const std::regex without_days(R"(^(\d+)(?::(\d+)(?::(\d+))?)?$)");
  std::smatch m;
  const auto number = [&](int k) { return m[k].matched ? std::stol(m[k].str()) : 0L; };
  if (text.size() > 20) return std::nullopt;
  if (std::regex_match(text, m, with_days))
    return ((number(1) * 24 + number(2)) * 60 + number(3)) * 60 + number(4);
  if (std::regex_match(text, m, without_days)) {
    if (m[3].matched) return (number(1) * 60 + number(2)) * 60 + number(3);  // HH:MM:SS
    return number(1) * 60 + number(2);                                      // MM or MM:SS
  }
  return std::nullopt;
}

void check_slurm_options(const SlurmOptions& o) {
  if (o.ranks < 1) throw Error(fmt::format("--ranks {}: expected at least 1", o.ranks));
  if (o.chain < 0) throw Error(fmt::format("--chain {}: expected 0 or more", o.chain));
  if (o.signal_before_limit_s < 0 || o.signal_before_limit_s > 65535)
    throw Error(fmt::format("--signal-before-limit {}: expected 0 to 65535 seconds (sbatch --signal)",
                            o.signal_before_limit_s));
  if (o.time_limit.empty()) return;
  const auto limit = slurm_time_limit_seconds(o.time_limit);
  if (!limit || *limit <= 0)
    throw Error(fmt::format("--time {}: expected a Slurm time limit: MM, MM:SS, HH:MM:SS, D-HH, "
                            "D-HH:MM or D-HH:MM:SS", o.time_limit));
  if (o.signal_before_limit_s >= *limit)
    throw Error(fmt::format("--signal-before-limit {} s is not shorter than --time {} ({} s): "
                            "give a shorter warning, e.g. --signal-before-limit {}",
                            o.signal_before_limit_s, o.time_limit, *limit, *limit / 4));
}

}  // namespace gouge::campaign
