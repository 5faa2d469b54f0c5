#include "engine/checkpoint.h"

#include <algorithm>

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
// whatever the rank count that wrote it. 3: the particles' orientation and grain, the bonds
// (version 2 is read as a run without bonds). 4: the run's configuration (the resolved
// config.toml it was written under), and the file's checksum in its user block (io/hdf5_file).
constexpr std::int64_t checkpoint_version = 4;
constexpr const char* kRunConfigAttribute = "run_config_toml";

std::vector<std::int64_t> widen(const std::vector<std::int32_t>& v) { return {v.begin(), v.end()}; }
std::vector<std::int32_t> narrow(const std::vector<std::int64_t>& v) { return {v.begin(), v.end()}; }

// One array of a for_each_field list as a dataset, by its element type.
template <class T>
void write_field(const h5::Location& group, const char* name, const std::vector<T>& v) {
  group.write(name, v);
}
void write_field(const h5::Location& group, const char* name, const std::vector<Role>& roles) {
  std::vector<std::uint8_t> out(roles.size());
  for (std::size_t k = 0; k < roles.size(); ++k) out[k] = static_cast<std::uint8_t>(roles[k]);
  group.write(name, out);
}
void read_field(const h5::Location& group, const char* name, std::vector<double>& v) { v = group.read_doubles(name); }
void read_field(const h5::Location& group, const char* name, std::vector<std::int64_t>& v) { v = group.read_int64s(name); }
void read_field(const h5::Location& group, const char* name, std::vector<Vec3>& v) { v = group.read_vec3s(name); }
void read_field(const h5::Location& group, const char* name, std::vector<Role>& v) {
  v.clear();
  for (auto b : group.read_uint8s(name)) v.push_back(static_cast<Role>(b));
}
// (quaternions as 4 N doubles: w x y z of each)
void write_field(const h5::Location& group, const char* name, const std::vector<physics::Quaternion>& q) {
  std::vector<double> flat;
  flat.reserve(4 * q.size());
  for (const auto& r : q) flat.insert(flat.end(), {r.w, r.x, r.y, r.z});
  group.write(name, flat);
}
void read_field(const h5::Location& group, const char* name, std::vector<physics::Quaternion>& q) {
  const auto flat = group.read_doubles(name);
  if (flat.size() % 4 != 0) group.fail(std::string("'") + name + "' does not hold 4 numbers a quaternion");
  q.resize(flat.size() / 4);
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = {flat[4 * k], flat[4 * k + 1], flat[4 * k + 2], flat[4 * k + 3]};
}

// Writes (reads) every array of `fields` (a store with a for_each_field list) into `group`.
template <class Fields>
void write_fields(const h5::Location& group, const Fields& fields) {
  for_each_field([&](const char* name, const auto& v) { write_field(group, name, v); }, fields);
}
// (a field that a checkpoint of format 2 did not have, the particles' orientation and grain,
// keeps its default: `fill(v)` gets the arrays it lacks)
template <class Fields, class Fill>
void read_fields(const h5::Location& group, Fields& fields, Fill&& fill) {
  const char* first_name = nullptr;
  std::size_t rows = 0;
  for_each_field([&](const char* name, auto& v) {
    if (group.exists(name)) read_field(group, name, v); else fill(v);
    // (one row an item in every array: a damaged file is refused here, not indexed past its end)
    if (!first_name) {
      first_name = name;
      rows = v.size();
    } else if (v.size() != rows) {
      group.fail(std::string("dataset '") + name + "' has " + std::to_string(v.size()) + " rows, '" + first_name +
                 "' " + std::to_string(rows));
    }
  }, fields);
}
template <class Fields>
void read_fields(const h5::Location& group, Fields& fields) {
  read_fields(group, fields, [&](auto&) { group.fail("a dataset is missing"); });
}


// Every index and count the state uses is checked before it is used: a file that HDF5 reads
// but that holds numbers no run wrote is refused naming the file and what is wrong in it.
void check_cell(const h5::Location& f, const ShearCell& c) {
  const std::size_t count = c.particles.id.size();
  if (!(c.gouge_count <= c.bottom_begin && c.bottom_begin <= c.bottom_end && c.bottom_end <= c.top_begin &&
        c.top_begin <= c.top_end && c.top_end <= count))
    f.fail("/cell/ranges (" + std::to_string(c.gouge_count) + ", " + std::to_string(c.bottom_begin) + ", " +
           std::to_string(c.bottom_end) + ", " + std::to_string(c.top_begin) + ", " + std::to_string(c.top_end) +
           ") do not fit " + std::to_string(count) + " particles");
  std::vector<std::int64_t> ids = c.particles.id;
  std::sort(ids.begin(), ids.end());
  if (!ids.empty() && ids.front() < 0) f.fail("/particles/id holds a negative id (" + std::to_string(ids.front()) + ")");
  if (const auto twice = std::adjacent_find(ids.begin(), ids.end()); twice != ids.end())
    f.fail("/particles/id holds id " + std::to_string(*twice) + " twice");
  for (const Role r : c.particles.role)
    if (static_cast<unsigned>(r) > static_cast<unsigned>(Role::bottom))
      f.fail("/particles/role holds " + std::to_string(static_cast<unsigned>(r)) + ", not a particle role");
  if (!(c.box.hi.x > c.box.lo.x && c.box.hi.y > c.box.lo.y && c.box.hi.z > c.box.lo.z))
    f.fail("/cell/box_lo and box_hi do not span a box");
  for (std::size_t b = 0; b < c.bonds.size(); ++b)
    if (!std::binary_search(ids.begin(), ids.end(), c.bonds.id_i[b]) ||
        !std::binary_search(ids.begin(), ids.end(), c.bonds.id_j[b]) || c.bonds.id_i[b] == c.bonds.id_j[b])
      f.fail("/bonds: bond " + std::to_string(b) + " joins particles " + std::to_string(c.bonds.id_i[b]) + " and " +
             std::to_string(c.bonds.id_j[b]) + ", not two particles of the file");
}

