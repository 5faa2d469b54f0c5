#include "analysis/analysis_json.h"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <unordered_map>

#include <fmt/format.h>

#include "analysis/axis_angle.h"

namespace gouge::analysis {

using nlohmann::json;

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

namespace {

json vec(const Vec3& v) { return json::array({v.x, v.y, v.z}); }

json fabric_json(const Fabric& f) {
  json t = json::array();
  for (const auto& row : f.tensor) t.push_back(json::array({row[0], row[1], row[2]}));
  return {{"n", f.n},
          {"tensor", t},
          {"eigenvalues", json::array({f.eigenvalues[0], f.eigenvalues[1], f.eigenvalues[2]})},
          {"principal_axis", vec(f.principal_axis)},
          {"angle_deg", number_or_null(f.angle_deg)},
          {"angle_acute_deg", number_or_null(f.angle_acute_deg)},
          {"anisotropy", number_or_null(f.anisotropy)}};
}

json histogram_json(const Histogram& h, bool log_scale) {
  json j;
  j[log_scale ? "log10_lo" : "lo"] = h.lo;
  j[log_scale ? "log10_hi" : "hi"] = h.hi;
  j["bins"] = h.counts.size();
  j["counts"] = h.counts;
  j["underflow"] = h.underflow;
  j["overflow"] = h.overflow;
  return j;
}

json geometry_json(std::uint32_t label, const ClusterInfo& info, const ClusterGeometry& g) {
  return {{"label", label},
          {"size", info.size},
          {"contacts", info.contacts},
          {"top_particles", info.top_particles},
          {"bottom_particles", info.bottom_particles},
          {"gyration_eigenvalues_m2", json::array({g.gyration_m2[0], g.gyration_m2[1], g.gyration_m2[2]})},
          {"radius_of_gyration_m", g.radius_of_gyration_m},
          {"linearity", number_or_null(g.linearity)},
          {"planarity", number_or_null(g.planarity)},
          {"isotropy", number_or_null(g.isotropy)},
          {"asphericity_m2", g.asphericity_m2},
          {"acylindricity_m2", g.acylindricity_m2},
          {"relative_shape_anisotropy", number_or_null(g.relative_shape_anisotropy)},
          {"long_axis", vec(g.long_axis)},
          {"long_axis_angle_deg", number_or_null(g.long_axis_angle_deg)},
          {"long_axis_angle_acute_deg", number_or_null(acute_angle_deg(g.long_axis_angle_deg))},
          {"long_axis_out_of_plane_deg", number_or_null(g.long_axis_out_of_plane_deg)},
          {"centroid_m", vec(g.centroid_m)},
          {"extent_m", vec(g.extent_m)}};
}

double rel(double F, double F_max) { return F_max > 0 ? F / F_max : NAN; }

}  // namespace

json snapshot_json(const SnapshotAnalysis& a, const std::optional<FrictionSample>& ts,
                   const std::string& file) {
  const auto& f = a.forces;
  const auto& sw = a.sweep;
  json j;
  j["file"] = file;
  j["step"] = a.step;
  j["time_s"] = a.time_s;
  j["shear_strain"] = number_or_null(a.shear_strain);
  j["source"] = a.source;
  j["force_measure"] = force_measure_name(a.force);
  j["shear_axis"] = a.shear_axis;
  j["normal_axis"] = a.normal_axis;
  if (ts) {
    j["timeseries"] = {{"step", ts->step},
                       {"stage", ts->stage.empty() ? json(nullptr) : json(ts->stage)},
                       {"friction", number_or_null(ts->friction)},
                       {"friction_top", number_or_null(ts->friction_top)},
                       {"friction_bottom", number_or_null(ts->friction_bottom)},
                       {"normal_stress_pa", number_or_null(ts->normal_stress_pa)},
                       {"shear_stress_pa", number_or_null(ts->shear_stress_pa)}};
  } else {
    j["timeseries"] = nullptr;
  }
  j["n_particles"] = a.n_particles;
  j["n_gouge_particles"] = a.n_gouge_particles;
  j["n_contacts"] = a.graph.n_contacts_total;
  j["n_force_contacts"] = f.n;
  j["n_gouge_contacts"] = a.graph.n_edges;
  j["n_top_contacts"] = a.graph.n_top;
  j["n_bottom_contacts"] = a.graph.n_bottom;
  j["n_ignored_contacts"] = a.graph.n_ignored;
  j["F_mean"] = number_or_null(f.F_mean);
  j["F_max"] = number_or_null(f.F_max);
  j["F_median"] = number_or_null(f.F_median);
  j["strong_fraction"] = number_or_null(f.strong_fraction);
  j["strong_force_share"] = number_or_null(f.strong_force_share);
  j["F_c"] = number_or_null(sw.F_c);
  j["F_c_rel"] = number_or_null(rel(sw.F_c, f.F_max));
  j["F_c_over_F_mean"] = number_or_null(f.F_mean > 0 ? sw.F_c / f.F_mean : NAN);
  j["K_plus_1"] = sw.percolates() ? json(sw.K_plus_1()) : json(nullptr);
  const SpanningPaths* paths = kp1_spanning_paths(a);  // inside the cluster of K+1
  j["chain_length"] = paths ? json(paths->chain_length) : json(nullptr);
  j["backbone"] = paths ? json(paths->backbone) : json(nullptr);
  j["dangling"] = paths ? json(paths->dangling()) : json(nullptr);
  j["spanning_clusters_at_F_c"] = sw.spanning_sizes_at_F_c.size();
  j["spanning_sizes_at_F_c"] = sw.spanning_sizes_at_F_c;
  j["network_contacts_at_F_c"] = sw.network_contacts_at_F_c;
  j["force_histogram"] = histogram_json(f.relative, false);
  j["force_histogram_log"] = histogram_json(f.log_relative, true);

  const auto& o = a.orientation;
  j["orientation"] = {{"bins", ContactOrientation::bins},
                      {"bin_width_deg", 180.0 / ContactOrientation::bins},
                      {"shear_normal", o.shear_normal},
                      {"shear_transverse", o.shear_transverse},
                      {"n_strong", o.n_strong},
                      {"strong_force_n", o.strong_force_n},
                      {"fabric_strong", fabric_json(o.fabric_strong)},
                      {"fabric_all", fabric_json(o.fabric_all)}};

  json curve = {{"F_t_rel", json::array()}, {"F_t", json::array()},
                {"spanning_clusters", json::array()}, {"largest_spanning_size", json::array()},
                {"spanning_particles", json::array()}, {"largest_cluster_size", json::array()},
                {"network_contacts", json::array()}};
  if (f.n > 0) {
    for (int k = 0; k < percolation_curve_samples; ++k) {
      const double r = 1.0 - double(k) / double(percolation_curve_samples - 1);
      const double F_t = r * f.F_max;
      const SweepPoint p = sw.at(F_t);
      curve["F_t_rel"].push_back(r);
      curve["F_t"].push_back(F_t);
      curve["spanning_clusters"].push_back(p.spanning_clusters);
      curve["largest_spanning_size"].push_back(p.largest_spanning_size);
      curve["spanning_particles"].push_back(p.spanning_particles);
      curve["largest_cluster_size"].push_back(p.largest_cluster_size);
      curve["network_contacts"].push_back(network_contact_count(a.graph, a.order, F_t));
    }
  }
  j["percolation_curve"] = curve;
  json events = json::array();
  for (const auto& e : sw.events)
    events.push_back({{"F_t", e.F_t},
                      {"F_t_rel", number_or_null(rel(e.F_t, f.F_max))},
                      {"event", e.merge ? "merge" : "new"},
                      {"size", e.size},
                      {"spanning_clusters", e.spanning_clusters}});
  j["spanning_events"] = events;
  j["spanning_events_truncated"] = sw.events_truncated;

  json thresholds = json::array();
  for (const auto& t : a.thresholds) {
    json tj = {{"name", t.spec.name}};
    if (!t.F_t) {
      tj["F_t"] = nullptr;
      tj["F_t_rel"] = nullptr;
      tj["network_contacts"] = 0;
      tj["clusters"] = 0;
      tj["largest_cluster_size"] = 0;
      tj["spanning_clusters"] = 0;
      tj["spanning"] = json::array();
    } else {
      const auto& c = t.clusters;
      tj["F_t"] = *t.F_t;
      tj["F_t_rel"] = number_or_null(rel(*t.F_t, f.F_max));
      tj["network_contacts"] = c.network_contacts;
      tj["clusters"] = c.clusters.size();
      tj["largest_cluster_size"] = c.largest_cluster_size();
      tj["spanning_clusters"] = c.spanning_clusters;
      json spanning = json::array();
      for (std::uint32_t l = 0; l < c.spanning_clusters; ++l) {
        json cluster = geometry_json(l, c.clusters[l], t.spanning_geometry[l]);
        if (l < t.spanning_paths.size()) {  // threshold 1Fc
          cluster["chain_length"] = t.spanning_paths[l].chain_length;
          cluster["backbone"] = t.spanning_paths[l].backbone;
          cluster["dangling"] = t.spanning_paths[l].dangling();
        }
        spanning.push_back(std::move(cluster));
      }
      tj["spanning"] = spanning;
    }
    thresholds.push_back(tj);
  }
  j["thresholds"] = thresholds;
  return j;
}

namespace {

// The network file's text, written in place into a string that grows by doubling: numbers are
// formatted straight into it and short pieces copied without a call (a string's back_inserter
// or a buffer's append per piece was most of the time of a network file).
class JsonText {
 public:
  // Room for n more chars.
  char* room(std::size_t n) {
    if (m_size + n > m_text.size()) m_text.resize(std::max(2 * m_text.size(), m_size + n));
    return m_text.data() + m_size;
  }
  JsonText& operator+=(std::string_view s) {
    std::memcpy(room(s.size()), s.data(), s.size());
    m_size += s.size();
    return *this;
  }
  JsonText& operator+=(char c) {
    *room(1) = c;
    ++m_size;
    return *this;
  }
  template <typename... Args>
  void format(fmt::format_string<Args...> f, Args&&... args) {
    *this += std::string_view(fmt::format(f, std::forward<Args>(args)...));
  }
  void integer(long long v) {
    const fmt::format_int text(v);
    *this += std::string_view(text.data(), text.size());
  }
  void number(double x) { m_size += compact_number(room(32), x); }
  std::size_t size() const { return m_size; }
  // Appends again the `length` chars written from `offset` on.
  void repeat(std::size_t offset, std::size_t length) {
    char* to = room(length);
    std::memcpy(to, m_text.data() + offset, length);
    m_size += length;
  }
  void reserve(std::size_t n) { room(n); }
  std::string take() {
    m_text.resize(m_size);
    return std::move(m_text);
  }

