#include "io/readers/esys_wall_series.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/vec3.h"
#include "io/readers/plate_force_file.h"
#include "io/readers/text_file.h"

namespace gouge::readers {
namespace {

// Every line's wall vectors: lines[i][w] is wall w's vector on line i.
std::vector<std::vector<Vec3>> read_raw_series(const std::filesystem::path& path, int walls) {
  TextFile file(path);
  std::vector<std::vector<Vec3>> lines;
  std::string_view line;
  while (file.next_line(line)) {
    const auto t = split_whitespace(line);
    if (t.empty()) continue;
    if (t.size() != static_cast<std::size_t>(3 * walls)) {
      file.fail(fmt::format("expected {} values (x y z of each of {} walls, a RAW_SERIES line of a "
                            "WallVectorFieldSaver), got {}", 3 * walls, walls, t.size()));
    }
    std::vector<Vec3> v(static_cast<std::size_t>(walls));
    for (std::size_t c = 0; c < t.size(); ++c) v[c / 3][static_cast<int>(c % 3)] = parse_double(t[c], file, c + 1, "value");
    lines.push_back(std::move(v));
  }
  if (lines.empty()) throw Error(fmt::format("{}: no lines: expected an ESyS-Particle wall series", file.name()));
  return lines;
}

}  // namespace

std::vector<TimeseriesRow> read_esys_wall_series(const std::filesystem::path& force_file,
                                                 const std::filesystem::path& position_file,
                                                 const EsysWallSeriesLayout& l) {
  if (l.step_interval <= 0)
    throw Error(fmt::format("{}: the wall series needs its steps: --plate-force-steps FIRST:INTERVAL (the field "
                            "saver's beginTimeStep and timeStepIncr)", force_file.string()));
  const int walls = std::max(l.bottom_wall, l.top_wall) + 1;
  const auto force = read_raw_series(force_file, walls);
  const auto position = read_raw_series(position_file, walls);
  if (force.size() != position.size()) {
    throw Error(fmt::format("{} has {} lines but {} has {}: expected the Force and Position series of the same "
                            "saver settings", force_file.string(), force.size(), position.size(), position_file.string()));
  }
  const auto b = static_cast<std::size_t>(l.bottom_wall), t = static_cast<std::size_t>(l.top_wall);
  const int s = l.shear_axis, n = l.normal_axis;
  // The shear starts when the top wall first moves along the shear axis.
  std::size_t start = 0;
  while (start + 1 < position.size() && position[start + 1][t][s] == position[0][t][s]) ++start;
  const double thickness0 = position[start][t][n] - position[start][b][n];
  if (!(std::fabs(thickness0) > 0.0))
    throw Error(fmt::format("{}: the top and bottom walls are at the same height: is the wall order right "
                            "(--esys-wall-order)?", position_file.string()));
  std::vector<TimeseriesRow> rows;
  rows.reserve(force.size());
  for (std::size_t i = 0; i < force.size(); ++i) {
    TimeseriesRow r = unknown_shear_row();
    r.step = l.first_step + static_cast<std::int64_t>(i) * l.step_interval;
    if (l.timestep_s > 0) r.time_s = static_cast<double>(r.step) * l.timestep_s;
    r.stage = i <= start ? "compaction" : "shear";
    r.shear_strain = (position[i][t][s] - position[0][t][s]) / std::fabs(thickness0);
    r.thickness_m = std::fabs(position[i][t][n] - position[i][b][n]);
    const auto friction = [&](const Vec3& f) { return f[n] != 0.0 ? -f[s] / f[n] : std::nan(""); };
    r.friction_top = friction(force[i][t]);
    r.friction_bottom = friction(force[i][b]);
    r.friction = std::isfinite(r.friction_top) && std::isfinite(r.friction_bottom)
                     ? 0.5 * (r.friction_top + r.friction_bottom)
                     : std::nan("");
    rows.push_back(r);
  }
  return rows;
}

}  // namespace gouge::readers
