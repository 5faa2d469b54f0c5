#include "engine/checkpoint.h"

#include "core/atomic_file.h"
#include "core/error.h"
#include "engine/whole_state.h"
#include "io/hdf5_file.h"

namespace gouge {

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::approach: return "approach";
    case Stage::compaction: return "compaction";
    case Stage::shear: return "shear";
    case Stage::finished: return "finished";
  }
  return "unknown";
}

namespace {

// 2: particles in a fixed order (gouge, bottom, top, each by id) and pairs oriented by id,
// whatever the rank count that wrote it.
constexpr std::int64_t checkpoint_version = 2;

std::vector<std::int64_t> widen(const std::vector<std::int32_t>& v) { return {v.begin(), v.end()}; }
std::vector<std::int32_t> narrow(const std::vector<std::int64_t>& v) { return {v.begin(), v.end()}; }

std::vector<std::uint8_t> roles_to_bytes(const std::vector<Role>& roles) {
  std::vector<std::uint8_t> out(roles.size());
  for (std::size_t k = 0; k < roles.size(); ++k) out[k] = static_cast<std::uint8_t>(roles[k]);
  return out;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Simulation& sim,
                      const RunProgress& pr) {
  const WholeState whole = gather_whole_state(sim);
  if (!sim.comm().is_root()) return;
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    h5::Location f = h5::create_file(tmp);
    f.set_attribute("format", std::string("gouge-checkpoint"));
    f.set_attribute("format_version", checkpoint_version);
    const auto& c = whole.cell;
    const auto& ps = c.particles;
    auto cell = f.create_group("cell");
    cell.write("box_lo", std::vector<Vec3>{c.box.lo});
    cell.write("box_hi", std::vector<Vec3>{c.box.hi});
    cell.write("periodic", std::vector<std::uint8_t>{c.box.periodic[0], c.box.periodic[1], c.box.periodic[2]});
    cell.write("ranges", std::vector<std::int64_t>{
        static_cast<std::int64_t>(c.gouge_count), static_cast<std::int64_t>(c.bottom_begin),
        static_cast<std::int64_t>(c.bottom_end), static_cast<std::int64_t>(c.top_begin),
        static_cast<std::int64_t>(c.top_end)});
    cell.set_attribute("mean_diameter_m", c.mean_diameter_m);
    cell.set_attribute("plate_diameter_m", c.plate_diameter_m);
    auto p = f.create_group("particles");
    p.write("id", ps.id);
    p.write("role", roles_to_bytes(ps.role));
    p.write("radius", ps.radius_m);
    p.write("mass", ps.mass_kg);
    p.write("inverse_mass", ps.inverse_mass);
    p.write("inverse_inertia", ps.inverse_inertia);
    p.write("position", ps.position_m);
    p.write("velocity", ps.velocity_m_per_s);
    p.write("angular_velocity", ps.angular_velocity_rad_per_s);
    p.write("force", ps.force_n);
    p.write("torque", ps.torque_n_m);
    p.write("neighbour_reference_position", whole.neighbour_reference_m);
    auto pairs = f.create_group("pairs");
    pairs.write("i", widen(whole.pairs.i));
    pairs.write("j", widen(whole.pairs.j));
    pairs.write("spring", whole.pairs.spring_m);
    pairs.write("force_on_i", whole.pairs.force_on_i_n);
    pairs.write("torque_on_i", whole.pairs.torque_on_i_n_m);
    pairs.write("torque_on_j", whole.pairs.torque_on_j_n_m);
    auto walls = f.create_group("walls");
    walls.write("spring_lo", whole.wall_spring_lo_m);
    walls.write("spring_hi", whole.wall_spring_hi_m);
    walls.write("force_lo", whole.wall_force_lo_n);
    walls.write("force_hi", whole.wall_force_hi_n);
    auto s = f.create_group("state");
    s.set_attribute("step", sim.step_count());
    s.set_attribute("time_s", sim.time_s());
    s.set_attribute("dt_s", sim.dt_s());
    s.set_attribute("neighbour_builds", sim.neighbours().builds());
    s.set_attribute("top_plate_displacement_x_m", sim.top_plate_displacement_x_m());
    s.write("top_plate_velocity", std::vector<Vec3>{sim.top_plate_velocity_m_per_s()});
    s.write("plate_forces", std::vector<Vec3>{sim.plate_forces().top_n, sim.plate_forces().bottom_n});
    s.set_attribute("vertical_control", static_cast<std::int64_t>(sim.motion().vertical));
    s.set_attribute("approach_velocity_m_per_s", sim.motion().approach_velocity_m_per_s);
    s.set_attribute("shear_velocity_m_per_s", sim.motion().shear_velocity_m_per_s);
    auto r = f.create_group("progress");
    r.set_attribute("stage", static_cast<std::int64_t>(pr.stage));
    r.set_attribute("compaction_chunks", pr.compaction_chunks);
    r.set_attribute("chunk_start_step", pr.chunk_start_step);
    r.set_attribute("chunk_samples", pr.chunk_samples);
    r.set_attribute("chunk_sum_normal_top_pa", pr.chunk_sum_normal_top_pa);
    r.set_attribute("chunk_sum_normal_bottom_pa", pr.chunk_sum_normal_bottom_pa);
    r.set_attribute("shear_start_step", pr.shear_start_step);
    r.set_attribute("shear_start_thickness_m", pr.shear_start_thickness_m);
    r.set_attribute("shear_start_displacement_x_m", pr.shear_start_displacement_x_m);
    r.set_attribute("shear_velocity_m_per_s", pr.shear_velocity_m_per_s);
  });
}