void check_state(const h5::Location& f, const WholeState& whole) {
  const std::size_t count = whole.cell.particles.id.size();
  for (std::size_t k = 0; k < whole.pairs.size(); ++k)
    if (whole.pairs.i[k] < 0 || whole.pairs.j[k] < 0 || static_cast<std::size_t>(whole.pairs.i[k]) >= count ||
        static_cast<std::size_t>(whole.pairs.j[k]) >= count || whole.pairs.i[k] == whole.pairs.j[k])
      f.fail("/pairs: pair " + std::to_string(k) + " joins slots " + std::to_string(whole.pairs.i[k]) + " and " +
             std::to_string(whole.pairs.j[k]) + ", not two of the " + std::to_string(count) + " particles");
  if (!whole.neighbour_reference_m.empty() && whole.neighbour_reference_m.size() != count)
    f.fail("/particles/neighbour_reference_position has " + std::to_string(whole.neighbour_reference_m.size()) +
           " rows for " + std::to_string(count) + " particles");
  if (!whole.walls.spring_lo_m.empty() && whole.walls.spring_lo_m.size() != count)
    f.fail("/walls has " + std::to_string(whole.walls.spring_lo_m.size()) + " rows for " + std::to_string(count) +
           " particles");
}

template <class Enum>
Enum enum_attribute(const h5::Location& group, const char* name, Enum last) {
  const std::int64_t v = group.int64_attribute(name);
  if (v < 0 || v > static_cast<std::int64_t>(last))
    group.fail("attribute '" + std::string(name) + "' holds " + std::to_string(v) + ", not one of 0 to " +
               std::to_string(static_cast<std::int64_t>(last)));
  return static_cast<Enum>(v);
}

h5::Location open_checkpoint(const std::filesystem::path& path) {
  bool has_checksum = false;
  h5::Location f = h5::open_file(path, &has_checksum);
  if (!f.has_attribute("format") || f.string_attribute("format") != "gouge-checkpoint")
    f.fail("not a gouge checkpoint");
  const std::int64_t version = f.int64_attribute("format_version");
  if (version != checkpoint_version && version != 3 && version != 2)
    f.fail("written by another version of gouge (checkpoint format " + std::to_string(version) +
           ", this gouge reads 2 to " + std::to_string(checkpoint_version) +
           "): finish the run with the gouge that started it");
  if (version >= 4 && !has_checksum) f.fail("damaged: the checksum gouge writes at the file's start is missing");
  return f;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const Simulation& sim,
                      const RunProgress& pr, const std::string& run_config_toml) {
  const WholeState whole = gather_whole_state(sim);
  if (!sim.comm().is_root()) return;
  h5::write_file(path, [&](const h5::Location& f) {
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
    write_fields(p, ps);
    p.write("neighbour_reference_position", whole.neighbour_reference_m);
    auto pairs = f.create_group("pairs");
    pairs.write("i", widen(whole.pairs.i));
    pairs.write("j", widen(whole.pairs.j));
    write_fields(pairs, whole.pairs);
    write_fields(f.create_group("walls"), whole.walls);
    if (whole.bonds.size() > 0 || whole.bond_broke_in_last_step) {  // (breakable grains only)
      auto bonds = f.create_group("bonds");
      write_fields(bonds, whole.bonds);
      bonds.set_attribute("broke_in_last_step", static_cast<std::int64_t>(whole.bond_broke_in_last_step));
    }
    auto s = f.create_group("state");
    if (!run_config_toml.empty()) s.set_attribute(kRunConfigAttribute, run_config_toml);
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
    r.set_attribute("timeseries_bytes", pr.timeseries.bytes);
    r.set_attribute("timeseries_crc32", static_cast<std::int64_t>(pr.timeseries.crc32));
    r.set_attribute("timeseries_last_row_at", pr.timeseries.last_row_at);
    r.set_attribute("closing_snapshot_extra", static_cast<std::int64_t>(pr.closing_snapshot_extra));
    // (only with analysis.every_steps: a run without the series keeps the same file)
    if (pr.analysis_series.bytes >= 0) {
      r.set_attribute("analysis_series_bytes", pr.analysis_series.bytes);
      r.set_attribute("analysis_series_crc32", static_cast<std::int64_t>(pr.analysis_series.crc32));
      r.set_attribute("analysis_series_last_row_at", pr.analysis_series.last_row_at);
    }
  });
}

