#include "engine/parallel.h"
#include "engine/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "engine/brick_balance.h"
#include "engine/contact_history.h"
#include "engine/exact_sum.h"
#include "engine/lane_kernels.h"
#include "engine/slots_by_id.h"
#include "engine/spatial_sort.h"

namespace gouge {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

Simulation::Simulation(const SimulationConfig& config, ShearCell shear_cell, Communicator& comm)
    : m_cell(std::move(shear_cell)),
      m_parameters(derive_run_parameters(config, m_cell)),
      m_neighbours(m_parameters.neighbour_skin_m),
      m_comm(&comm),
      m_halo(BrickGrid{m_cell.box}, comm) {
  m_walls.present = !m_cell.box.periodic[1];
  m_walls.y_lo_m = m_cell.box.lo.y;
  m_walls.skin_m = m_neighbours.skin_m();
  m_walls.y_hi_m = m_cell.box.hi.y;
  m_walls.law = m_parameters.wall_law;
  m_bonds = Bonds(std::move(m_cell.bonds), m_parameters.bond_law);
  m_damping = ViscousDamping(config.compression.linear_viscosity_per_s, config.compression.rotational_viscosity_per_s);
  m_cell.bonds = BondList{};

  const Vec3 len = m_cell.box.length();
  const double min_box = m_cell.box.periodic[1] ? std::min(len.x, len.y) : len.x;
  if (min_box < 2.0 * m_parameters.ghost_reach_m)
    throw Error("the periodic box (" + std::to_string(min_box) +
                " m) must be at least twice the neighbour cutoff: make cell.length_x_diameters "
                "(and width_y_diameters when periodic) larger");
  m_top_count = static_cast<std::int64_t>(m_cell.top_end - m_cell.top_begin);
  m_bottom_count = static_cast<std::int64_t>(m_cell.bottom_end - m_cell.bottom_begin);
  m_particle_count = m_cell.particles.size();
  m_gouge_count = m_cell.gouge_count;
  if (comm.size() > 1) {
    // A brick twice the reach wide keeps a ghost from being sent back to where it came from
    // within a stage and leaves room for the grains to move between builds.
    m_halo = Halo(choose_brick_grid(comm.size(), m_cell.box, m_parameters.ghost_reach_m), comm);
    m_halo.set_forward_orientation(!m_bonds.empty());  // (the bond law reads the ghosts' too)
    m_halo.keep_own(m_cell, m_walls);
    m_halo.build_ghosts(m_cell, m_parameters.ghost_reach_m);
  }
  refresh_forces();
}

SearchLayout Simulation::search_layout() const {
  SearchLayout layout;
  layout.local_count = local_count();
  if (m_halo.decomposed()) layout.bin_positions = &m_halo.bin_positions();
  for (int k = 0; k < 3; ++k) layout.wrap[k] = m_cell.box.periodic[k] && m_halo.grid().count(k) == 1;
  return layout;
}

void Simulation::refresh_forces() {
  if (m_comm->any(m_neighbours.needs_rebuild(m_cell.particles, m_cell.box, local_count()))) {
    m_neighbours.build(m_cell.particles, m_cell.box, search_layout(), m_pairs);
    bonds_after_list_build();
    apply_spring_records(m_pairs, m_cell.particles, spring_records(m_pairs, m_cell.particles));
    index_pairs(m_pairs, m_cell.particles, local_count());
  }
  // Evaluate on copies of the springs: a refresh must not advance the contact history.
  const auto springs = m_pairs.spring_m;
  const auto wall_lo = m_walls.spring_lo_m, wall_hi = m_walls.spring_hi_m;
  m_bonds.set_breaking(false);  // (a refresh breaks no bond)
  const ForcePassResult r = compute_forces();
  m_bonds.set_breaking(true);
  m_pairs.spring_m = springs;
  if (!wall_lo.empty()) {
    m_walls.spring_lo_m = wall_lo;
    m_walls.spring_hi_m = wall_hi;
  }
  m_last_max_overlap_fraction = r.max_overlap_fraction;
  reduce_plates();
}

void Simulation::reduce_plates(double* max_overlap_fraction) {
  const auto& ps = m_cell.particles;
  std::vector<double>* terms = m_plate_terms;
  for (int s = 0; s < 8; ++s) terms[s].clear();
  for (std::size_t p = m_cell.top_begin; p < m_cell.top_end; ++p) {
    terms[0].push_back(ps.force_n[p].x);
    terms[1].push_back(ps.force_n[p].y);
    terms[2].push_back(ps.force_n[p].z);
    terms[6].push_back(ps.position_m[p].z);
  }
  for (std::size_t p = m_cell.bottom_begin; p < m_cell.bottom_end; ++p) {
    terms[3].push_back(ps.force_n[p].x);
    terms[4].push_back(ps.force_n[p].y);
    terms[5].push_back(ps.force_n[p].z);
    terms[7].push_back(ps.position_m[p].z);
  }
  // Scales known beforehand (the target force, the box height) make it one message a step;
  // whether a rank's overlap passed the limit goes with it.
  const int force_exponent = std::ilogb(std::max(m_parameters.servo.target_force_n, 1e-300));
  const int height_exponent =
      std::ilogb(std::max({std::abs(m_cell.box.lo.z), std::abs(m_cell.box.hi.z), 1e-300})) + 1;
  const int exponents[8] = {force_exponent, force_exponent, force_exponent, force_exponent,
                            force_exponent, force_exponent, height_exponent, height_exponent};
  // (the flags are summed: > 0 when a rank raised one; the third, whether a bond broke, only
  // in runs with bonds)
  std::int64_t flags[3] = {max_overlap_fraction && *max_overlap_fraction > m_parameters.max_overlap_fraction_limit,
                           m_neighbours.will_need_rebuild(
                               integration_data(), std::exchange(m_gouge_will_move, std::nullopt), ps,
                               m_cell.box, local_count(), top_plate_speed_bound_m_per_s(m_motion, m_parameters.servo) * m_parameters.dt_s),
                           m_bonds.broke_here_in_last_pass()};
  const std::vector<double> sum =
      exact_sums_at(*m_comm, std::span(m_plate_terms), exponents, std::span(flags, m_bonds.empty() ? 2 : 3));
  m_bond_broke_anywhere = !m_bonds.empty() && flags[2] > 0;
  if (flags[0] > 0) m_comm->max_in_place({max_overlap_fraction, 1});  // for the message
  m_next_step_rebuilds = flags[1] > 0;
  m_rebuild_decided = true;
  m_plate_forces.top_n = {sum[0], sum[1], sum[2]};
  m_plate_forces.bottom_n = {sum[3], sum[4], sum[5]};
  const double top = sum[6] / static_cast<double>(std::max<std::int64_t>(1, m_top_count));
  const double bottom = sum[7] / static_cast<double>(std::max<std::int64_t>(1, m_bottom_count));
  m_thickness_m = top - bottom - m_cell.plate_diameter_m;
}

void Simulation::check_overlap(double worst) const {
  if (worst <= m_parameters.max_overlap_fraction_limit) return;
  std::ostringstream msg;
  msg << "the run went unstable at step " << m_step_count << " (t = " << m_time_s
      << " s): a contact overlap reached " << worst * 100.0
      << " % of the smaller radius (limit run.max_overlap_fraction = "
      << m_parameters.max_overlap_fraction_limit * 100.0 << " %). The time step (" << m_parameters.dt_s << " s, "
      << m_parameters.dt_s / m_parameters.rayleigh_time_s << " x the Rayleigh time of the smallest particle; the default is 0.2 of it, or less for a "
         "stiff linear spring)"
      << " is too large for the stiffness or the plates move too fast: lower "
         "run.timestep_safety (or run.timestep_s), loading.approach_velocity_m_per_s, "
         "loading.servo_max_velocity_m_per_s or the shear rate";
  throw Error(msg.str());
}

IntegrationData Simulation::integration_data() {
  auto& ps = m_cell.particles;
  IntegrationData d;
  d.count = m_cell.gouge_count;
  d.position = reinterpret_cast<double*>(ps.position_m.data());
  d.velocity = reinterpret_cast<double*>(ps.velocity_m_per_s.data());
  d.angular_velocity = reinterpret_cast<double*>(ps.angular_velocity_rad_per_s.data());
  d.force = reinterpret_cast<const double*>(ps.force_n.data());
  d.torque = reinterpret_cast<const double*>(ps.torque_n_m.data());
  d.inverse_mass = ps.inverse_mass.data();
  d.inverse_inertia = ps.inverse_inertia.data();
  d.dt_s = m_parameters.dt_s;
  const Vec3 g_half = m_body_acceleration_m_per_s2 * (0.5 * m_parameters.dt_s);
  d.half_gravity_kick[0] = g_half.x;
  d.half_gravity_kick[1] = g_half.y;
  d.half_gravity_kick[2] = g_half.z;
  d.length_x_m = m_cell.box.length().x;
  d.length_y_m = m_cell.box.length().y;
  d.periodic_y = m_cell.box.periodic[1];
  return d;
}

// The halves of velocity Verlet, with the Verlet list's displacement checks of the gouge on the
// way (the drift's for this step, the second kick's for the next one).
void Simulation::integrate_first_half() {
  IntegrationData d = integration_data();
  d.reference = reference_for_checks();
  d.limit2 = m_neighbours.moved_limit2();
  m_gouge_moved = integrate(d, true);
  if (!m_bonds.empty()) {
    // the orientations, which the bonds' law reads, by the half-kicked angular velocity
    auto& ps = m_cell.particles;
    for (std::size_t p = 0; p < m_cell.gouge_count; ++p)
      ps.orientation[p] = physics::integrate_orientation(ps.orientation[p], ps.angular_velocity_rad_per_s[p], m_parameters.dt_s);
  }
}

const double* Simulation::reference_for_checks() const {
  const auto& reference = m_neighbours.reference_positions();
  // (none before the first build: the checks then say rebuild whatever the integrator says)
  return reference.size() == local_count() ? reinterpret_cast<const double*>(reference.data()) : nullptr;
}

void Simulation::move_top_plate() {
  auto& ps = m_cell.particles;
  const Vec3 len = m_cell.box.length();
  // The velocity is decided from the forces of the previous step (the same on every rank).
  Vec3 vt{m_motion.shear_velocity_m_per_s, 0.0, 0.0};
  switch (m_motion.vertical) {
    case VerticalControl::hold: break;
    case VerticalControl::approach: vt.z = -m_motion.approach_velocity_m_per_s; break;
    case VerticalControl::servo:
      vt.z = servo_velocity(m_parameters.servo, m_plate_forces.top_n.z, thickness_m());
      break;
  }
  m_top_plate_velocity_m_per_s = vt;
  Vec3* x = ps.position_m.data();
  Vec3* v = ps.velocity_m_per_s.data();
  for (std::size_t p = m_cell.top_begin; p < m_cell.top_end; ++p) {
    v[p] = vt;
    x[p] += vt * m_parameters.dt_s;
    if (x[p].x >= len.x) x[p].x -= len.x; else if (x[p].x < 0.0) x[p].x += len.x;
  }
  m_top_plate_displacement_x_m += vt.x * m_parameters.dt_s;
}

void Simulation::set_motion(const TopPlateMotion& motion) {
  m_motion = motion;
  m_rebuild_decided = false;  // (decided for the old motion's plate speed)
}

void Simulation::set_side_walls_y(double lo_m, double hi_m) {
  if (!m_walls.present) throw Error("internal: the cell has no side walls to move (its box is periodic in y)");
  if (m_walls.skin_m != std::numeric_limits<double>::infinity()) {
    m_walls.skin_m = std::numeric_limits<double>::infinity();
    m_walls.candidates_generation = 0;  // (lists every particle at the next pass)
  }
  m_walls.y_lo_m = lo_m;
  m_walls.y_hi_m = hi_m;
}

std::pair<Vec3, Vec3> Simulation::side_wall_forces_n() const {
  Vec3 lo{}, hi{};
  for (std::size_t p = 0; p < m_walls.force_lo_n.size(); ++p) {
    lo -= m_walls.force_lo_n[p];
    hi -= m_walls.force_hi_n[p];
  }
  return {lo, hi};
}

void Simulation::set_body_acceleration(Vec3 acceleration_m_per_s2) {
  m_body_acceleration_m_per_s2 = acceleration_m_per_s2;
  m_rebuild_decided = false;
}

bool Simulation::next_step_rebuilds() {
  const bool moved_here = m_neighbours.needs_rebuild(m_cell.particles, m_cell.box, local_count(),
                                                     std::exchange(m_gouge_moved, std::nullopt), m_cell.gouge_count);
  if (!m_rebuild_decided) return m_comm->any(moved_here);
  m_rebuild_decided = false;
  if (moved_here && !m_next_step_rebuilds) {
    // Something changed the particles between steps without telling: rebuilding keeps the
    // list right on one rank; across ranks the others have already decided.
    if (m_comm->size() > 1)
      throw Error("internal: a particle moved past the Verlet skin where the step before ruled it out "
                  "(the state was changed between steps)");
    ++m_unforeseen_rebuilds;
    return true;
  }
  return m_next_step_rebuilds;
}

void Simulation::update_neighbours() {
  auto& ps = m_cell.particles;
  if (!next_step_rebuilds()) {
    if (m_halo.decomposed()) m_halo.forward(ps);
    return;
  }
  // (the first build after a resume sorts too: the file may come from another order)
  const bool sort = m_sort_at_next_build || m_neighbours.builds() % kSortEveryBuilds == 0;
  m_sort_at_next_build = false;
  if (!m_halo.decomposed() && !sort) {
    // No particle changes its slot: the springs go over by slot (and the old list's buffers
    // serve the next one).
    std::swap(m_pairs, m_previous_pairs);
    m_neighbours.build(ps, m_cell.box, search_layout(), m_pairs);
    bonds_after_list_build();
    carry_springs_by_slot(m_previous_pairs, m_pairs, local_count());
    index_pairs(m_pairs, ps, local_count());
    return;
  }
  auto springs = spring_records(m_pairs, ps);
  if (m_halo.decomposed()) {
    if (m_parameters.balance_bricks) rebalance_bricks();
    m_halo.migrate(m_cell, m_walls, springs);
  }
  const auto build_start = Clock::now();
  // Every so many builds the particles are put back in spatial order (cheap next to the
  // build, and what keeps two threads from fighting over cache lines).
  if (sort) sort_spatially(m_cell, m_walls, m_parameters.sort_cell_size_m);
  if (m_halo.decomposed()) m_halo.build_ghosts(m_cell, m_parameters.ghost_reach_m);
  m_neighbours.build(ps, m_cell.box, search_layout(), m_pairs);
  bonds_after_list_build();
  apply_spring_records(m_pairs, ps, springs);
  index_pairs(m_pairs, ps, local_count());
  m_busy_s += seconds_since(build_start);
}

void Simulation::rebalance_bricks() {
  // every rank's busy time, to every rank (each fills its own place)
  std::vector<double> busy(static_cast<std::size_t>(m_comm->size()), 0.0);
  busy[static_cast<std::size_t>(m_comm->rank())] = m_busy_s;
  m_comm->max_in_place(busy);
  m_busy_s = 0.0;
  BrickGrid grid = m_halo.grid();
  for (int dim = 0; dim < 2; ++dim) {
    const int n = grid.count(dim);
    if (n == 1) continue;
    std::vector<double> slab_busy(static_cast<std::size_t>(n), 0.0);  // the slowest brick of each slab
    for (int r = 0; r < m_comm->size(); ++r) {
      double& s = slab_busy[static_cast<std::size_t>(grid.index_of_rank(r, dim))];
      s = std::max(s, busy[static_cast<std::size_t>(r)]);
    }
    // (a face moves at most half a ghost reach a build: no particle skips a brick)
    grid.faces[dim] = balanced_faces(grid.faces_along(dim), slab_busy, m_parameters.ghost_reach_m, 0.5 * m_parameters.ghost_reach_m);
  }
  m_halo.set_grid(grid);
}

void Simulation::bonds_after_list_build() {
  if (m_bonds.empty()) return;
  m_bonds.remap(m_cell.particles, local_count());
  m_bonds.drop_bonded_pairs(m_pairs);
}

ForcePassResult Simulation::compute_forces() {
  // the interactions added to the contacts, in the order of their terms in every particle's sum
  Interaction* added[3];
  std::size_t count = 0;
  if (m_walls.present) added[count++] = &m_walls;
  if (!m_bonds.empty()) {
    // (the pass computes the forces of the step being made: its breaks are that step's)
    m_bonds.set_clock(m_cell.box, m_step_count + 1, m_time_s + m_parameters.dt_s);
    added[count++] = &m_bonds;
  }
  if (m_damping.active()) added[count++] = &m_damping;
  return gouge::compute_forces(m_parameters.law, m_parameters.dt_s, m_cell.box, m_cell.particles, local_count(), m_pairs,
                               std::span<Interaction* const>(added, count), &m_force_thread_shares);
}

void Simulation::integrate_second_half() {
  IntegrationData d = integration_data();
  d.reference = reference_for_checks();
  d.limit2 = m_neighbours.ahead_limit2();
  m_gouge_will_move = integrate(d, false);
}

void Simulation::step() {
  auto start = Clock::now();
  integrate_first_half();
  move_top_plate();
  m_busy_s += seconds_since(start);
  update_neighbours();
  start = Clock::now();
  m_last_max_overlap_fraction = compute_forces().max_overlap_fraction;
  integrate_second_half();
  m_busy_s += seconds_since(start);
  reduce_plates(&m_last_max_overlap_fraction);  // (all ranks learn whether one passed the limit)
  if (!m_bonds.empty()) {
    // every rank learns every break (the lists stay the same); a broken bond's pair becomes a
    // contact: in the list built at the next step, on every rank
    m_bonds.sync_breaks(*m_comm, m_bond_broke_anywhere);
    if (m_bonds.broke_in_last_pass()) m_next_step_rebuilds = true;
  }
  ++m_step_count;
  m_time_s += m_parameters.dt_s;
  check_overlap(m_last_max_overlap_fraction);
}

Measurement Simulation::measure_plates_only() const {
  Measurement m{};
  const double area = area_m2();
  m.normal_stress_top_pa = m_plate_forces.top_n.z / area;
  m.normal_stress_bottom_pa = -m_plate_forces.bottom_n.z / area;
  m.shear_stress_top_pa = -m_plate_forces.top_n.x / area;
  m.shear_stress_bottom_pa = m_plate_forces.bottom_n.x / area;
  return m;
}

Measurement Simulation::measure() const {
  Measurement m = measure_plates_only();
  m.thickness_m = thickness_m();
  const auto& ps = m_cell.particles;
  std::vector<double> energy(m_cell.gouge_count);
  double vmax2 = 0.0;
  for (std::size_t p = 0; p < m_cell.gouge_count; ++p) {
    const double v2 = norm2(ps.velocity_m_per_s[p]);
    energy[p] = 0.5 * ps.mass_kg[p] * v2 +
                0.5 / ps.inverse_inertia[p] * norm2(ps.angular_velocity_rad_per_s[p]);
    vmax2 = std::max(vmax2, v2);
  }
  m.kinetic_energy_j = exact_sums(*m_comm, std::span(&energy, 1))[0];
  m_comm->max_in_place({&vmax2, 1});
  m.max_speed_m_per_s = std::sqrt(vmax2);
  std::int64_t counts[2] = {0, 0};
  const std::size_t n = local_count();
  for (std::size_t k = 0; k < m_pairs.size(); ++k) {
    // each pair once: by the rank that holds its first particle
    if (static_cast<std::size_t>(m_pairs.i[k]) < n && norm2(m_pairs.force_on_i_n[k]) > 0.0) {
      ++counts[0];
      if (ps.role[m_pairs.i[k]] == Role::gouge && ps.role[m_pairs.j[k]] == Role::gouge) ++counts[1];
    }
  }
  m_comm->sum_in_place(counts);
  m.contacts = counts[0];
  m.gouge_contacts = counts[1];
  return m;
}

void Simulation::restore(WholeState whole, std::int64_t neighbour_builds, const RunClock& clock,
                         const std::optional<PlateForces>& stored_plate_forces) {
  // The whole cell, then this rank's brick of it with ghosts reaching far enough for every
  // pair of the stored list (its ends may have moved up to half the skin each since it was built).
  const std::vector<std::int64_t> whole_ids = whole.cell.particles.id;  // slots of the file
  const SlotsById whole_slots(whole_ids);
  m_cell = std::move(whole.cell);
  static_cast<WallHistory&>(m_walls) = std::move(whole.walls);
  m_top_count = static_cast<std::int64_t>(m_cell.top_end - m_cell.top_begin);
  m_bottom_count = static_cast<std::int64_t>(m_cell.bottom_end - m_cell.bottom_begin);
  if (m_halo.decomposed()) {
    m_halo.keep_own(m_cell, m_walls);
    m_halo.build_ghosts(m_cell, m_parameters.ghost_reach_m + m_neighbours.skin_m());
  }
  auto& ps = m_cell.particles;
  const std::size_t n = local_count();
  const SlotsById slots(ps.id);  // the local particles and the ghosts
  PairList restored;
  for (std::size_t k = 0; k < whole.pairs.size(); ++k) {
    const std::int32_t a = slots.find(whole_ids[whole.pairs.i[k]]), b = slots.find(whole_ids[whole.pairs.j[k]]);
    const bool has_local = (a >= 0 && static_cast<std::size_t>(a) < n) || (b >= 0 && static_cast<std::size_t>(b) < n);
    if (!has_local) continue;
    if (a < 0 || b < 0)
      throw Error("internal: a stored pair reaches beyond this rank's ghosts (particle " +
                  std::to_string(whole_ids[a < 0 ? whole.pairs.i[k] : whole.pairs.j[k]]) + ")");
    restored.i.push_back(a);
    restored.j.push_back(b);
    for_each_field([k](const char*, auto& to, const auto& from) { to.push_back(from[k]); }, restored, whole.pairs);
  }
  index_pairs(restored, ps, n);
  m_pairs = std::move(restored);
  m_bonds.set_list(std::move(whole.bonds));
  if (!m_bonds.empty()) m_bonds.remap(ps, n);
  m_bonds.set_broke_in_last_pass(whole.bond_broke_in_last_step);
  std::vector<Vec3> reference;
  if (!whole.neighbour_reference_m.empty()) {
    reference.resize(n);
    for (std::size_t p = 0; p < n; ++p) reference[p] = whole.neighbour_reference_m[whole_slots.find(ps.id[p])];
  }
  m_neighbours.restore(std::move(reference), neighbour_builds);
  m_sort_at_next_build = true;
  reduce_plates();
  if (m_bonds.broke_in_last_pass()) m_next_step_rebuilds = true;
  // (none of it enters reduce_plates: the decision made ahead there still holds)
  m_step_count = clock.step_count;
  m_time_s = clock.time_s;
  m_top_plate_displacement_x_m = clock.top_plate_displacement_x_m;
  m_top_plate_velocity_m_per_s = clock.top_plate_velocity_m_per_s;
  if (stored_plate_forces) m_plate_forces = *stored_plate_forces;
}

}  // namespace gouge