ShearCell read_checkpoint_cell(const std::filesystem::path& path) {
  h5::Location f = h5::open_file(path);
  if (!f.has_attribute("format") || f.string_attribute("format") != "gouge-checkpoint")
    f.fail("not a gouge checkpoint");
  if (f.int64_attribute("format_version") != checkpoint_version)
    f.fail("written by another version of gouge (checkpoint format " +
           std::to_string(f.int64_attribute("format_version")) + ", this gouge reads " +
           std::to_string(checkpoint_version) + "): finish the run with the gouge that started it");
  ShearCell c;
  auto cell = f.open_group("cell");
  c.box.lo = cell.read_vec3s("box_lo").at(0);
  c.box.hi = cell.read_vec3s("box_hi").at(0);
  const auto periodic = cell.read_uint8s("periodic");
  for (int k = 0; k < 3; ++k) c.box.periodic[k] = periodic.at(k) != 0;
  const auto ranges = cell.read_int64s("ranges");
  if (ranges.size() != 5) cell.fail("bad 'ranges'");
  c.gouge_count = ranges[0];
  c.bottom_begin = ranges[1];
  c.bottom_end = ranges[2];
  c.top_begin = ranges[3];
  c.top_end = ranges[4];
  c.mean_diameter_m = cell.double_attribute("mean_diameter_m");
  c.plate_diameter_m = cell.double_attribute("plate_diameter_m");
  auto p = f.open_group("particles");
  auto& ps = c.particles;
  ps.id = p.read_int64s("id");
  for (auto b : p.read_uint8s("role")) ps.role.push_back(static_cast<Role>(b));
  ps.radius_m = p.read_doubles("radius");
  ps.mass_kg = p.read_doubles("mass");
  ps.inverse_mass = p.read_doubles("inverse_mass");
  ps.inverse_inertia = p.read_doubles("inverse_inertia");
  ps.position_m = p.read_vec3s("position");
  ps.velocity_m_per_s = p.read_vec3s("velocity");
  ps.angular_velocity_rad_per_s = p.read_vec3s("angular_velocity");
  ps.force_n = p.read_vec3s("force");
  ps.torque_n_m = p.read_vec3s("torque");
  return c;
}

void read_checkpoint(const std::filesystem::path& path, Simulation& sim, RunProgress& pr) {
  WholeState whole;
  whole.cell = read_checkpoint_cell(path);
  h5::Location f = h5::open_file(path);
  auto p = f.open_group("particles");
  auto s = f.open_group("state");
  whole.neighbour_reference_m = p.read_vec3s("neighbour_reference_position");
  auto pairs = f.open_group("pairs");
  whole.pairs.i = narrow(pairs.read_int64s("i"));
  whole.pairs.j = narrow(pairs.read_int64s("j"));
  whole.pairs.spring_m = pairs.read_vec3s("spring");
  whole.pairs.force_on_i_n = pairs.read_vec3s("force_on_i");
  whole.pairs.torque_on_i_n_m = pairs.read_vec3s("torque_on_i");
  whole.pairs.torque_on_j_n_m = pairs.read_vec3s("torque_on_j");
  auto walls = f.open_group("walls");
  whole.wall_spring_lo_m = walls.read_vec3s("spring_lo");
  whole.wall_spring_hi_m = walls.read_vec3s("spring_hi");
  whole.wall_force_lo_n = walls.read_vec3s("force_lo");
  whole.wall_force_hi_n = walls.read_vec3s("force_hi");
  // (the motion first: restoring decides whether the next step rebuilds, which its plate speed is part of)
  TopPlateMotion motion;
  motion.vertical = static_cast<VerticalControl>(s.int64_attribute("vertical_control"));
  motion.approach_velocity_m_per_s = s.double_attribute("approach_velocity_m_per_s");
  motion.shear_velocity_m_per_s = s.double_attribute("shear_velocity_m_per_s");
  sim.set_motion(motion);
  if (s.double_attribute("dt_s") != sim.dt_s())
    f.fail("the time step of the checkpoint differs from the configuration's: config.toml was changed");
  RunClock clock;
  clock.step_count = s.int64_attribute("step");
  clock.time_s = s.double_attribute("time_s");
  clock.top_plate_displacement_x_m = s.double_attribute("top_plate_displacement_x_m");
  clock.top_plate_velocity_m_per_s = s.read_vec3s("top_plate_velocity").at(0);
  const auto pf = s.read_vec3s("plate_forces");
  sim.restore(std::move(whole), s.int64_attribute("neighbour_builds"), clock, PlateForces{pf.at(0), pf.at(1)});
  auto r = f.open_group("progress");
  pr.stage = static_cast<Stage>(r.int64_attribute("stage"));
  pr.compaction_chunks = r.int64_attribute("compaction_chunks");
  pr.chunk_start_step = r.int64_attribute("chunk_start_step");
  pr.chunk_samples = r.int64_attribute("chunk_samples");
  pr.chunk_sum_normal_top_pa = r.double_attribute("chunk_sum_normal_top_pa");
  pr.chunk_sum_normal_bottom_pa = r.double_attribute("chunk_sum_normal_bottom_pa");
  pr.shear_start_step = r.int64_attribute("shear_start_step");
  pr.shear_start_thickness_m = r.double_attribute("shear_start_thickness_m");
  pr.shear_start_displacement_x_m = r.double_attribute("shear_start_displacement_x_m");
  pr.shear_velocity_m_per_s = r.double_attribute("shear_velocity_m_per_s");
}

}  // namespace gouge
