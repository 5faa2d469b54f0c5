#include "report/force_network_view.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <unordered_map>

#include "analysis/contact_graph.h"
#include "core/error.h"
#include "io/vtk/base64.h"

namespace gouge {

namespace {

using nlohmann::json;

const json& key(const json& object, const char* name, const std::string& where) {
  if (!object.is_object() || !object.contains(name))
    throw Error(where + ": missing key '" + name + "'");
  return object.at(name);
}

template <typename T>
std::vector<T> array_of(const json& object, const char* name, const std::string& where) {
  const json& a = key(object, name, where);
  if (!a.is_array()) throw Error(where + ": key '" + name + "' is not an array");
  try {
    return a.get<std::vector<T>>();
  } catch (const json::exception&) {
    throw Error(where + ": key '" + name + "' holds a value that is not a number");
  }
}

Vec3 vec3_of(const json& object, const char* name, const std::string& where) {
  const auto v = array_of<double>(object, name, where);
  if (v.size() != 3) throw Error(where + ": key '" + name + "' must hold 3 numbers");
  return {v[0], v[1], v[2]};
}

std::vector<Vec3> vec3s_of(const json& object, const char* name, const std::string& where,
                           std::size_t count) {
  const auto flat = array_of<double>(object, name, where);
  if (flat.size() != 3 * count)
    throw Error(where + ": key '" + name + "' has " + std::to_string(flat.size()) +
                " numbers, expected 3 x " + std::to_string(count));
  std::vector<Vec3> out(count);
  for (std::size_t k = 0; k < count; ++k) out[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
  return out;
}

}  // namespace

ForceNetworkView read_network_file(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::ifstream in(path);
  if (!in) throw Error(where + ": cannot open");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw Error(where + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object() || doc.value("format", "") != "gouge-network")
    throw Error(where + ": expected \"format\": \"gouge-network\"");
  ForceNetworkView net;
  net.source = "analysis";
  net.step = key(doc, "step", where).get<std::int64_t>();
  net.shear_strain = key(doc, "shear_strain", where).get<double>();
  const json& box = key(doc, "box", where);
  net.box.lo = vec3_of(box, "lo", where + " box");
  net.box.hi = vec3_of(box, "hi", where + " box");
  const auto periodic = key(box, "periodic", where + " box").get<std::vector<bool>>();
  for (int d = 0; d < 3 && d < int(periodic.size()); ++d) net.box.periodic[d] = periodic[d];
  net.f_mean_n = key(doc, "F_mean", where).get<double>();
  net.f_max_n = key(doc, "F_max", where).get<double>();
  if (doc.contains("F_c") && doc["F_c"].is_number()) net.f_c_n = doc["F_c"].get<double>();
  net.f_cut_n = doc.value("F_cut", 0.0);
  if (doc.contains("thresholds")) net.thresholds = doc["thresholds"];

  const json& p = key(doc, "particles", where);
  net.radius_m = array_of<double>(p, "radius", where + " particles");
  const std::size_t n = net.radius_m.size();
  net.role = array_of<std::uint8_t>(p, "role", where + " particles");
  net.position_m = vec3s_of(p, "position", where + " particles", n);
  if (net.role.size() != n)
    throw Error(where + ": particles 'role' and 'radius' differ in length");

  const json& c = key(doc, "contacts", where);
  net.i = array_of<std::int32_t>(c, "i", where + " contacts");
  const std::size_t m = net.i.size();
  net.j = array_of<std::int32_t>(c, "j", where + " contacts");
  net.force_n = array_of<double>(c, "F", where + " contacts");
  net.end_m = vec3s_of(c, "p1", where + " contacts", m);
  if (net.j.size() != m || net.force_n.size() != m)
    throw Error(where + ": contacts 'i', 'j' and 'F' differ in length");
  for (std::size_t k = 0; k < m; ++k) {
    if (net.i[k] < 0 || std::size_t(net.i[k]) >= n || net.j[k] >= std::int32_t(n) || net.j[k] < -2)
      throw Error(where + ": contact " + std::to_string(k) + " names particle index " +
                  std::to_string(net.i[k]) + " / " + std::to_string(net.j[k]) +
                  ", expected 0.." + std::to_string(n - 1) + " (j: or -1, -2 for walls)");
  }
  net.contacts_total = m;  // the caller knows the snapshot's total from snapshots.jsonl
  return net;
}

ForceNetworkView network_from_snapshot(const Snapshot& s, double min_force_over_mean) {
  const auto& parts = s.particles;
  const auto& c = s.contacts;
  // The force contacts exactly as the analysis counts them: gouge-gouge and gouge-boundary,
  // each from its gouge particle (branch turned to point away from it).
  const analysis::ContactGraph graph = analysis::build_contact_graph(s);
  double sum = 0.0, f_max = 0.0;
  for (const double f : graph.force_n) {
    sum += f;
    f_max = std::max(f_max, f);
  }
  ForceNetworkView net;
  net.source = "snapshot";
  net.step = s.step;
  net.shear_strain = s.shear_strain;
  net.box = s.box;
  net.contacts_total = graph.size();
  net.f_mean_n = graph.size() == 0 ? 0.0 : sum / double(graph.size());
  net.f_max_n = f_max;
  net.f_cut_n = min_force_over_mean * net.f_mean_n;

  // The graph keeps a boundary contact's side only as a flag: its plate particle is found here.
  std::unordered_map<std::int64_t, std::size_t> plate_particle;
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (parts.role[k] != Role::gouge) plate_particle.emplace(parts.id[k], k);
  std::unordered_map<std::size_t, std::int32_t> local;  // snapshot index -> view index
  auto view_index = [&](std::size_t p) {
    auto [it, fresh] = local.emplace(p, std::int32_t(net.radius_m.size()));
    if (fresh) {
      net.position_m.push_back(parts.position_m[p]);
      net.radius_m.push_back(parts.radius_m[p]);
      net.role.push_back(std::uint8_t(parts.role[p]));
    }
    return it->second;
  };
  for (std::size_t e = 0; e < graph.size(); ++e) {
    const double f = graph.force_n[e];
    if (f < net.f_cut_n) continue;
    const std::size_t gouge = graph.particle_of_node[graph.node_a[e]];
    const Vec3 xi = parts.position_m[gouge];
    const Vec3 branch = graph.branch_m[e];
    net.i.push_back(view_index(gouge));
    if (!analysis::is_boundary_end(graph.node_b[e])) {
      net.j.push_back(view_index(graph.particle_of_node[graph.node_b[e]]));
      net.end_m.push_back(xi + branch);
      net.force_n.push_back(f);
      continue;
    }
    const std::size_t k = graph.contact_index[e];
    const std::int64_t other = c.id_i[k] == parts.id[gouge] ? c.id_j[k] : c.id_i[k];
    if (is_wall(other)) {
      net.j.push_back(other == wall_id::top ? -2 : -1);
      net.end_m.push_back(xi + 0.5 * branch);  // the branch reaches the mirror image
    } else {
      net.j.push_back(view_index(plate_particle.at(other)));
      net.end_m.push_back(xi + branch);
    }
    net.force_n.push_back(f);
  }
  return net;
}

nlohmann::json embed_network(const ForceNetworkView& net) {
  std::vector<std::size_t> order(net.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return net.force_n[a] > net.force_n[b]; });
  const Vec3 lo = net.box.lo;
  std::vector<float> position, radius(net.radius_m.begin(), net.radius_m.end()), end;
  position.reserve(3 * net.position_m.size());
  for (const Vec3& p : net.position_m)
    for (int d = 0; d < 3; ++d) position.push_back(float(p[d] - lo[d]));
  std::vector<std::int32_t> ci, cj;
  std::vector<double> force;
  for (std::size_t k : order) {
    ci.push_back(net.i[k]);
    cj.push_back(net.j[k]);
    force.push_back(net.force_n[k]);
    for (int d = 0; d < 3; ++d) end.push_back(float(net.end_m[k][d] - lo[d]));
  }
  json out;
  out["step"] = net.step;
  out["shear_strain"] = net.shear_strain;
  out["source"] = net.source;
  out["box"] = {{"lo", {lo.x, lo.y, lo.z}},
                {"hi", {net.box.hi.x, net.box.hi.y, net.box.hi.z}},
                {"periodic", {net.box.periodic[0], net.box.periodic[1], net.box.periodic[2]}}};
  out["f_mean_n"] = net.f_mean_n;
  out["f_max_n"] = net.f_max_n;
  out["f_c_n"] = net.f_c_n ? json(*net.f_c_n) : json(nullptr);
  out["embedded_min_force_n"] = net.f_cut_n;
  out["contacts_total"] = net.contacts_total;
  out["thresholds"] = net.thresholds;
  out["particles"] = {{"count", net.radius_m.size()},
                      {"position", base64_of(position)},
                      {"radius", base64_of(radius)},
                      {"role", base64_of(net.role)}};
  out["contacts"] = {{"count", net.size()},
                     {"i", base64_of(ci)},
                     {"j", base64_of(cj)},
                     {"force", base64_of(force)},
                     {"end", base64_of(end)}};
  return out;
}

}  // namespace gouge
