#include "analysis/cluster_geometry.h"

#include <algorithm>
#include <cmath>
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

namespace {

// The geometry of the clusters labelled first .. last-1, from one pass over the nodes and one
// over the network contacts (instead of one pass per cluster: a million-grain snapshot has
// hundreds of spanning clusters at the lower thresholds).
std::vector<ClusterGeometry> geometry_of_labels(const Snapshot& snapshot, const ContactGraph& g,
                                                const std::vector<std::uint32_t>& order,
                                                const ClusterSet& set, std::uint32_t first,
                                                std::uint32_t last) {
  const std::uint32_t labels = last - first;
  const auto slot = [&](std::int32_t label) {  // 0 .. labels-1, or labels for any other
    const auto l = std::uint32_t(label) - first;  // -1 wraps to a large number
    return label >= 0 && l < labels ? l : labels;
  };
  // Each cluster's nodes in node order (local node k of a cluster is its k-th lowest node) and
  // its edges in force order: what the walk of one cluster always saw.
  std::vector<std::uint32_t> node_start(labels + 2, 0), edge_start(labels + 2, 0);
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) ++node_start[slot(set.label_of_node[v]) + 1];
  const auto is_edge = [&](std::uint32_t c) { return !is_boundary_end(g.node_b[c]); };
  for (std::uint32_t k = 0; k < set.network_contacts; ++k)
    if (is_edge(order[k])) ++edge_start[slot(set.label_of_contact[order[k]]) + 1];
  for (std::uint32_t l = 0; l <= labels; ++l) {
    node_start[l + 1] += node_start[l];
    edge_start[l + 1] += edge_start[l];
  }
  std::vector<std::uint32_t> nodes(node_start[labels]), edges(edge_start[labels]);
  std::vector<std::uint32_t> local_of_node(g.n_nodes, 0);
  {
    std::vector<std::uint32_t> fill(node_start.begin(), node_start.begin() + labels);
    for (std::uint32_t v = 0; v < g.n_nodes; ++v) {
      const std::uint32_t l = slot(set.label_of_node[v]);
      if (l == labels) continue;
      local_of_node[v] = fill[l] - node_start[l];
      nodes[fill[l]++] = v;
    }
    fill.assign(edge_start.begin(), edge_start.begin() + labels);
    for (std::uint32_t k = 0; k < set.network_contacts; ++k) {
      const std::uint32_t c = order[k];
      const std::uint32_t l = slot(set.label_of_contact[c]);
      if (l < labels && is_edge(c)) edges[fill[l]++] = c;
    }
  }

  const auto& position = snapshot.particles.position_m;
  std::vector<ClusterGeometry> out;
  out.reserve(labels);
  std::vector<std::uint32_t> start, adjacent, ea, eb, queue;
  std::vector<Vec3> unwrapped;
  std::vector<std::uint8_t> seen;
  for (std::uint32_t l = 0; l < labels; ++l) {
    const std::uint32_t* my_nodes = nodes.data() + node_start[l];
    const std::uint32_t* my_edges = edges.data() + edge_start[l];
    const std::size_t n = node_start[l + 1] - node_start[l];
    const std::size_t n_edges = edge_start[l + 1] - edge_start[l];
    // Adjacency (CSR) of this cluster's edges.
    start.assign(n + 1, 0);
    adjacent.resize(2 * n_edges);
    ea.resize(n_edges);
    eb.resize(n_edges);
    for (std::size_t e = 0; e < n_edges; ++e) {
      ea[e] = local_of_node[g.node_a[my_edges[e]]];
      eb[e] = local_of_node[g.node_b[my_edges[e]]];
      ++start[ea[e] + 1];
      ++start[eb[e] + 1];
    }
    for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
    {
      std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
      for (std::size_t e = 0; e < n_edges; ++e) {
        adjacent[fill[ea[e]]++] = std::uint32_t(e);
        adjacent[fill[eb[e]]++] = std::uint32_t(e);
      }
    }
    auto centre = [&](std::uint32_t local_node) {
      return position[g.particle_of_node[my_nodes[local_node]]];
    };
    // Breadth first from the cluster's lowest node (local 0), which stays where the snapshot
    // has it.
    unwrapped.assign(n, Vec3{});
    seen.assign(n, 0);
    queue.clear();
    if (n > 0) {
      unwrapped[0] = centre(0);
      seen[0] = 1;
      queue.push_back(0);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::uint32_t u = queue[head];
      for (std::uint32_t q = start[u]; q < start[u + 1]; ++q) {
        const std::uint32_t e = adjacent[q];
        const bool forward = ea[e] == u;  // branch runs from a to b
        const std::uint32_t v = forward ? eb[e] : ea[e];
        if (seen[v]) continue;
        Vec3 branch = g.branch_m[my_edges[e]];
        if (branch == Vec3{}) branch = minimum_image(snapshot.box, centre(ea[e]), centre(eb[e]));
        unwrapped[v] = forward ? unwrapped[u] + branch : unwrapped[u] - branch;
        seen[v] = 1;
        queue.push_back(v);
      }
    }
    out.push_back(geometry_of_points(unwrapped, snapshot.shear_axis, snapshot.normal_axis));
  }
  return out;
}

}  // namespace

ClusterGeometry cluster_geometry(const Snapshot& snapshot, const ContactGraph& g,
                                 const std::vector<std::uint32_t>& order, const ClusterSet& set,
                                 std::int32_t label) {
  set.clusters.at(std::size_t(label));  // throws for a label the set does not have
  return geometry_of_labels(snapshot, g, order, set, std::uint32_t(label),
                            std::uint32_t(label) + 1).front();
}

std::vector<ClusterGeometry> spanning_cluster_geometry(const Snapshot& snapshot,
                                                       const ContactGraph& g,
                                                       const std::vector<std::uint32_t>& order,
                                                       const ClusterSet& set) {
  return geometry_of_labels(snapshot, g, order, set, 0, set.spanning_clusters);
}

}  // namespace gouge::analysis
