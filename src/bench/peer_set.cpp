#include "bench/peer_set.h"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "core/error.h"

namespace gouge::bench {

const std::vector<PeerSpec>& all_peers() {
  static const std::vector<PeerSpec> peers{
      {"liggghts", "LIGGGHTS", "liggghts", "liggghts", {}},
      {"lammps-granular", "LAMMPS (granular)", "lmp", "lammps", {"-var", "pstyle", "granular"}},
      {"lammps-classic", "LAMMPS (gran/hertz/history)", "lmp", "lammps", {"-var", "pstyle", "classic"}},
  };
  return peers;
}

std::vector<PeerSpec> parse_peer_list(const std::string& list) {
  if (list == "none") return {};
  if (list == "all") return all_peers();
  std::vector<std::string> names;
  std::stringstream in(list);
  for (std::string name; std::getline(in, name, ',');) {
    const auto known = std::find_if(all_peers().begin(), all_peers().end(),
                                    [&](const PeerSpec& p) { return p.name == name; });
    if (known == all_peers().end())
      throw Error(fmt::format("--peers: unknown peer '{}' (give a comma-separated list of liggghts, "
                              "lammps-granular, lammps-classic; or all, or none)", name));
    names.push_back(name);
  }
  if (names.empty()) throw Error("--peers: empty list (give e.g. liggghts,lammps-granular, or none)");
  std::vector<PeerSpec> out;
  for (const auto& p : all_peers())
    if (std::find(names.begin(), names.end(), p.name) != names.end()) out.push_back(p);
  return out;
}

}  // namespace gouge::bench
