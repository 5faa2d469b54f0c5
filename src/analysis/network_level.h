#pragma once
// Which force network of breakable grains the percolation measures are taken on (docs/
// analysis.md, "Force networks of breakable grains"): the particles with their contacts only
// (what the analysis always measures), the particles with contacts and intact bonds, or the
// fragments (each a node, the resultant contact force between two fragments an edge).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/fragments.h"
#include "analysis/snapshot_analysis.h"

namespace gouge::analysis {

enum class NetworkLevel { contacts, particles, fragments };

// "contacts" / "particles" / "fragments".
const char* network_level_name(NetworkLevel level);
// Throws gouge::Error naming the text and the three names for anything else.
NetworkLevel parse_network_level(const std::string& text);

struct NetworkLevelAnalysis {
  NetworkLevel level = NetworkLevel::contacts;
  SnapshotAnalysis analysis;  // the nodes are this level's (particles, or fragments)
  // Gouge particles in the largest spanning cluster at F_c (K+1 counts nodes: at the fragment
  // level, fragments); 0 when nothing spans.
  std::uint64_t K_plus_1_particles = 0;
  std::size_t bond_edges = 0;         // particles: bonds that became edges
  std::size_t internal_contacts = 0;  // fragments: contacts inside one fragment (no edge)
};

// fragments: find_fragments(snapshot), needed at NetworkLevel::fragments only (found here
// when null).
NetworkLevelAnalysis analyze_network_level(const Snapshot& snapshot, NetworkLevel level,
                                           const AnalysisOptions& options,
                                           const FragmentSet* fragments = nullptr);

// The columns of analysis/network_levels.csv after step, time_s and shear_strain and before
// file (docs/analysis-files.md), and one level's cells for them (comma-separated, no comma at
// either end).
std::string network_level_csv_header(const AnalysisOptions& options);
std::string network_level_csv_cells(const NetworkLevelAnalysis& level);

// The "network_levels" array of a snapshots.jsonl line: one object a level, its main numbers.
nlohmann::json network_levels_json(const std::vector<NetworkLevelAnalysis>& levels);

}  // namespace gouge::analysis
