// ESyS-Particle, MercuryDPM and CSV readers on the hand-built fixtures of
// tests/data/readers/make_hand_fixtures.py (known geometry, known forces).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "io/foreign_input.h"
#include "reader_test_support.h"

namespace gouge {
namespace {

using test::reader_data;

// Known answers (make_hand_fixtures.py): force on i from j = normal 1e9 delta^1.5 away from j.
double normal_force(double delta) { return 1e9 * std::pow(delta, 1.5); }

std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> by_pair(const Snapshot& s) {
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> m;
  for (std::size_t c = 0; c < s.contacts.size(); ++c) m[{s.contacts.id_i[c], s.contacts.id_j[c]}] = c;
  return m;
}

ForeignInput esys_input(ForeignFormat format, const std::string& file) {
  ForeignInput in;
  in.format = format;
  in.contact_files = {reader_data("esys/" + file)};
  in.particle_files = {reader_data("esys/snap_t=1000_1.txt"), reader_data("esys/snap_t=1000_2.txt")};
  in.esys_steps = std::array<std::int64_t, 2>{0, 1000};
  in.assembly.boundaries.bottom_types = {2};
  in.assembly.boundaries.top_types = {3};
  in.assembly.periodic = std::array<bool, 3>{true, false, false};
  Box box;
  box.lo = {0, 0, 0};
  box.hi = {4e-3, 2e-3, 3e-3};
  in.assembly.box = box;
  return in;
}

void expect_known_esys_answer(const Snapshot& s) {
  EXPECT_EQ(s.step, 1000);
  EXPECT_EQ(s.source, "esys");
  ASSERT_EQ(s.particles.size(), 5u);  // two worker files merged
  ASSERT_EQ(s.contacts.size(), 3u);   // the zero-force row (3,5) is not a contact
  auto pairs = by_pair(s);
  ASSERT_TRUE(pairs.count({2, 3}));
  const std::size_t c = pairs[{2, 3}];
  EXPECT_NEAR(s.contacts.branch_m[c].x, -0.98e-3, 1e-12);  // minimum image across x
  EXPECT_NEAR(s.contacts.overlap_m[c], 2e-5, 1e-12);
  EXPECT_NEAR(s.contacts.force_normal_n[c].x, normal_force(2e-5), 1e-6);  // away from 3
  EXPECT_NEAR(norm(s.contacts.force_tangential_n[c]), 0.3 * normal_force(2e-5), 1e-6);
  std::map<std::int64_t, Role> role;
  for (std::size_t k = 0; k < 5; ++k) role[s.particles.id[k]] = s.particles.role[k];
  EXPECT_EQ(role[1], Role::bottom);
  EXPECT_EQ(role[4], Role::top);
  EXPECT_EQ(role[2], Role::gouge);
}

TEST(EsysReader, RawWithIdGivesTheKnownContacts) {
  expect_known_esys_answer(read_foreign(esys_input(ForeignFormat::esys_raw_with_id, "force_with_id.1"))[0]);
}

TEST(EsysReader, RawWithPosIdGivesTheKnownContacts) {
  expect_known_esys_answer(read_foreign(esys_input(ForeignFormat::esys_raw_with_pos_id, "force_with_pos_id.1"))[0]);
}

TEST(EsysReader, Raw2IsMatchedToParticlesByPosition) {
  expect_known_esys_answer(read_foreign(esys_input(ForeignFormat::esys_raw2, "force_raw2.1"))[0]);
}

TEST(EsysReader, ForcesSavedOnTheSecondParticleAreTurnedAround) {
  test::ScratchFolder dir;
  std::string flipped;
  std::istringstream rows(test::read_text(reader_data("esys/force_with_id.1")));
  std::string line;
  while (std::getline(rows, line)) {
    std::istringstream t(line);
    std::vector<std::string> v{std::istream_iterator<std::string>(t), {}};
    for (int k = 5; k < 8; ++k) v[k] = v[k][0] == '-' ? v[k].substr(1) : (v[k] == "0" ? v[k] : "-" + v[k]);
    for (auto& x : v) flipped += x + " ";
    flipped += "\n";
  }
  ForeignInput in = esys_input(ForeignFormat::esys_raw_with_id, "force_with_id.1");
  in.contact_files = {dir.write("force.1", flipped)};
  expect_known_esys_answer(read_foreign(in)[0]);
}

TEST(MercuryReader, KeepsOneSideOfEachContactAndMapsTheBottomWall) {
  ForeignInput in;
  in.format = ForeignFormat::mercury;
  in.contact_files = {reader_data("mercury/tiny.fstat")};
  in.particle_files = {reader_data("mercury/tiny.data")};
  in.assembly.boundaries.bottom_walls = {0};
  in.assembly.boundaries.top_types = {3};
  in.assembly.periodic = std::array<bool, 3>{true, false, false};
  in.assembly.timestep_s = 1e-6;
  const Snapshot s = read_foreign(in)[0];
  EXPECT_EQ(s.step, 2000);
  EXPECT_EQ(s.source, "mercurydpm");
  ASSERT_EQ(s.contacts.size(), 4u);  // 3 pairs listed twice, plus one wall contact
  auto pairs = by_pair(s);
  ASSERT_TRUE(pairs.count({1, 2}));  // indices: id 2 and 3 of the fixture are 1 and 2
  const std::size_t c = pairs[{1, 2}];
  EXPECT_NEAR(s.contacts.force_normal_n[c].x, normal_force(2e-5), 1e-6);
  EXPECT_NEAR(s.contacts.branch_m[c].x, -0.98e-3, 1e-12);
  ASSERT_TRUE(pairs.count({0, wall_id::bottom}));
  const std::size_t w = pairs[{0, wall_id::bottom}];
  EXPECT_NEAR(s.contacts.force_normal_n[w].z, 31.6, 1e-9);  // the wall pushes up
  EXPECT_NEAR(s.contacts.force_tangential_n[w].x, 2.0, 1e-9);
  EXPECT_NEAR(s.contacts.overlap_m[w], 1e-6, 1e-12);
  EXPECT_NEAR(s.contacts.branch_m[w].z, -2 * 0.499e-3, 1e-12);
}

TEST(CsvReader, ReadsRolesWallsAndTheStepFromTheFileName) {
  ForeignInput in;
  in.format = ForeignFormat::csv;
  in.contact_files = {reader_data("csv/contacts_000010.csv")};
  in.particle_files = {reader_data("csv/particles.csv")};
  in.assembly.periodic = std::array<bool, 3>{true, false, false};
  Box box;
  box.hi = {4e-3, 2e-3, 3e-3};
  in.assembly.box = box;
  const Snapshot s = read_foreign(in)[0];
  EXPECT_EQ(s.step, 10);
  ASSERT_EQ(s.contacts.size(), 3u);
  auto pairs = by_pair(s);
  ASSERT_TRUE(pairs.count({1, wall_id::bottom}));
  ASSERT_TRUE(pairs.count({2, 4}));
  const std::size_t c = pairs[{2, 4}];
  EXPECT_NEAR(s.contacts.force_normal_n[c].z, -normal_force(1e-5), 1e-6);  // pushed down by 4
  EXPECT_NEAR(s.contacts.force_tangential_n[c].x, 0.3 * normal_force(1e-5), 1e-6);
  std::map<std::int64_t, Role> role;
  for (std::size_t k = 0; k < 5; ++k) role[s.particles.id[k]] = s.particles.role[k];
  EXPECT_EQ(role[1], Role::bottom);
  EXPECT_EQ(role[4], Role::top);
}

}  // namespace
}  // namespace gouge