std::string read_checkpoint_run_config(const std::filesystem::path& path) {
  const h5::Location f = open_checkpoint(path);
  const auto s = f.open_group("state");
  return s.has_attribute(kRunConfigAttribute) ? s.string_attribute(kRunConfigAttribute) : std::string();
}

namespace {

// The cell of an opened checkpoint (read_checkpoint reads the rest from the same opening).
ShearCell read_cell(const h5::Location& f) {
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
  if (f.exists("bonds")) read_fields(f.open_group("bonds"), c.bonds);  // (they bound the time step)
  c.mean_diameter_m = cell.double_attribute("mean_diameter_m");
  c.plate_diameter_m = cell.double_attribute("plate_diameter_m");
  auto p = f.open_group("particles");
  auto& ps = c.particles;
  const std::size_t count = p.read_int64s("id").size();
  read_fields(p, ps, [&](auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    if constexpr (std::is_same_v<T, std::int64_t>) v.assign(count, -1);  // (grain: none)
    else v.assign(count, T{});                                            // (orientation: the identity)
  });
  check_cell(f, c);
  return c;
}

}  // namespace

ShearCell read_checkpoint_cell(const std::filesystem::path& path) { return read_cell(open_checkpoint(path)); }

void read_checkpoint(const std::filesystem::path& path, Simulation& sim, RunProgress& pr) {
  WholeState whole;
  const h5::Location f = open_checkpoint(path);
  whole.cell = read_cell(f);
  auto p = f.open_group("particles");
  auto s = f.open_group("state");
  whole.neighbour_reference_m = p.read_vec3s("neighbour_reference_position");
  auto pairs = f.open_group("pairs");
  whole.pairs.i = narrow(pairs.read_int64s("i"));
  whole.pairs.j = narrow(pairs.read_int64s("j"));
  read_fields(pairs, whole.pairs);
  if (whole.pairs.j.size() != whole.pairs.i.size() || whole.pairs.spring_m.size() != whole.pairs.i.size())
    pairs.fail("datasets 'i', 'j' and 'spring' differ in length");
  read_fields(f.open_group("walls"), whole.walls);
  check_state(f, whole);
  if (f.exists("bonds")) {  // (format 3; read_checkpoint_cell read the list)
    whole.bonds = std::move(whole.cell.bonds);
    whole.bond_broke_in_last_step = f.open_group("bonds").int64_attribute("broke_in_last_step") != 0;
  }
  // (the motion first: restoring decides whether the next step rebuilds, which its plate speed is part of)
  TopPlateMotion motion;
  motion.vertical = enum_attribute(s, "vertical_control", VerticalControl::servo);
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
  pr.stage = enum_attribute(r, "stage", Stage::finished);
  pr.compaction_chunks = r.int64_attribute("compaction_chunks");
  pr.chunk_start_step = r.int64_attribute("chunk_start_step");
  pr.chunk_samples = r.int64_attribute("chunk_samples");
  pr.chunk_sum_normal_top_pa = r.double_attribute("chunk_sum_normal_top_pa");
  pr.chunk_sum_normal_bottom_pa = r.double_attribute("chunk_sum_normal_bottom_pa");
  pr.shear_start_step = r.int64_attribute("shear_start_step");
  pr.shear_start_thickness_m = r.double_attribute("shear_start_thickness_m");
  pr.shear_start_displacement_x_m = r.double_attribute("shear_start_displacement_x_m");
  pr.shear_velocity_m_per_s = r.double_attribute("shear_velocity_m_per_s");
  if (r.has_attribute("timeseries_bytes")) {  // (format 4)
    pr.timeseries.bytes = r.int64_attribute("timeseries_bytes");
    pr.timeseries.crc32 = static_cast<std::uint32_t>(r.int64_attribute("timeseries_crc32"));
    pr.timeseries.last_row_at = r.int64_attribute("timeseries_last_row_at");
    pr.closing_snapshot_extra = r.int64_attribute("closing_snapshot_extra") != 0;
    if (pr.timeseries.bytes < -1 || (pr.timeseries.last_row_at >= 0 && pr.timeseries.last_row_at >= pr.timeseries.bytes))
      r.fail("the timeseries.csv record does not fit itself");
  }
  if (r.has_attribute("analysis_series_bytes")) {  // (a run with analysis.every_steps)
    pr.analysis_series.bytes = r.int64_attribute("analysis_series_bytes");
    pr.analysis_series.crc32 = static_cast<std::uint32_t>(r.int64_attribute("analysis_series_crc32"));
    pr.analysis_series.last_row_at = r.int64_attribute("analysis_series_last_row_at");
    if (pr.analysis_series.bytes < -1 ||
        (pr.analysis_series.last_row_at >= 0 && pr.analysis_series.last_row_at >= pr.analysis_series.bytes))
      r.fail("the analysis_series.csv record does not fit itself");
  }
}

}  // namespace gouge
