#include "bench/tiled_state.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "bench/gouge_steady_shear.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "engine/checkpoint.h"
#include "engine/simulation.h"
#include "io/config_toml.h"

namespace gouge::bench {

namespace fs = std::filesystem;

namespace {

template <class T>
std::vector<T> tiled(const std::vector<T>& v, const std::vector<std::size_t>& source_of) {
  if (v.empty()) return {};
  std::vector<T> out(source_of.size());
  for (std::size_t p = 0; p < source_of.size(); ++p) out[p] = v[source_of[p]];
  return out;
}

}  // namespace

WholeState tile_along_x(const WholeState& whole, int copies) {
  if (copies < 1) throw Error("tiling: copies must be at least 1, not " + std::to_string(copies));
  const ShearCell& c = whole.cell;
  if (!c.box.periodic[0]) throw Error("tiling: the cell is not periodic in x");
  const double lx = c.box.length().x;
  const std::size_t n = c.particles.size();
  const std::size_t k = static_cast<std::size_t>(copies);
  // Slots: each group (gouge, bottom, top) holds copy 0's members, then copy 1's, ...
  const std::size_t begin[3] = {0, c.bottom_begin, c.top_begin};
  const std::size_t end[3] = {c.gouge_count, c.bottom_end, c.top_end};
  if (c.bottom_begin != c.gouge_count || c.top_begin != c.bottom_end || c.top_end != n)
    throw Error("tiling: the groups of the state are not gouge, bottom, top in a row");
  std::vector<std::size_t> source_of(n * k), copy_of(n * k);
  std::vector<std::size_t> slot_of(n * k);  // [copy * n + original slot] -> tiled slot
  for (int g = 0; g < 3; ++g)
    for (std::size_t copy = 0; copy < k; ++copy)
      for (std::size_t p = begin[g]; p < end[g]; ++p) {
        const std::size_t slot = k * begin[g] + copy * (end[g] - begin[g]) + (p - begin[g]);
        source_of[slot] = p;
        copy_of[slot] = copy;
        slot_of[copy * n + p] = slot;
      }

  WholeState out;
  ShearCell& t = out.cell;
  t.box = c.box;
  t.box.hi.x = c.box.lo.x + static_cast<double>(k) * lx;
  t.gouge_count = k * c.gouge_count;
  t.bottom_begin = k * c.bottom_begin;
  t.bottom_end = t.top_begin = k * c.bottom_end;
  t.top_end = k * c.top_end;
  t.mean_diameter_m = c.mean_diameter_m;
  t.plate_diameter_m = c.plate_diameter_m;
  const ParticleStore& ps = c.particles;
  ParticleStore& ts = t.particles;
  // every field copied, then the ids and positions of the copies set
  for_each_field([&](const char*, auto& to, const auto& from) { to = tiled(from, source_of); }, ts, ps);
  for (std::size_t s = 0; s < n * k; ++s) {
    const std::size_t p = source_of[s];
    ts.id[s] = ps.id[p] * copies + static_cast<std::int64_t>(copy_of[s]);
    ts.position_m[s] = ps.position_m[p] + Vec3{static_cast<double>(copy_of[s]) * lx, 0.0, 0.0};
  }
  for_each_field([&](const char*, auto& to, const auto& from) { to = tiled(from, source_of); }, out.walls, whole.walls);
  if (!whole.neighbour_reference_m.empty()) {
    // Beside the particle's new position, as it was beside the old one (a particle that
    // crossed the boundary since the last build has its reference on the other side).
    out.neighbour_reference_m.resize(n * k);
    for (std::size_t s = 0; s < n * k; ++s) {
      const std::size_t p = source_of[s];
      out.neighbour_reference_m[s] =
          ts.position_m[s] + minimum_image(c.box, ps.position_m[p], whole.neighbour_reference_m[p]);
    }
  }

  const PairList& pairs = whole.pairs;
  PairList& tp = out.pairs;
  for (std::size_t copy = 0; copy < k; ++copy)
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      const auto a = static_cast<std::size_t>(pairs.i[q]), b = static_cast<std::size_t>(pairs.j[q]);
      // j's image next to i is `shift` boxes away from j's stored position: in copy - shift.
      const auto shift = static_cast<std::int64_t>(std::nearbyint((ps.position_m[b].x - ps.position_m[a].x) / lx));
      const auto copy_b = static_cast<std::size_t>(
          ((static_cast<std::int64_t>(copy) - shift) % copies + copies) % copies);
      tp.i.push_back(static_cast<std::int32_t>(slot_of[copy * n + a]));
      tp.j.push_back(static_cast<std::int32_t>(slot_of[copy_b * n + b]));
      for_each_field([q](const char*, auto& to, const auto& from) { to.push_back(from[q]); }, tp, pairs);
    }
  return out;
}

