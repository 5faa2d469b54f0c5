#pragma once
// The state of a shear cell and one velocity-Verlet step of it. Everything that changes in a
// run lives here (so a checkpoint is this object); the stages and outputs are in ShearCellRun.
#include <cstdint>
#include <string>

#include "engine/contact_forces.h"
#include "engine/contact_law.h"
#include "engine/neighbour_list.h"
#include "engine/pair_list.h"
#include "engine/plate_control.h"
#include "model/shear_cell.h"
#include "core/simulation_config.h"

namespace gouge {

struct PlateForces {
  Vec3 top_n, bottom_n;  // summed contact forces on each plate's particles
};

// Measured state at one instant (the time-series row before strain bookkeeping).
struct Measurement {
  double shear_stress_top_pa, shear_stress_bottom_pa;
  double normal_stress_top_pa, normal_stress_bottom_pa;
  double thickness_m;
  double kinetic_energy_j;
  double max_speed_m_per_s;
  std::int64_t contacts;        // touching gouge-gouge + gouge-plate pairs
  std::int64_t gouge_contacts;  // gouge-gouge only
};

class Simulation {
 public:
  Simulation(const SimulationConfig& config, ShearCell cell);

  void step();
  Measurement measure() const;
  // The plate stresses only: cheap enough for every step.
  Measurement measure_plates_only() const;

  // state (public: read by outputs and checkpoints)
  ShearCell cell;
  PairList pairs;
  NeighbourList neighbours;
  SideWalls walls;
  ContactLaw law;
  ServoParams servo;
  TopPlateMotion motion;
  Vec3 top_plate_velocity_m_per_s{};
  PlateForces plate_forces{};
  double dt_s = 0.0;
  double rayleigh_time_s = 0.0;  // of the smallest gouge particle
  double time_s = 0.0;
  std::int64_t step_count = 0;
  double top_plate_displacement_x_m = 0.0;  // total x travel of the top plate
  double max_overlap_fraction_limit = 0.25;
  double sort_cell_size_m = 0.0;  // grid of the spatial sort (the neighbour cutoff)
  static constexpr std::int64_t kSortEveryBuilds = 20;
  // A uniform body acceleration on the gouge particles (gravity); zero in the shear cell.
  Vec3 body_acceleration_m_per_s2{};
  double last_max_overlap_fraction = 0.0;

  double area_m2() const { return cell.box.length().x * cell.box.length().y; }
  double thickness_m() const;
  void refresh_forces();  // recompute forces for the current positions (after set-up or restore)

 private:
  void sum_plate_forces();
  void check_overlap(const ForcePassResult& result) const;
};

}  // namespace gouge
