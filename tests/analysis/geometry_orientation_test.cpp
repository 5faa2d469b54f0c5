#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analysis/contact_orientation.h"
#include "analysis/snapshot_analysis.h"
#include "analysis/symmetric_eigen.h"
#include "analysis/threshold_spec.h"
#include "core/error.h"
#include "network_builder.h"

namespace gouge::analysis {
namespace {

using testing::NetworkBuilder;
constexpr double deg = std::numbers::pi / 180.0;

// A straight chain at 45 degrees in x-z that leaves the box through x = 10 and comes back at
// x = 0: unwrapped, it is one straight line.
TEST(ClusterGeometry, ChainAcrossThePeriodicBoundaryUnwrapsToAStraightLine) {
  NetworkBuilder b({10, 4, 10});
  std::vector<std::int64_t> ids;
  for (int k = 0; k < 6; ++k) ids.push_back(b.particle({std::fmod(7.0 + 1.5 * k, 10.0), 2, 1.0 + 1.5 * k}));
  b.contact(ids[0], wall_id::bottom, 5.0);
  for (int k = 0; k + 1 < 6; ++k) b.contact(ids[k], ids[k + 1], 4.0 + 0.1 * k);
  b.contact(ids[5], wall_id::top, 5.0);
  const auto a = analyze_snapshot(b.snapshot);
  ASSERT_TRUE(a.sweep.percolates());
  EXPECT_EQ(a.sweep.K_plus_1(), 6u);
  ASSERT_EQ(a.thresholds[0].spanning_geometry.size(), 1u);
  const ClusterGeometry& geo = a.thresholds[0].spanning_geometry[0];
  EXPECT_NEAR(geo.linearity, 1.0, 1e-12);
  EXPECT_NEAR(geo.planarity, 0.0, 1e-12);
  EXPECT_NEAR(geo.isotropy, 0.0, 1e-12);
  EXPECT_NEAR(geo.long_axis_angle_deg, 45.0, 1e-9);
  EXPECT_NEAR(geo.long_axis_out_of_plane_deg, 0.0, 1e-9);
  EXPECT_NEAR(geo.extent_m.x, 7.5, 1e-12);  // the wrapped positions would span almost 10
  EXPECT_NEAR(geo.extent_m.z, 7.5, 1e-12);
  // Six equally spaced points on a line of length L: l1 = L^2 (n+1) / (12 (n-1)).
  const double L = 7.5 * std::sqrt(2.0);
  EXPECT_NEAR(geo.gyration_m2[0], L * L * 7.0 / 60.0, 1e-9);
  EXPECT_NEAR(geo.relative_shape_anisotropy, 1.0, 1e-12);
}

// Two spanning clusters: A-B-C (x = 1, 4, 7 in a periodic box of 10, straight up in z) and a
// vertical pair D-E. A weak contact A-C closes a triangle whose minimum image runs the other way
// round (-4 in x): the walk must take it only at thresholds at or below its force, where it
// reaches C first from A (A's contacts strongest first: A-B, then A-C) and puts C at x = -3.
TEST(ClusterGeometry, EverySpanningClusterWalksOnlyTheContactsAtOrAboveItsThreshold) {
  NetworkBuilder b({10, 4, 10});
  const auto A = b.particle({1, 2, 1}), B = b.particle({4, 2, 2}), C = b.particle({7, 2, 3});
  const auto D = b.particle({5, 3, 1}), E = b.particle({5, 3, 2.5});
  b.contact(A, wall_id::bottom, 5.0);
  b.contact(C, wall_id::top, 5.0);
  b.contact(D, wall_id::bottom, 5.0);
  b.contact(E, wall_id::top, 5.0);
  b.contact(B, C, 4.5);
  b.contact(A, B, 4.0);  // A-B-C spans: F_c = 4
  b.contact(D, E, 3.5);  // D-E spans below 3.5
  b.contact(A, C, 1.0);
  AnalysisOptions options;
  options.thresholds = with_F_c_first({parse_threshold("0.8Fc"), parse_threshold("0.9N")});
  const auto a = analyze_snapshot(b.snapshot, options);
  ASSERT_NEAR(a.sweep.F_c, 4.0, 1e-12);
  ASSERT_EQ(a.thresholds.size(), 3u);
  ASSERT_EQ(a.thresholds[0].spanning_geometry.size(), 1u);  // 1Fc: A-B-C alone
  for (std::size_t t = 0; t < 3; ++t) {
    const auto& geometry = a.thresholds[t].spanning_geometry;
    ASSERT_EQ(geometry.size(), t == 0 ? 1u : 2u) << a.thresholds[t].spec.name;
    const bool weak_walked = t == 2;
    // A stays at x = 1; B at 4; C at 7 through B, or at 1 - 4 = -3 through A-C.
    const double c_x = weak_walked ? -3.0 : 7.0;
    EXPECT_EQ(geometry[0].size, 3u);
    EXPECT_NEAR(geometry[0].centroid_m.x, (1.0 + 4.0 + c_x) / 3.0, 1e-12) << a.thresholds[t].spec.name;
    EXPECT_NEAR(geometry[0].extent_m.x, weak_walked ? 7.0 : 6.0, 1e-12);
    EXPECT_NEAR(geometry[0].extent_m.z, 2.0, 1e-12);
    if (t == 0) continue;
    EXPECT_EQ(geometry[1].size, 2u);  // the smaller cluster has the next label
    EXPECT_NEAR(geometry[1].centroid_m.x, 5.0, 1e-12);
    EXPECT_NEAR(geometry[1].centroid_m.z, 1.75, 1e-12);
    EXPECT_NEAR(geometry[1].extent_m.z, 1.5, 1e-12);
    EXPECT_NEAR(geometry[1].linearity, 1.0, 1e-12);
  }
}

TEST(ClusterGeometry, FlatSquareIsPlanarAndCubeIsIsotropic) {
  std::vector<Vec3> square, cube;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      square.push_back({double(i), double(j), 0});
      for (int k = 0; k < 2; ++k) cube.push_back({double(i), double(j), double(k)});
    }
  const auto s = geometry_of_points(square, 0, 2);
  EXPECT_NEAR(s.linearity, 0.0, 1e-12);
  EXPECT_NEAR(s.planarity, 1.0, 1e-12);
  const auto c = geometry_of_points(cube, 0, 2);
  EXPECT_NEAR(c.isotropy, 1.0, 1e-12);
  EXPECT_NEAR(c.radius_of_gyration_m, std::sqrt(0.75), 1e-12);
}

TEST(ClusterGeometry, FollowsTheSnapshotAxesOfAnEsysCell) {
  // Layer normal along y: a chain leaning 30 degrees from +x towards +y.
  NetworkBuilder b({10, 10, 10}, {true, false, false});
  b.snapshot.normal_axis = 1;
  const auto bottom = b.particle({5, 0, 5}, Role::bottom);
  std::vector<std::int64_t> ids;
  for (int k = 1; k <= 4; ++k) ids.push_back(b.particle({5 + k * std::cos(30 * deg), k * std::sin(30 * deg), 5}));
  const auto top = b.particle({5 + 5 * std::cos(30 * deg), 5 * std::sin(30 * deg), 5}, Role::top);
  b.contact(ids[0], bottom, 3.0);
  for (int k = 0; k < 3; ++k) b.contact(ids[k], ids[k + 1], 3.0);
  b.contact(ids[3], top, 3.0);
  const auto a = analyze_snapshot(b.snapshot);
  ASSERT_TRUE(a.sweep.percolates());
  const ClusterGeometry& geo = a.thresholds[0].spanning_geometry.at(0);
  EXPECT_NEAR(geo.long_axis_angle_deg, 30.0, 1e-9);
  EXPECT_NEAR(geo.linearity, 1.0, 1e-12);
  // Forces along the chain: the fabric in the shear-normal (x-y) plane points the same way.
  EXPECT_NEAR(a.orientation.fabric_all.angle_deg, 30.0, 1e-9);
}

TEST(Fabric, ForcesAtAKnownAngleGiveThatPrincipalDirection) {
  for (double angle : {55.0, 35.0, 125.0, 0.0, 90.0}) {
    std::vector<Vec3> forces;
    for (double F : {1.0, 2.0, 3.0}) {
      const Vec3 n{std::cos(angle * deg), 0.0, std::sin(angle * deg)};
      forces.push_back(n * F);
      forces.push_back(n * (-F));  // an axis: the sign of a force does not matter
    }
    const Fabric f = fabric_of(forces, 0, 2);
    EXPECT_NEAR(f.angle_deg, angle, 1e-9) << angle;
    EXPECT_NEAR(f.angle_acute_deg, angle > 90 ? 180 - angle : angle, 1e-9);
    EXPECT_NEAR(f.eigenvalues[0], 1.0, 1e-12);
    EXPECT_NEAR(f.anisotropy, 1.0, 1e-12);
  }
}

TEST(Fabric, WeightsByForce) {
  // 3 N along x and 1 N along z: tensor diag(0.75, 0, 0.25), principal direction 0 degrees.
  const Fabric f = fabric_of({{3, 0, 0}, {0, 0, 1}}, 0, 2);
  EXPECT_NEAR(f.tensor[0][0], 0.75, 1e-15);
  EXPECT_NEAR(f.tensor[2][2], 0.25, 1e-15);
  EXPECT_NEAR(f.angle_deg, 0.0, 1e-12);
  EXPECT_NEAR(f.anisotropy, 0.75, 1e-15);
}

TEST(Orientation, PolarHistogramsSumToTheStrongForceAndBinByAxisAngle) {
  NetworkBuilder b;
  const auto g1 = b.particle({5, 5, 1}), g2 = b.particle({5, 5, 2}), g3 = b.particle({5, 5, 3});
  // Strong: 10 N at 50 degrees (x-z), 8 N at -40 degrees (= 140 as an axis), 6 N along y.
  b.contact(g1, g2, 10.0, {std::cos(50 * deg), 0, std::sin(50 * deg)});
  b.contact(g2, g3, 8.0, {std::cos(-40 * deg), 0, std::sin(-40 * deg)});
  b.contact(g1, g3, 6.0, {0, 1, 0});
  for (int k = 0; k < 5; ++k) b.contact(g1, g2, 0.5);  // weak: F_mean = 26.5 / 8
  const auto a = analyze_snapshot(b.snapshot);
  const auto& o = a.orientation;
  EXPECT_EQ(o.n_strong, 3u);
  EXPECT_NEAR(o.strong_force_n, 24.0, 1e-12);
  double sum_xz = 0, sum_xy = 0;
  for (int k = 0; k < ContactOrientation::bins; ++k) {
    sum_xz += o.shear_normal[k];
    sum_xy += o.shear_transverse[k];
  }
  EXPECT_NEAR(sum_xz, 24.0, 1e-12);
  EXPECT_NEAR(sum_xy, 24.0, 1e-12);
  EXPECT_NEAR(o.shear_normal[10], 10.0, 1e-12);  // 50 degrees: bin [50, 55)
  EXPECT_NEAR(o.shear_normal[28], 8.0, 1e-12);   // 140 degrees
  EXPECT_NEAR(o.shear_transverse[18], 6.0, 1e-12);  // along +y: 90 degrees in x-y
  EXPECT_DOUBLE_EQ(a.forces.strong_fraction, 3.0 / 8.0);
}

TEST(SymmetricEigen, RecoversAKnownDecomposition) {
  // R diag(5, 2, -1) R^T with R a rotation about z by 30 degrees.
  const double c = std::cos(30 * deg), s = std::sin(30 * deg);
  const double R[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  const double d[3] = {5, 2, -1};
  Matrix3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += R[i][k] * d[k] * R[j][k];
  const auto e = symmetric_eigen(m);
  EXPECT_NEAR(e.values[0], 5, 1e-12);
  EXPECT_NEAR(e.values[1], 2, 1e-12);
  EXPECT_NEAR(e.values[2], -1, 1e-12);
  EXPECT_NEAR(std::fabs(dot(e.vectors[0], Vec3{c, s, 0})), 1.0, 1e-12);
}

TEST(ThresholdSpec, ParsesEveryFormAndRejectsGarbage) {
  EXPECT_EQ(parse_threshold("0.9Fc").name, "0.9Fc");
  EXPECT_EQ(parse_threshold("0.3Fmax").reference, ThresholdSpec::Reference::F_max);
  EXPECT_EQ(parse_threshold("2Fmean").reference, ThresholdSpec::Reference::F_mean);
  const auto abs = parse_threshold("1.5e-3");
  EXPECT_EQ(abs.reference, ThresholdSpec::Reference::absolute);
  EXPECT_DOUBLE_EQ(*abs.resolve(NAN, 1, 1), 1.5e-3);
  EXPECT_EQ(parse_threshold("1.5e-3N").name, abs.name);
  EXPECT_DOUBLE_EQ(*parse_threshold("0.5Fc").resolve(4, 10, 1), 2.0);
  EXPECT_FALSE(parse_threshold("0.5Fc").resolve(NAN, 10, 1).has_value());
  for (const char* bad : {"", "Fc", "0.9fc", "-1Fc", "0.9 Fc", "abc", "nanFc"})
    EXPECT_THROW(parse_threshold(bad), Error) << bad;
  const auto list = with_F_c_first({parse_threshold("0.8Fc"), parse_threshold("1Fc")});
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].name, "1Fc");
  EXPECT_EQ(list[1].name, "0.8Fc");
}

}  // namespace
}  // namespace gouge::analysis
