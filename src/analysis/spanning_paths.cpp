#include "analysis/spanning_paths.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace gouge::analysis {

namespace {

// Undirected edges as a compressed adjacency: vertex v's half-edges are [start[v], start[v+1]),
// each naming its far end and its edge, in the order the edges were given.
struct Adjacency {
  std::vector<std::uint32_t> start, to, edge;
};

Adjacency adjacency_of(std::uint32_t vertices,
                       const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  Adjacency a;
  a.start.assign(std::size_t(vertices) + 1, 0);
  for (const auto& [u, v] : edges) {
    ++a.start[u + 1];
    ++a.start[v + 1];
  }
  for (std::uint32_t v = 0; v < vertices; ++v) a.start[v + 1] += a.start[v];
  a.to.resize(2 * edges.size());
  a.edge.resize(2 * edges.size());
  std::vector<std::uint32_t> fill(a.start.begin(), a.start.end() - 1);
  for (std::uint32_t e = 0; e < edges.size(); ++e) {
    const auto [u, v] = edges[e];
    a.to[fill[u]] = v;
    a.edge[fill[u]++] = e;
    a.to[fill[v]] = u;
    a.edge[fill[v]++] = e;
  }
  return a;
}

void check_network(const ClusterNetwork& g) {
  if (g.touches_bottom.size() != g.n || g.touches_top.size() != g.n)
    throw Error("spanning paths: touches_bottom / touches_top have " +
                std::to_string(g.touches_bottom.size()) + " / " + std::to_string(g.touches_top.size()) +
                " entries for " + std::to_string(g.n) + " vertices");
  for (const auto& [u, v] : g.edges) {
    if (u >= g.n || v >= g.n)
      throw Error("spanning paths: edge " + std::to_string(u) + "-" + std::to_string(v) +
                  " names a vertex beyond " + std::to_string(g.n) + " vertices");
    if (u == v) throw Error("spanning paths: edge from vertex " + std::to_string(u) + " to itself");
  }
}

// Fewest vertices on a path from a bottom-touching vertex to a top-touching one (0: none).
std::uint32_t shortest_chain(const ClusterNetwork& g, const Adjacency& a) {
  std::vector<std::uint32_t> length(g.n, 0);  // vertices on the path to here; 0: not reached
  std::vector<std::uint32_t> queue;
  queue.reserve(g.n);
  for (std::uint32_t v = 0; v < g.n; ++v)
    if (g.touches_bottom[v]) {
      length[v] = 1;
      queue.push_back(v);
    }
  // Breadth first: vertices leave the queue in non-decreasing length, so the first
  // top-touching one is the nearest.
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t v = queue[head];
    if (g.touches_top[v]) return length[v];
    for (std::uint32_t h = a.start[v]; h < a.start[v + 1]; ++h) {
      const std::uint32_t w = a.to[h];
      if (w < g.n && length[w] == 0) {
        length[w] = length[v] + 1;
        queue.push_back(w);
      }
    }
  }
  return 0;
}

}  // namespace

