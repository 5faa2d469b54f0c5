#pragma once
// The shape of a cluster: its particles unwrapped across periodic boundaries by walking its
// contacts (breadth first, along the branch vectors), then the gyration tensor.
#include <cmath>
#include <array>
#include <vector>

#include "analysis/cluster_set.h"
#include "analysis/contact_graph.h"
#include "analysis/force_adjacency.h"
#include "core/snapshot.h"

namespace gouge::analysis {

struct ClusterGeometry {
  std::uint32_t size = 0;
  Vec3 centroid_m;                          // of the unwrapped positions (may lie outside the box)
  std::array<double, 3> gyration_m2{};      // eigenvalues l1 >= l2 >= l3 of S = <(r-c)(r-c)^T>
  Vec3 long_axis;                           // unit eigenvector of l1
  double radius_of_gyration_m = 0.0;        // sqrt(l1 + l2 + l3)
  // Westin-style shape fractions, summing to 1: a straight chain is linearity 1, a flat sheet
  // planarity 1, a ball isotropy 1. NaN for a single particle.
  double linearity = NAN, planarity = NAN, isotropy = NAN;
  double asphericity_m2 = 0.0;              // l1 - (l2 + l3) / 2
  double acylindricity_m2 = 0.0;            // l2 - l3
  double relative_shape_anisotropy = NAN;   // 1 - 3 (l1 l2 + l2 l3 + l3 l1) / (l1 + l2 + l3)^2
  double long_axis_angle_deg = NAN;         // in the shear-normal plane, 0..180 from +shear to +normal
  double long_axis_out_of_plane_deg = NAN;  // between the long axis and the shear-normal plane
  Vec3 extent_m;                            // bounding box of the unwrapped particle centres
};

// The shape of every spanning cluster of set (labels 0 .. spanning_clusters-1), in label order.
// A cluster's particles are unwrapped by a breadth-first walk from its lowest node, which stays
// where the snapshot has it, through its network contacts, each particle's strongest first
// (adjacency: force_adjacency of at least set.network_contacts contacts). A contact's branch
// vector is used when it is set, the minimum image of the two centres when it is zero (a
// foreign dump without branch vectors).
std::vector<ClusterGeometry> spanning_cluster_geometry(const Snapshot& snapshot,
                                                       const ContactGraph& graph,
                                                       const ForceAdjacency& adjacency,
                                                       const ClusterSet& set);

// From already unwrapped positions (used by the above; public for tests).
ClusterGeometry geometry_of_points(const std::vector<Vec3>& points, int shear_axis,
                                   int normal_axis);

}  // namespace gouge::analysis
