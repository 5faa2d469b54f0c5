#include "campaign/statement_measures.h"


namespace gouge::campaign {

namespace {

struct Mean {
  double sum = 0.0;
  std::size_t n = 0;
  void add(double x) {
    if (std::isnan(x)) return;
    sum += x;
    ++n;
  }
  double value() const { return n ? sum / double(n) : NAN; }
};

struct ShapeMean {
  Mean linearity, planarity, isotropy;
  void add(const analysis::ClusterGeometry& g) {
    linearity.add(g.linearity);
    planarity.add(g.planarity);
    isotropy.add(g.isotropy);
  }
  ClusterShape value() const { return {linearity.value(), planarity.value(), isotropy.value()}; }
};

}  // namespace

StatementMeasures statement_measures(const analysis::RunAnalysis& run, const char* below_name) {
  StatementMeasures m;
  Mean ratio, spanning_below, several_below;
  ShapeMean at_fc, below_fc;
  for (const auto& r : run.snapshots) {
    if (!r.selected) continue;
    const auto& a = r.analysis;
    ++m.snapshots;
    if (!a.sweep.percolates()) continue;
    ++m.percolating;
    if (a.sweep.F_c > a.forces.F_mean) ++m.fc_above_f_mean;
    if (a.forces.F_mean > 0) ratio.add(a.sweep.F_c / a.forces.F_mean);
    if (const auto* t = analysis::find_threshold(a, "1Fc"); t && !t->spanning_geometry.empty())
      at_fc.add(t->spanning_geometry[0]);
    if (const auto* t = analysis::find_threshold(a, below_name); t && t->F_t) {
      const double count = double(t->clusters.spanning_clusters);
      spanning_below.add(count);
      several_below.add(count > 1 ? 1.0 : 0.0);
      if (!t->spanning_geometry.empty()) below_fc.add(t->spanning_geometry[0]);
    }
  }
  m.fc_over_f_mean = ratio.value();
  m.at_fc = at_fc.value();
  m.below_fc = below_fc.value();
  m.spanning_below_fc_mean = spanning_below.value();
  m.several_spanning_below_fc = several_below.value();
  for (const auto& c : run.correlations) {
    if (c.lag != 0 || c.method != "pearson") continue;
    if (c.metric == "F_c") m.fc_level = c.value;
    if (c.metric == "F_c_rel") m.fc_rel_level = c.value;
    if (c.metric == "K_plus_1") m.kp1_level = c.value;
  }
  m.drops = run.friction_drops;
  return m;
}

}  // namespace gouge::campaign
