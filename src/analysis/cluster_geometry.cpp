#include "analysis/cluster_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analysis/axis_angle.h"
#include "analysis/symmetric_eigen.h"
#include "core/large_buffer.h"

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
  for (std::uint32_t k = 0; k < set.network_contacts; ++k) {
    const std::uint32_t c = order[k];
    if (!is_boundary_end(g.node_b[c])) ++edge_start[slot(set.label_of_node[g.node_a[c]]) + 1];
  }
  for (std::uint32_t l = 0; l <= labels; ++l) {
    node_start[l + 1] += node_start[l];
    edge_start[l + 1] += edge_start[l];
  }
  struct Edge {
    std::uint32_t a, b;  // local node numbers in the cluster
    std::uint32_t contact;
  };
  std::vector<std::uint32_t> nodes;
  std::vector<Edge> edges;
  resize_large(nodes, node_start[labels]);
  resize_large(edges, edge_start[labels]);
  {
    std::vector<std::uint32_t> local_of_node;
    resize_large(local_of_node, g.n_nodes);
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
      const std::uint32_t a = g.node_a[c], b = g.node_b[c];
      if (is_boundary_end(b)) continue;
      const std::uint32_t l = slot(set.label_of_node[a]);
      if (l < labels) edges[fill[l]++] = {local_of_node[a], local_of_node[b], c};
    }
  }

  // One step of the walk: to a neighbour through a contact whose branch runs from this node
  // (forward) or towards it. Each node's steps are in the order of its edges.
  struct Step {
    std::uint32_t to;
    std::uint32_t contact;
    bool forward;
  };
  const auto& position = snapshot.particles.position_m;
  std::vector<ClusterGeometry> out;
  out.reserve(labels);
  std::vector<std::uint32_t> start, fill, queue;
  std::vector<Step> steps;
  std::vector<Vec3> unwrapped;
  std::vector<std::uint8_t> seen;
  for (std::uint32_t l = 0; l < labels; ++l) {
    const std::uint32_t* my_nodes = nodes.data() + node_start[l];
    const Edge* my_edges = edges.data() + edge_start[l];
    const std::size_t n = node_start[l + 1] - node_start[l];
    const std::size_t n_edges = edge_start[l + 1] - edge_start[l];
    // Adjacency (CSR) of this cluster's edges.
    assign_large(start, n + 1, 0u);
    for (std::size_t e = 0; e < n_edges; ++e) {
      ++start[my_edges[e].a + 1];
      ++start[my_edges[e].b + 1];
    }
    for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
    resize_large(fill, n);
    std::copy(start.begin(), start.end() - 1, fill.begin());
    resize_large(steps, 2 * n_edges);
    for (std::size_t e = 0; e < n_edges; ++e) {
      const Edge& edge = my_edges[e];
      steps[fill[edge.a]++] = {edge.b, edge.contact, true};
      steps[fill[edge.b]++] = {edge.a, edge.contact, false};
    }
    auto centre = [&](std::uint32_t local_node) {
      return position[g.particle_of_node[my_nodes[local_node]]];
    };
    // Breadth first from the cluster's lowest node (local 0), which stays where the snapshot
    // has it.
    assign_large(unwrapped, n, Vec3{});
    assign_large(seen, n, std::uint8_t(0));
    queue.clear();
    reserve_large(queue, n);
    if (n > 0) {
      unwrapped[0] = centre(0);
      seen[0] = 1;
      queue.push_back(0);
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
      // The walk reads memory in random order: fetch the steps of the node `ahead` places on
      // in the queue, and the branches and positions those steps will read a few nodes later.
      constexpr std::size_t ahead = 8;
      if (head + ahead < queue.size()) {
        const std::uint32_t w = queue[head + ahead];
        __builtin_prefetch(&steps[start[w]]);
        __builtin_prefetch(&unwrapped[w]);
      }
      if (head + ahead / 2 < queue.size()) {
        const std::uint32_t w = queue[head + ahead / 2];
        for (std::uint32_t q = start[w]; q < start[w + 1]; ++q) {
          __builtin_prefetch(&g.branch_m[steps[q].contact]);
          __builtin_prefetch(&seen[steps[q].to]);
        }
      }
      const std::uint32_t u = queue[head];
      for (std::uint32_t q = start[u]; q < start[u + 1]; ++q) {
        const Step step = steps[q];
        const std::uint32_t v = step.to;
        if (seen[v]) continue;
        Vec3 branch = g.branch_m[step.contact];  // from a to b
        if (branch == Vec3{})
          branch = step.forward ? minimum_image(snapshot.box, centre(u), centre(v))
                                : minimum_image(snapshot.box, centre(v), centre(u));
        unwrapped[v] = step.forward ? unwrapped[u] + branch : unwrapped[u] - branch;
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
