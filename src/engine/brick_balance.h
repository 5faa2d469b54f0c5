#pragma once
// The load balance of the domain decomposition: the cuts along one direction moved so that
// every slab of bricks takes about the same time per step. A slab's cost per unit length is
// its measured busy time over its width (the grains are spread evenly along x and y, the CPUs
// and their other loads are not); each slab gets the width that time would make equal. Where
// the cuts lie changes no result (forces are summed in the same order wherever a particle
// is), only how long the ranks wait for each other.
#include <vector>

namespace gouge {

// New faces for `faces` (the slabs' count + 1, the ends fixed) from each slab's busy seconds
// since the last balance: half way to the widths that equalise the times (measured times are
// noisy), no face moved by more than `max_move_m` (so that no particle skips a slab), every
// slab at least `min_width_m` wide. The faces as they are when a time is not positive.
std::vector<double> balanced_faces(const std::vector<double>& faces, const std::vector<double>& busy_s,
                                   double min_width_m, double max_move_m);

}  // namespace gouge
