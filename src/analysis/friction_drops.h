#pragma once
// How a network measure moves when friction drops (the paper: K+1 rises and F_c falls at
// friction drops). Between consecutive snapshots with friction falling, count the pairs in
// which the measure rises and those in which it falls; a two-sided sign test says whether the
// split could be chance. The correlation of the increments (d measure against d friction, over
// all consecutive pairs) goes with it: unlike the correlation of the levels, a slow drift of
// both series over the run does not make it look significant.
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/correlation.h"

namespace gouge::analysis {

struct FrictionDropResponse {
  std::string metric;
  std::size_t drops = 0;             // consecutive pairs with friction falling, measure known
  std::size_t rises = 0, falls = 0;  // of the measure over those drops (equal values: neither)
  double sign_test_p = NAN;          // two-sided, rises against falls
  Correlation increments;            // Pearson of d measure against d friction, all pairs
};

// Two-sided exact binomial test of k successes in n trials with probability 1/2: the
// probability of a split at least as uneven. 1 for n = 0.
double sign_test_two_sided_p(std::size_t k, std::size_t n);

// Two-sided exact binomial test of k successes in n trials with probability p0: the summed
// probability of every outcome no more likely than k. 1 for n = 0.
double binomial_two_sided_p(std::size_t k, std::size_t n, double p0);

// The one rule of a friction drop between two consecutive samples, for friction_drop_response
// and for the run's snapshots at drops (engine/friction_drop_trigger) alike: the friction fell,
// by at least min_drop. NaN on either side is no drop.
inline bool is_friction_drop(double before, double after, double min_drop = 0.0) {
  return after < before && before - after >= min_drop;
}

// `friction` and `measure` are per snapshot, in order; NaN entries (no friction, no F_c) break
// the pairs they are in.
FrictionDropResponse friction_drop_response(const std::string& metric,
                                            const std::vector<double>& friction,
                                            const std::vector<double>& measure);

}  // namespace gouge::analysis
