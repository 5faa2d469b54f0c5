#pragma once
// A synthetic force network (bench/bench_percolation and the sweep agreement test): a cubic
// lattice of gouge particles with bonds to the +x, +y, +z neighbours (periodic in x and y), the
// bottom layer touching the bottom wall and the top layer the top wall, forces drawn from an
// exponential distribution (the classic q-model tail).
#include <cmath>
#include <random>

#include "analysis/contact_graph.h"

namespace gouge::testing {

// quantum > 0 rounds every force down to a multiple of it (ties, and zeros as +0.0 and -0.0).
inline analysis::ContactGraph lattice_network(std::size_t target_contacts, double quantum = 0.0) {
  using analysis::bottom_boundary, analysis::top_boundary;
  const auto L = std::uint32_t(std::cbrt(double(target_contacts) / 3.0));
  analysis::ContactGraph g;
  g.n_nodes = L * L * L;
  std::mt19937_64 rng(42);
  std::exponential_distribution<double> force(1.0);
  auto node = [L](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return (z * L + y) * L + x; };
  auto add = [&](std::uint32_t a, std::uint32_t b) {
    double F = force(rng);
    if (quantum > 0) {
      F = std::floor(F / quantum) * quantum;
      if (F == 0.0 && g.size() % 2 == 1) F = -0.0;
    }
    g.node_a.push_back(a);
    g.node_b.push_back(b);
    g.force_n.push_back(F);
  };
  for (std::uint32_t z = 0; z < L; ++z)
    for (std::uint32_t y = 0; y < L; ++y)
      for (std::uint32_t x = 0; x < L; ++x) {
        const std::uint32_t v = node(x, y, z);
        add(v, node((x + 1) % L, y, z));
        add(v, node(x, (y + 1) % L, z));
        if (z + 1 < L) add(v, node(x, y, z + 1));
        if (z == 0) add(v, bottom_boundary);
        if (z + 1 == L) add(v, top_boundary);
      }
  return g;
}

}  // namespace gouge::testing