namespace {

// What the tiled folder was made from: a prepared state made again (another gouge) has another
// checkpoint, even when it ends at the same step and strain.
nlohmann::json tiled_marker(const fs::path& prepared_dir, int copies) {
  const fs::path checkpoint = prepared_dir / "checkpoint.h5";
  return {{"copies", copies},
          {"prepared", read_prepared_marker(prepared_dir)},
          {"checkpoint_bytes", fs::file_size(checkpoint)},
          {"checkpoint_written", fs::last_write_time(checkpoint).time_since_epoch().count()}};
}

}  // namespace

bool tiled_state_is_usable(const fs::path& prepared_dir, const fs::path& tiled_dir, int copies) {
  if (!fs::exists(tiled_dir / kPreparedMarkerName) || !fs::exists(tiled_dir / "checkpoint.h5")) return false;
  try {
    return read_prepared_marker(tiled_dir).value("tiled", nlohmann::json()) ==
           tiled_marker(prepared_dir, copies);
  } catch (const std::exception&) {
    return false;
  }
}

void make_tiled_state(const fs::path& prepared_dir, const fs::path& tiled_dir, int copies) {
  if (!fs::exists(prepared_dir / kPreparedMarkerName))
    throw Error(prepared_dir.string() + " holds no prepared benchmark state to tile");
  const SimulationConfig config = parse_config_toml(prepared_dir / "config.toml");
  const fs::path checkpoint = prepared_dir / "checkpoint.h5";
  Simulation original(config, read_checkpoint_cell(checkpoint));
  RunProgress progress;
  read_checkpoint(checkpoint, original, progress);

  SimulationConfig bigger = config;
  bigger.cell.particles *= copies;
  bigger.cell.length_x_diameters *= copies;
  WholeState whole = tile_along_x(gather_whole_state(original), copies);
  Simulation sim(bigger, whole.cell);
  sim.set_motion(original.motion());
  const RunClock clock{original.step_count(), original.time_s(), original.top_plate_displacement_x_m(),
                       original.top_plate_velocity_m_per_s()};
  sim.restore(std::move(whole), original.neighbours().builds(), clock);  // (the plate forces: sums of the copies')
  if (sim.dt_s() != original.dt_s()) throw Error("internal: the tiled cell has another time step");

  // Built beside the final folder and renamed: a half-made folder is never taken for a state.
  const fs::path building = tiled_dir.string() + ".building";
  fs::remove_all(building);
  fs::create_directories(building);
  write_text_atomically(building / "config.toml", config_to_toml(bigger));
  fs::copy_file(prepared_dir / "timeseries.csv", building / "timeseries.csv");
  write_checkpoint(building / "checkpoint.h5", sim, progress, config_to_toml(bigger));
  write_text_atomically(building / kPreparedMarkerName,
                        nlohmann::json{{"tiled", tiled_marker(prepared_dir, copies)}}.dump(2) + "\n");
  fs::remove_all(tiled_dir);
  fs::rename(building, tiled_dir);
}

}  // namespace gouge::bench
