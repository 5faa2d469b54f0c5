#pragma once
// Which peer codes `gouge bench` measures (--peers): LIGGGHTS on its deck and LAMMPS on its
// deck with two contact styles, each its own series. All three by default.
#include <string>
#include <vector>

namespace gouge::bench {

struct PeerSpec {
  std::string name;        // as --peers spells it: "liggghts", "lammps-granular", "lammps-classic"
  std::string label;       // the series' code in the table: "LIGGGHTS", "LAMMPS (granular)", ...
  std::string executable;  // looked up in PATH: "liggghts", "lmp"
  std::string deck_folder; // under the peers' folder: "liggghts", "lammps" (bench.in there)
  std::vector<std::string> extra_args;  // e.g. -var pstyle classic
};

// The default set, in the order of the table.
const std::vector<PeerSpec>& all_peers();

// "liggghts,lammps-classic" (any order, each once; table order kept), "all", or "none".
// Throws Error naming --peers and the known names for anything else.
std::vector<PeerSpec> parse_peer_list(const std::string& list);

}  // namespace gouge::bench
