#include "analysis/network_level.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/analysis_json.h"
#include "analysis/bond_edges.h"
#include "analysis/csv_cell.h"
#include "analysis/fragment_network.h"
#include "core/error.h"

namespace gouge::analysis {

const char* network_level_name(NetworkLevel level) {
  switch (level) {
    case NetworkLevel::contacts: return "contacts";
    case NetworkLevel::particles: return "particles";
    case NetworkLevel::fragments: return "fragments";
  }
  return "contacts";
}

NetworkLevel parse_network_level(const std::string& text) {
  for (NetworkLevel l : {NetworkLevel::contacts, NetworkLevel::particles, NetworkLevel::fragments})
    if (text == network_level_name(l)) return l;
  throw Error("network level '" + text +
              "': expected contacts (particles, contacts only), particles (contacts and intact "
              "bonds) or fragments");
}

namespace {

// The particles of the largest spanning cluster at F_c: the 1Fc threshold's label 0.
std::uint64_t spanning_particles(const SnapshotAnalysis& a, const FragmentSet* fragments) {
  if (!a.sweep.percolates()) return 0;
  if (!fragments) return a.sweep.K_plus_1();
  const ThresholdResult* t = find_threshold(a, "1Fc");
  if (!t || t->clusters.label_of_node.empty()) return 0;
  std::uint64_t sum = 0;
  for (std::size_t v = 0; v < t->clusters.label_of_node.size(); ++v)
    if (t->clusters.label_of_node[v] == 0) sum += fragments->fragments[v].particles;
  return sum;
}

}  // namespace

NetworkLevelAnalysis analyze_network_level(const Snapshot& s, NetworkLevel level,
                                           const AnalysisOptions& options,
                                           const FragmentSet* fragments) {
  NetworkLevelAnalysis out;
  out.level = level;
  switch (level) {
    case NetworkLevel::contacts:
      out.analysis = analyze_snapshot(s, options);
      out.K_plus_1_particles = spanning_particles(out.analysis, nullptr);
      break;
    case NetworkLevel::particles: {
      const BondedParticleNetwork bonded = with_bonds_as_contacts(s);
      out.bond_edges = bonded.bond_edges;
      out.analysis = analyze_snapshot(bonded.snapshot, options);
      out.K_plus_1_particles = spanning_particles(out.analysis, nullptr);
      break;
    }
    case NetworkLevel::fragments: {
      FragmentSet found;
      if (!fragments) {
        found = find_fragments(s);
        fragments = &found;
      }
      const FragmentNetwork network = fragment_network(s, *fragments);
      out.internal_contacts = network.internal_contacts;
      out.analysis = analyze_snapshot(network.snapshot, options);
      // Node k of the graph is fragment k: the fragments come first, in order, and are the
      // snapshot's only gouge particles.
      out.K_plus_1_particles = spanning_particles(out.analysis, fragments);
      break;
    }
  }
  return out;
}

namespace {


}  // namespace

std::string network_level_csv_header(const AnalysisOptions& options) {
  std::string h =
      "level,n_nodes,n_force_contacts,n_edges,n_top_contacts,n_bottom_contacts,bond_edges,"
      "internal_contacts,F_mean,F_max,F_median,F_c,F_c_rel,F_c_over_F_mean,K_plus_1,"
      "K_plus_1_particles,spanning_clusters_at_F_c,network_contacts_at_F_c";
  for (const auto& t : options.thresholds) h += ",spanning_clusters_" + t.name;
  for (const auto& t : options.thresholds) h += ",largest_spanning_" + t.name;
  return h + ",fabric_angle_deg,kp1_linearity,kp1_planarity,kp1_isotropy";
}

std::string network_level_csv_cells(const NetworkLevelAnalysis& l) {
  const SnapshotAnalysis& a = l.analysis;
  const auto& f = a.forces;
  const bool p = a.sweep.percolates();
  std::string out = fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", network_level_name(l.level),
      a.graph.n_nodes, f.n, a.graph.n_edges, a.graph.n_top, a.graph.n_bottom, l.bond_edges,
      l.internal_contacts, csv_cell(f.F_mean), csv_cell(f.F_max), csv_cell(f.F_median), csv_cell(a.sweep.F_c),
      csv_cell(f.F_max > 0 ? a.sweep.F_c / f.F_max : NAN), csv_cell(f.F_mean > 0 ? a.sweep.F_c / f.F_mean : NAN),
      p ? std::to_string(a.sweep.K_plus_1()) : "", p ? std::to_string(l.K_plus_1_particles) : "",
      a.sweep.spanning_sizes_at_F_c.size(), a.sweep.network_contacts_at_F_c);
  for (const auto& t : a.thresholds) {
    out += ',';
    if (t.F_t) out += std::to_string(t.clusters.spanning_clusters);
  }
  for (const auto& t : a.thresholds) {
    out += ',';
    if (t.F_t) out += std::to_string(t.clusters.spanning_clusters ? t.clusters.clusters[0].size : 0);
  }
  const ThresholdResult* k = find_threshold(a, "1Fc");
  const ClusterGeometry* g = k && !k->spanning_geometry.empty() ? &k->spanning_geometry[0] : nullptr;
  out += fmt::format(",{},{},{},{}", csv_cell(a.orientation.fabric_strong.angle_deg),
                     csv_cell(g ? g->linearity : NAN), csv_cell(g ? g->planarity : NAN),
                     csv_cell(g ? g->isotropy : NAN));
  return out;
}

nlohmann::json network_levels_json(const std::vector<NetworkLevelAnalysis>& levels) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& l : levels) {
    const SnapshotAnalysis& a = l.analysis;
    const auto& f = a.forces;
    const bool p = a.sweep.percolates();
    out.push_back({{"level", network_level_name(l.level)},
                   {"n_nodes", a.graph.n_nodes},
                   {"n_force_contacts", f.n},
                   {"bond_edges", l.bond_edges},
                   {"internal_contacts", l.internal_contacts},
                   {"F_mean", number_or_null(f.F_mean)},
                   {"F_max", number_or_null(f.F_max)},
                   {"F_c", number_or_null(a.sweep.F_c)},
                   {"F_c_rel", number_or_null(f.F_max > 0 ? a.sweep.F_c / f.F_max : NAN)},
                   {"F_c_over_F_mean", number_or_null(f.F_mean > 0 ? a.sweep.F_c / f.F_mean : NAN)},
                   {"K_plus_1", p ? nlohmann::json(a.sweep.K_plus_1()) : nlohmann::json(nullptr)},
                   {"K_plus_1_particles", p ? nlohmann::json(l.K_plus_1_particles) : nlohmann::json(nullptr)},
                   {"spanning_clusters_at_F_c", a.sweep.spanning_sizes_at_F_c.size()}});
  }
  return out;
}

}  // namespace gouge::analysis
