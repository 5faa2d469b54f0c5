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

std::vector<ClusterGeometry> spanning_cluster_geometry(const Snapshot& snapshot,
                                                       const ContactGraph& g,
                                                       const ForceAdjacency& adjacency,
                                                       const ClusterSet& set) {
  const std::uint32_t labels = set.spanning_clusters;
  std::vector<ClusterGeometry> out;
  if (labels == 0) return out;
  // Each spanning cluster's nodes in node order: the order of its points.
  std::vector<std::uint32_t> node_start(labels + 1, 0);
  for (std::uint32_t v = 0; v < g.n_nodes; ++v) {
    const std::int32_t l = set.label_of_node[v];
    if (l >= 0 && std::uint32_t(l) < labels) ++node_start[std::uint32_t(l) + 1];
  }
  for (std::uint32_t l = 0; l < labels; ++l) node_start[l + 1] += node_start[l];
  std::vector<std::uint32_t> nodes;
  resize_large(nodes, node_start[labels]);
  {
    std::vector<std::uint32_t> fill(node_start.begin(), node_start.end() - 1);
    for (std::uint32_t v = 0; v < g.n_nodes; ++v) {
      const std::int32_t l = set.label_of_node[v];
      if (l >= 0 && std::uint32_t(l) < labels) nodes[fill[std::uint32_t(l)]++] = v;
    }
  }

  // Breadth first from each cluster's lowest node, which stays where the snapshot has it,
  // through its edges of rank < network_contacts (all in this cluster), each node's in force
  // order.
  const auto& position = snapshot.particles.position_m;
  const auto centre = [&](std::uint32_t node) { return position[g.particle_of_node[node]]; };
  const std::uint32_t m = set.network_contacts;
  const auto& start = adjacency.start;
  const auto& steps = adjacency.steps;
  std::vector<Vec3> unwrapped;  // by node; written before it is read
  std::vector<std::uint8_t> seen;
  std::vector<std::uint32_t> queue;
  resize_large(unwrapped, g.n_nodes);
  assign_large(seen, g.n_nodes, std::uint8_t(0));
  std::vector<Vec3> points;
  out.reserve(labels);
  // A small network's walk stays in cache, where fetching ahead costs more than it saves.
  const bool walk_in_cache = g.n_nodes < (1u << 16);
  for (std::uint32_t l = 0; l < labels; ++l) {
    const std::uint32_t root = nodes[node_start[l]];
    queue.clear();
    reserve_large(queue, node_start[l + 1] - node_start[l]);
    unwrapped[root] = centre(root);
    seen[root] = 1;
    queue.push_back(root);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      // The walk reads memory in random order: fetch where the steps of the node 2 * `ahead`
      // places on in the queue start, the steps of the node `ahead` places on, and the
      // branches and marks those steps will read a few nodes later.
      constexpr std::size_t ahead = 8;
      if (!walk_in_cache && head + 2 * ahead < queue.size())
        __builtin_prefetch(&start[queue[head + 2 * ahead]]);
      if (!walk_in_cache && head + ahead < queue.size()) {
        const std::uint32_t w = queue[head + ahead];
        __builtin_prefetch(&steps[start[w]]);
        __builtin_prefetch(&unwrapped[w]);
      }
      if (!walk_in_cache && head + ahead / 2 < queue.size()) {
        const std::uint32_t w = queue[head + ahead / 2];
        for (std::uint32_t q = start[w]; q < start[w + 1] && steps[q].rank < m; ++q) {
          __builtin_prefetch(&g.branch_m[steps[q].contact]);
          __builtin_prefetch(&seen[steps[q].to]);
        }
      }
      const std::uint32_t u = queue[head];
      for (std::uint32_t q = start[u]; q < start[u + 1]; ++q) {
        const ForceAdjacency::Step step = steps[q];
        if (step.rank >= m) break;  // weaker than the threshold, and so are the rest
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
    points.clear();
    for (std::uint32_t k = node_start[l]; k < node_start[l + 1]; ++k)
      points.push_back(unwrapped[nodes[k]]);
    out.push_back(geometry_of_points(points, snapshot.shear_axis, snapshot.normal_axis));
  }
  return out;
}

}  // namespace gouge::analysis
