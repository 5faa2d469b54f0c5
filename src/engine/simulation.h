#pragma once
// The state of a shear cell and one velocity-Verlet step of it. Everything that changes in a
// run lives here (so a checkpoint is this object); the run's stages and outputs are in
// shear_cell_run. On several ranks each holds the particles of its brick of the box (the
// local slots, then the ghosts: engine/halo) and every rank calls every method in the same
// order; what a method returns is the whole cell's, the same on every rank.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/bonds.h"
#include "engine/brick_grid.h"
#include "engine/communicator.h"
#include "engine/contact_forces.h"
#include "engine/contact_law.h"
#include "engine/halo.h"
#include "engine/lane_kernels.h"
#include "engine/neighbour_list.h"
#include "engine/pair_list.h"
#include "engine/plate_control.h"
#include "engine/run_parameters.h"
#include "engine/viscous_damping.h"
#include "engine/whole_state.h"
#include "model/shear_cell.h"
#include "core/simulation_config.h"

namespace gouge {

struct PlateForces {
  Vec3 top_n, bottom_n;  // summed contact forces on each plate's particles
};

// Where a run stands in time, as a checkpoint stores it (restored as is, not recomputed).
struct RunClock {
  std::int64_t step_count = 0;
  double time_s = 0.0;
  double top_plate_displacement_x_m = 0.0;  // total x travel of the top plate
  Vec3 top_plate_velocity_m_per_s{};        // of the last step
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
  // `cell` is the whole cell (every rank passes the same); each rank keeps its brick of it.
  Simulation(const SimulationConfig& config, ShearCell cell,
             Communicator& comm = serial_communicator());

  // One step: the stages below, in this order.
  void step();
  Measurement measure() const;
  // The plate stresses only: cheap enough for every step.
  Measurement measure_plates_only() const;

  // The state, read by outputs and checkpoints; it changes only through the methods here.
  const ShearCell& cell() const { return m_cell; }
  const PairList& pairs() const { return m_pairs; }
  const NeighbourList& neighbours() const { return m_neighbours; }
  const SideWalls& walls() const { return m_walls; }
  const Bonds& bonds() const { return m_bonds; }  // of breakable grains (empty for spheres)
  // Moves the side walls (y) to these planes before the next step (a wall_compression run moves
  // them every step). From the first call on, every particle is checked against both walls in
  // every force pass: a moving wall can reach a particle the last list build left out.
  void set_side_walls_y(double lo_m, double hi_m);
  // The side walls' summed forces ON the walls of the last force pass (the lower wall's, the
  // upper wall's), in the order of the slots.
  std::pair<Vec3, Vec3> side_wall_forces_n() const;
  // The bonds' breaks since the last call (the run records them: bond_breaks.h5).
  std::vector<BondBreakRecord> take_bond_breaks() { return m_bonds.take_breaks(); }
  const ContactLaw& law() const { return m_parameters.law; }
  const ServoParams& servo() const { return m_parameters.servo; }
  const RunParameters& parameters() const { return m_parameters; }
  Vec3 top_plate_velocity_m_per_s() const { return m_top_plate_velocity_m_per_s; }
  const PlateForces& plate_forces() const { return m_plate_forces; }
  double dt_s() const { return m_parameters.dt_s; }
  double rayleigh_time_s() const { return m_parameters.rayleigh_time_s; }  // of the smallest gouge particle
  double time_s() const { return m_time_s; }
  std::int64_t step_count() const { return m_step_count; }
  double top_plate_displacement_x_m() const { return m_top_plate_displacement_x_m; }  // total x travel
  double max_overlap_fraction_limit() const { return m_parameters.max_overlap_fraction_limit; }
  bool balance_bricks() const { return m_parameters.balance_bricks; }  // (run.balance_bricks)
  double sort_cell_size_m() const { return m_parameters.sort_cell_size_m; }  // grid of the spatial sort
  // This rank's largest overlap of the last force pass (all ranks' when one passed the limit).
  double last_max_overlap_fraction() const { return m_last_max_overlap_fraction; }

  double area_m2() const { return m_cell.box.length().x * m_cell.box.length().y; }
  // Mean top-plate height minus mean bottom-plate height minus a plate diameter, as of the
  // last force pass (the plates do not move in between).
  double thickness_m() const { return m_thickness_m; }
  void refresh_forces();  // recompute forces for the current positions (after set-up or restore)
  // Replaces the state with a whole one read from a checkpoint (any rank count wrote it), then
  // sets the clock; the plate forces, when given, replace the sums of the restored forces.
  void restore(WholeState whole, std::int64_t neighbour_builds, const RunClock& clock,
               const std::optional<PlateForces>& stored_plate_forces = std::nullopt);

