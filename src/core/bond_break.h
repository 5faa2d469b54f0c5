#pragma once
// A bond of a breakable grain that broke, as the run records it (RUN_DIR/bond_breaks.h5,
// docs/run-folder.md): the contract between the engine, which finds the breaks, and what reads
// them (io/bond_breaks_hdf5, the analysis of fragments).
#include <cstdint>

#include "core/vec3.h"

namespace gouge {

struct BondBreakRecord {
  std::int64_t step = 0;
  double time_s = 0.0;
  double shear_strain = 0.0;           // of the run at that step (filled in by the run)
  std::int64_t id_i = 0, id_j = 0, grain = -1;
  // x_i + (x_j - x_i) / 2, by the minimum image (may lie just outside a periodic box), and x_j - x_i
  Vec3 midpoint_m{}, bond_vector_m{};
  double normal_force_n = 0.0;         // > 0 in tension
  double shear_force_n = 0.0, bending_moment_nm = 0.0, twisting_moment_nm = 0.0;
  double normal_term = 0.0, shear_term = 0.0;  // N and S of the criterion
  std::int32_t mode = 0;                       // 1 tension (N > T), 2 shear (S > 1 - N)
  double elastic_energy_j = 0.0;               // stored in the bond when it broke: released
};

// The record's fields with the file's column names, in one list (the writer and the reader).
template <class Visit>
void for_each_column(Visit&& visit) {
  visit("step", &BondBreakRecord::step);
  visit("time_s", &BondBreakRecord::time_s);
  visit("shear_strain", &BondBreakRecord::shear_strain);
  visit("id_i", &BondBreakRecord::id_i);
  visit("id_j", &BondBreakRecord::id_j);
  visit("grain", &BondBreakRecord::grain);
  visit("midpoint_m", &BondBreakRecord::midpoint_m);
  visit("bond_vector_m", &BondBreakRecord::bond_vector_m);
  visit("normal_force_n", &BondBreakRecord::normal_force_n);
  visit("shear_force_n", &BondBreakRecord::shear_force_n);
  visit("bending_moment_nm", &BondBreakRecord::bending_moment_nm);
  visit("twisting_moment_nm", &BondBreakRecord::twisting_moment_nm);
  visit("normal_term", &BondBreakRecord::normal_term);
  visit("shear_term", &BondBreakRecord::shear_term);
  visit("mode", &BondBreakRecord::mode);
  visit("elastic_energy_j", &BondBreakRecord::elastic_energy_j);
}

}  // namespace gouge