 private:
  std::string m_text;
  std::size_t m_size = 0;
};

}  // namespace

std::size_t compact_number(char* text, double x) {
  if (!std::isfinite(x)) {
    std::memcpy(text, "null", 4);
    return 4;
  }
  // printf's %.7g, which std::to_chars reproduces (C++20 [charconv.to.chars]) in less time than
  // fmt's "{:.7g}" (the same text).
  return std::size_t(std::to_chars(text, text + 32, x, std::chars_format::general, 7).ptr - text);
}

namespace {

// Compact numbers for the browser: 7 significant digits.
void append_number(JsonText& out, double x) { out.number(x); }

template <typename T, typename F>
void append_array(JsonText& out, const std::vector<T>& v, F&& put) {
  out += '[';
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) out += ',';
    put(out, v[k]);
  }
  out += ']';
}

void append_vec3s(JsonText& out, const std::vector<Vec3>& v) {
  out += '[';
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (k) out += ',';
    append_number(out, v[k].x);
    out += ',';
    append_number(out, v[k].y);
    out += ',';
    append_number(out, v[k].z);
  }
  out += ']';
}

}  // namespace

std::string network_json(const Snapshot& s, const SnapshotAnalysis& a, std::size_t max_contacts) {
  const auto& g = a.graph;
  // The cut: the smallest resolved threshold, or the strong contacts when none resolves.
  double cut = NAN;
  for (const auto& t : a.thresholds)
    if (t.F_t) cut = std::isnan(cut) ? *t.F_t : std::min(cut, *t.F_t);
  std::uint32_t count = 0;
  if (!std::isnan(cut)) {
    count = network_contact_count(g, a.order, cut);
  } else {
    for (std::uint32_t k = 0; k < a.order.size() && g.force_n[a.order[k]] > a.forces.F_mean; ++k) ++count;
    cut = count > 0 ? g.force_n[a.order[count - 1]] : a.forces.F_mean;
  }
  const bool truncated = count > max_contacts;
  if (truncated) {
    count = std::uint32_t(max_contacts);
    cut = count > 0 ? g.force_n[a.order[count - 1]] : cut;
  }

  // The plate particles by id: the far end of a boundary contact that is not a wall is one.
  std::unordered_map<std::int64_t, std::uint32_t> plate_of_id;
  for (std::size_t k = 0; k < s.particles.size(); ++k)
    if (s.particles.role[k] != Role::gouge) plate_of_id[s.particles.id[k]] = std::uint32_t(k);

  // Particles in the file, in snapshot order.
  std::vector<std::int32_t> file_index(s.particles.size(), -1);
  std::vector<std::uint32_t> contact_list(a.order.begin(), a.order.begin() + count);
  std::sort(contact_list.begin(), contact_list.end());  // snapshot order
  std::vector<std::int32_t> other_particle(contact_list.size(), -1);
  for (std::size_t q = 0; q < contact_list.size(); ++q) {
    const std::uint32_t c = contact_list[q];
    file_index[g.particle_of_node[g.node_a[c]]] = 0;
    const std::uint32_t sc = g.contact_index[c];
    if (!is_boundary_end(g.node_b[c])) {
      file_index[g.particle_of_node[g.node_b[c]]] = 0;
      other_particle[q] = std::int32_t(g.particle_of_node[g.node_b[c]]);
    } else {
      const std::int64_t i = s.contacts.id_i[sc], j = s.contacts.id_j[sc];
      const std::int64_t plate = s.particles.id[g.particle_of_node[g.node_a[c]]] == i ? j : i;
      if (!is_wall(plate)) {
        const std::uint32_t k = plate_of_id.at(plate);
        file_index[k] = 0;
        other_particle[q] = std::int32_t(k);
      }
    }
  }
  std::vector<std::int64_t> ids;
  std::vector<int> roles;
  std::vector<double> radii;
  std::vector<Vec3> positions;
  for (std::size_t k = 0; k < s.particles.size(); ++k) {
    if (file_index[k] < 0) continue;
    file_index[k] = std::int32_t(ids.size());
    ids.push_back(s.particles.id[k]);
    roles.push_back(int(s.particles.role[k]));
    radii.push_back(s.particles.radius_m[k]);
    positions.push_back(s.particles.position_m[k]);
  }

  std::vector<std::int32_t> ci, cj;
  std::vector<double> cF;
  std::vector<Vec3> p1;
  for (std::size_t q = 0; q < contact_list.size(); ++q) {
    const std::uint32_t c = contact_list[q];
    const std::uint32_t pa = g.particle_of_node[g.node_a[c]];
    ci.push_back(file_index[pa]);
    const bool wall = other_particle[q] < 0;
    cj.push_back(wall ? (g.node_b[c] == bottom_boundary ? -1 : -2)
                      : file_index[std::size_t(other_particle[q])]);
    cF.push_back(g.force_n[c]);
    p1.push_back(wall ? s.contacts.contact_point_m[g.contact_index[c]]
                      : s.particles.position_m[pa] + g.branch_m[c]);
  }

  JsonText out;
  out.reserve(256 + contact_list.size() * 120 + ids.size() * 60);
  out.format(R"({{"format":"gouge-network","format_version":1,"step":{},"shear_strain":)", a.step);
  append_number(out, a.shear_strain);
  out.format(R"(,"shear_axis":{},"normal_axis":{},"box":{{"lo":)", a.shear_axis, a.normal_axis);
  append_vec3s(out, {s.box.lo});
  out += R"(,"hi":)";
  append_vec3s(out, {s.box.hi});
  out.format(R"(,"periodic":[{},{},{}]}})", s.box.periodic[0], s.box.periodic[1], s.box.periodic[2]);
  out += R"(,"F_mean":)";
  append_number(out, a.forces.F_mean);
  out += R"(,"F_max":)";
  append_number(out, a.forces.F_max);
  out += R"(,"F_c":)";
  append_number(out, a.sweep.F_c);
  out += R"(,"F_cut":)";
  append_number(out, cut);
  out.format(R"(,"truncated":{},"thresholds":[)", truncated);
  for (std::size_t t = 0; t < a.thresholds.size(); ++t) {
    const auto& th = a.thresholds[t];
    if (t) out += ',';
    out += R"({"name":)" + json(th.spec.name).dump() + R"(,"F_t":)";
    append_number(out, th.F_t ? *th.F_t : NAN);
    out.format(R"(,"spanning_clusters":{},"spanning_sizes":[)", th.clusters.spanning_clusters);
    for (std::uint32_t l = 0; l < th.clusters.spanning_clusters; ++l)
      out.format("{}{}", l ? "," : "", th.clusters.clusters[l].size);
    out += "]}";
  }
  out += R"(],"particles":{"id":)";
  append_array(out, ids, [](JsonText& o, std::int64_t v) { o.integer(v); });
  out += R"(,"role":)";
  append_array(out, roles, [](JsonText& o, int v) { o.integer(v); });
  out += R"(,"radius":)";
  append_array(out, radii, [](JsonText& o, double v) { append_number(o, v); });
  out += R"(,"position":)";
  // Each particle's position as written ("x,y,z"), which p0 of its contacts repeats.
  std::vector<std::pair<std::size_t, std::size_t>> position_text(positions.size());
  out += '[';
  for (std::size_t k = 0; k < positions.size(); ++k) {
    if (k) out += ',';
    const std::size_t at = out.size();
    append_number(out, positions[k].x);
    out += ',';
    append_number(out, positions[k].y);
    out += ',';
    append_number(out, positions[k].z);
    position_text[k] = {at, out.size() - at};
  }
  out += ']';
  out += R"(},"contacts":{"i":)";
  const auto put_int = [](JsonText& o, std::int32_t v) { o.integer(v); };
  append_array(out, ci, put_int);
  out += R"(,"j":)";
  append_array(out, cj, put_int);
  out += R"(,"F":)";
  append_array(out, cF, [](JsonText& o, double v) { append_number(o, v); });
  out += R"(,"p0":[)";  // the position of particle i
  for (std::size_t q = 0; q < ci.size(); ++q) {
    if (q) out += ',';
    const auto [at, length] = position_text[std::size_t(ci[q])];
    out.repeat(at, length);
  }
  out += ']';
  out += R"(,"p1":)";
  append_vec3s(out, p1);
  out += R"(,"labels":[)";
  for (std::size_t t = 0; t < a.thresholds.size(); ++t) {
    if (t) out += ',';
    const auto& labels = a.thresholds[t].clusters.label_of_contact;
    std::vector<std::int32_t> mine(contact_list.size(), -1);
    if (!labels.empty())
      for (std::size_t q = 0; q < contact_list.size(); ++q) mine[q] = labels[contact_list[q]];
    append_array(out, mine, put_int);
  }
  out += "]}}\n";
  return out.take();
}

}  // namespace gouge::analysis