  // How the top plate moves (the run's stages change it between steps).
  const TopPlateMotion& motion() const { return m_motion; }
  void set_motion(const TopPlateMotion& motion);
  // A uniform body acceleration on the gouge particles (gravity); zero in the shear cell.
  Vec3 body_acceleration_m_per_s2() const { return m_body_acceleration_m_per_s2; }
  void set_body_acceleration(Vec3 acceleration_m_per_s2);
  // Steps whose rebuild the decision of the step before missed (the particles were changed
  // between steps from outside); on one rank they rebuild all the same, on several it is an error.
  std::int64_t unforeseen_rebuilds() const { return m_unforeseen_rebuilds; }
  // For tests and tools that change the particles between steps on purpose: the next step
  // then decides afresh (on all ranks) whether to rebuild the Verlet list.
  ParticleStore& particles_for_editing() {
    m_rebuild_decided = false;
    return m_cell.particles;
  }

  Communicator& comm() const { return *m_comm; }
  const BrickGrid& bricks() const { return m_halo.grid(); }
  // This rank's particles: slots [0, local_count()) (gouge, bottom plate, top plate); ghosts after.
  std::size_t local_count() const { return m_cell.top_end; }
  std::size_t particle_count() const { return m_particle_count; }  // on all ranks
  std::size_t gouge_count() const { return m_gouge_count; }        // on all ranks

 private:
  // the stages of a step
  void integrate_first_half();  // half kick and drift of the gouge, wrapped into the box
  void move_top_plate();        // plate motion and the normal-stress servo
  void update_neighbours();     // rebuild (migrate, sort, ghosts, list) or forward the ghosts
  ForcePassResult compute_forces();
  void integrate_second_half();
  IntegrationData integration_data();  // what the integrator's lane kernel works on
  const double* reference_for_checks() const;  // the list's reference positions, if it has them
  // plate forces and thickness over all ranks, and whether the next step rebuilds the Verlet
  // list; the largest overlap, when given, becomes the largest of all ranks if one of them
  // passed the limit
  void reduce_plates(double* max_overlap_fraction = nullptr);
  bool next_step_rebuilds();  // (decided by the last reduce_plates, or asked of all ranks now)
  void check_overlap(double max_overlap_fraction) const;
  SearchLayout search_layout() const;

  static constexpr std::int64_t kSortEveryBuilds = 20;  // builds between spatial sorts

  // (m_cell first: the neighbour list and the halo are made from it)
  ShearCell m_cell;
  RunParameters m_parameters;  // derived from the configuration once (engine/run_parameters)
  PairList m_pairs;
  NeighbourList m_neighbours;
  SideWalls m_walls;
  Bonds m_bonds;
  ViscousDamping m_damping;  // (none unless the configuration asks for it)
  Vec3 m_top_plate_velocity_m_per_s{};
  PlateForces m_plate_forces{};
  double m_time_s = 0.0;
  std::int64_t m_step_count = 0;
  double m_top_plate_displacement_x_m = 0.0;
  double m_last_max_overlap_fraction = 0.0;
  Communicator* m_comm;
  Halo m_halo;
  double m_thickness_m = 0.0;
  std::int64_t m_top_count = 0, m_bottom_count = 0;  // plate particles on all ranks
  std::size_t m_particle_count = 0, m_gouge_count = 0;
  std::vector<double> m_plate_terms[8];  // (reused: reduce_plates runs every step)
  PairList m_previous_pairs;             // the list before the last build (its buffers reused)
  TopPlateMotion m_motion;
  Vec3 m_body_acceleration_m_per_s2{};
  // Whether the next step rebuilds, decided with the plate sums of the step before (one
  // message a step less); invalid once something outside changes how the particles move.
  bool m_rebuild_decided = false, m_next_step_rebuilds = true;
  // the integrator's displacement checks of the gouge (this step's drift, the next one's),
  // each used once by the check it stands for (none: that check reads the particles itself)
  std::optional<bool> m_gouge_moved, m_gouge_will_move;
  bool m_sort_at_next_build = false;
  bool m_bond_broke_anywhere = false;  // (the last reduce_plates: a bond broke on some rank)
  ThreadShares m_force_thread_shares;  // the force pass's split among threads
  std::int64_t m_unforeseen_rebuilds = 0;
  // Seconds this rank computed (not waited) since the bricks were last balanced.
  double m_busy_s = 0.0;
  void rebalance_bricks();  // moves the cuts by the ranks' busy times (engine/brick_balance)
  // After every Verlet-list build: the bonds find their slots, and bonded pairs leave the list.
  void bonds_after_list_build();
};

}  // namespace gouge
