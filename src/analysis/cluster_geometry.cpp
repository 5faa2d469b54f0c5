#include "analysis/cluster_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "analysis/axis_angle.h"
#include "analysis/symmetric_eigen.h"

namespace gouge::analysis {

ClusterGeometry geometry_of_points(const std::vector<Vec3>& points, int shear_axis,
                                   int normal_axis) {
  ClusterGeometry out;
  out.size = std::uint32_t(points.size());
  if (points.empty()) return out;
  Vec3 lo = points[0], hi = points[0], sum;
  for (const Vec3& p : points) {
    sum += p;
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  out.extent_m = hi - lo;
  const double n = double(points.size());
  out.centroid_m = sum / n;
  Matrix3 s{};
  for (const Vec3& p : points) {
    const Vec3 r = p - out.centroid_m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) s[i][j] += r[i] * r[j] / n;
  }
  const SymmetricEigen e = symmetric_eigen(s);
  const double l1 = std::max(e.values[0], 0.0), l2 = std::max(e.values[1], 0.0),
               l3 = std::max(e.values[2], 0.0);
  out.gyration_m2 = {l1, l2, l3};
  out.long_axis = e.vectors[0];
  out.radius_of_gyration_m = std::sqrt(l1 + l2 + l3);
  out.asphericity_m2 = l1 - 0.5 * (l2 + l3);
  out.acylindricity_m2 = l2 - l3;
  if (l1 > 0.0) {
    out.linearity = (l1 - l2) / l1;
    out.planarity = (l2 - l3) / l1;
    out.isotropy = l3 / l1;
    const double trace = l1 + l2 + l3;
    out.relative_shape_anisotropy = 1.0 - 3.0 * (l1 * l2 + l2 * l3 + l3 * l1) / (trace * trace);
    out.long_axis_angle_deg = axis_angle_deg(out.long_axis, shear_axis, normal_axis);
    const int transverse = third_axis(shear_axis, normal_axis);
    out.long_axis_out_of_plane_deg =
        std::asin(std::min(1.0, std::fabs(out.long_axis[transverse]))) * 180.0 / std::numbers::pi;
  }
  return out;
}

ClusterGeometry cluster_geometry(const Snapshot& snapshot, const ContactGraph& g,
                                 const std::vector<std::uint32_t>& order, const ClusterSet& set,
                                 std::int32_t label) {
  const ClusterInfo& info = set.clusters.at(std::size_t(label));
  // Adjacency (CSR) of this cluster's edges.
  std::vector<std::uint32_t> edges;
  for (std::uint32_t k = 0; k < set.network_contacts; ++k) {
    const std::uint32_t c = order[k];
    if (set.label_of_contact[c] == label && !is_boundary_end(g.node_b[c])) edges.push_back(c);
  }
  // Local numbering of the cluster's nodes in node order: a table marks them (no sort, no
  // binary search per edge end: on a million-grain snapshot those were most of the analysis).
  constexpr std::uint32_t unmarked = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> local_of_node(g.n_nodes, unmarked);
  local_of_node[info.first_node] = 0;
  for (std::uint32_t c : edges) local_of_node[g.node_a[c]] = local_of_node[g.node_b[c]] = 0;
  std::vector<std::uint32_t> nodes;
  nodes.reserve(info.size);
  for (std::uint32_t v = 0; v < g.n_nodes; ++v)
    if (local_of_node[v] != unmarked) {
      local_of_node[v] = std::uint32_t(nodes.size());
      nodes.push_back(v);
    }
  auto local = [&](std::uint32_t v) { return local_of_node[v]; };
  const std::size_t n = nodes.size();
  std::vector<std::uint32_t> start(n + 1, 0), adjacent(2 * edges.size());
  std::vector<std::uint32_t> ea(edges.size()), eb(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    ea[e] = local(g.node_a[edges[e]]);
    eb[e] = local(g.node_b[edges[e]]);
    ++start[ea[e] + 1];
    ++start[eb[e] + 1];
  }
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    adjacent[fill[ea[e]]++] = std::uint32_t(e);
    adjacent[fill[eb[e]]++] = std::uint32_t(e);
  }

  const auto& position = snapshot.particles.position_m;
  auto centre = [&](std::uint32_t local_node) {
    return position[g.particle_of_node[nodes[local_node]]];
  };
  std::vector<Vec3> unwrapped(n);
  std::vector<std::uint8_t> seen(n, 0);
  std::vector<std::uint32_t> queue;
  queue.reserve(n);
  const std::uint32_t root = local(info.first_node);
  unwrapped[root] = centre(root);
  seen[root] = 1;
  queue.push_back(root);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t u = queue[head];
    for (std::uint32_t q = start[u]; q < start[u + 1]; ++q) {
      const std::uint32_t e = adjacent[q];
      const bool forward = ea[e] == u;  // branch runs from a to b
      const std::uint32_t v = forward ? eb[e] : ea[e];
      if (seen[v]) continue;
      Vec3 branch = g.branch_m[edges[e]];
      if (branch == Vec3{}) branch = minimum_image(snapshot.box, centre(ea[e]), centre(eb[e]));
      unwrapped[v] = forward ? unwrapped[u] + branch : unwrapped[u] - branch;
      seen[v] = 1;
      queue.push_back(v);
    }
  }
  return geometry_of_points(unwrapped, snapshot.shear_axis, snapshot.normal_axis);
}

}  // namespace gouge::analysis