SpanningPaths spanning_paths(const ClusterNetwork& g) {
  check_network(g);
  SpanningPaths out;
  out.size = g.n;
  // The augmented graph: source S = n, sink T = n + 1, the edge S-T first (so that the search
  // from S takes it first and T is S's first child), then S to every bottom-touching vertex,
  // T to every top-touching one, then the cluster's own edges.
  const std::uint32_t S = g.n, T = g.n + 1, vertices = g.n + 2;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(g.edges.size() + 1 + g.n);
  edges.push_back({S, T});
  for (std::uint32_t v = 0; v < g.n; ++v) {
    if (g.touches_bottom[v]) edges.push_back({S, v});
    if (g.touches_top[v]) edges.push_back({v, T});
  }
  edges.insert(edges.end(), g.edges.begin(), g.edges.end());
  const Adjacency a = adjacency_of(vertices, edges);
  out.chain_length = shortest_chain(g, a);

  // Depth first from S with an explicit stack (clusters reach 10^5 particles): discovery
  // times, low points (the earliest discovery reachable from a vertex's subtree by one edge
  // other than the tree edge into it), parents.
  constexpr std::uint32_t none = ~std::uint32_t(0);
  std::vector<std::uint32_t> discovery(vertices, 0), low(vertices, 0), parent(vertices, none),
      parent_edge(vertices, none), next(a.start.begin(), a.start.end() - 1), preorder, stack;
  preorder.reserve(vertices);
  std::uint32_t time = 0;
  discovery[S] = low[S] = ++time;
  preorder.push_back(S);
  stack.push_back(S);
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    if (next[v] < a.start[v + 1]) {
      const std::uint32_t h = next[v]++;
      const std::uint32_t w = a.to[h];
      if (a.edge[h] == parent_edge[v]) continue;  // the tree edge back up (not a repeat of it)
      if (discovery[w] == 0) {
        discovery[w] = low[w] = ++time;
        parent[w] = v;
        parent_edge[w] = a.edge[h];
        preorder.push_back(w);
        stack.push_back(w);
      } else {
        low[v] = std::min(low[v], discovery[w]);
      }
    } else {
      stack.pop_back();
      if (parent[v] != none) low[parent[v]] = std::min(low[parent[v]], low[v]);
    }
  }
  // A tree edge p-w opens a new block when nothing below w reaches above p (low[w] >=
  // discovery[p]; always so at the root S); otherwise w is in the block of the tree edge into
  // p. So, in discovery order: T is in the block of S-T (S's first child), S's other children
  // are not, and any other vertex is when its parent is and it does not open a new block.
  std::vector<std::uint8_t> in_block(vertices, 0);
  for (const std::uint32_t w : preorder) {
    if (w == S) continue;
    const std::uint32_t p = parent[w];
    in_block[w] = p == S ? w == T : in_block[p] && low[w] < discovery[p];
  }
  for (std::uint32_t v = 0; v < g.n; ++v) out.backbone += in_block[v];
  return out;
}

std::vector<ClusterNetwork> spanning_cluster_networks(const ContactGraph& graph,
                                                      const ForceSortedContacts& sorted,
                                                      const ClusterSet& set) {
  const std::uint32_t labels = set.spanning_clusters;
  std::vector<ClusterNetwork> out(labels);
  if (labels == 0) return out;
  // Each node's place in its cluster, in node order.
  std::vector<std::uint32_t> local(graph.n_nodes, 0);
  for (std::uint32_t v = 0; v < graph.n_nodes; ++v) {
    const std::int32_t l = set.label_of_node[v];
    if (l >= 0 && std::uint32_t(l) < labels) local[v] = out[std::size_t(l)].n++;
  }
  for (ClusterNetwork& c : out) {
    c.touches_bottom.assign(c.n, 0);
    c.touches_top.assign(c.n, 0);
  }
  // The network at F_t: the first network_contacts contacts in force order, both ends of an
  // edge in the same cluster.
  for (std::uint32_t k = 0; k < set.network_contacts; ++k) {
    const std::uint32_t a = sorted.node_a[k], b = sorted.node_b[k];
    const std::int32_t l = set.label_of_node[a];
    if (l < 0 || std::uint32_t(l) >= labels) continue;
    ClusterNetwork& c = out[std::size_t(l)];
    if (b == top_boundary) c.touches_top[local[a]] = 1;
    else if (b == bottom_boundary) c.touches_bottom[local[a]] = 1;
    else c.edges.push_back({local[a], local[b]});
  }
  return out;
}

std::vector<SpanningPaths> spanning_cluster_paths(const ContactGraph& graph,
                                                  const ForceSortedContacts& sorted,
                                                  const ClusterSet& set) {
  std::vector<SpanningPaths> out;
  for (const ClusterNetwork& c : spanning_cluster_networks(graph, sorted, set))
    out.push_back(spanning_paths(c));
  return out;
}

}  // namespace gouge::analysis
