#pragma once
// What each run says about the paper's statements (docs/validation.md), beyond Table 2: how
// often F_c exceeds F_mean, the shape of the spanning clusters at and just below F_c, how many
// distinct ones span just below F_c, and how F_c, F_c_rel and K+1 follow friction (levels at
// lag 0, and at friction drops).
#include <cmath>
#include <cstddef>
#include <vector>

#include "analysis/correlation.h"
#include "analysis/friction_drops.h"
#include "analysis/run_analysis.h"

namespace gouge::campaign {

struct ClusterShape {
  double linearity = NAN, planarity = NAN, isotropy = NAN;  // means over snapshots
};

struct StatementMeasures {
  std::size_t snapshots = 0, percolating = 0, fc_above_f_mean = 0;
  double fc_over_f_mean = NAN;            // mean over percolating snapshots
  ClusterShape at_fc;                     // the K+1 cluster (threshold 1Fc)
  ClusterShape below_fc;                  // the largest spanning cluster at 0.9 F_c
  double spanning_below_fc_mean = NAN;    // distinct spanning clusters at 0.9 F_c
  double several_spanning_below_fc = NAN; // fraction of snapshots with more than one
  analysis::Correlation fc_level, fc_rel_level, kp1_level;  // Pearson with friction, lag 0
  std::vector<analysis::FrictionDropResponse> drops;        // F_c, F_c_rel, K_plus_1
};

// The threshold named `below_name` (default "0.9Fc") gives the "just below F_c" columns; when
// the analysis has no such threshold they stay NaN.
StatementMeasures statement_measures(const analysis::RunAnalysis& run,
                                     const char* below_name = "0.9Fc");

}  // namespace gouge::campaign
